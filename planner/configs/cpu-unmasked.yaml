# Ablation: the added intra-instance layers attend over all queries of their module (the paper's
# plain self-attention rows of Table 2). Same parameters as cpu.yaml.
profile: cpu
attention_mode: full
