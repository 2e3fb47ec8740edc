# Table 2, row 1 (VAD): no added intra-instance layers in any module. Every other key is the
# `cpu` profile's (../cpu.yaml lists them); the six rows differ only in the four switches.
profile: cpu
attention_mode: grouped
perception_intra: false
prediction_intra: false
planning_intra: false
