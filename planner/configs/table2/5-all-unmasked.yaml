# Table 2, row 5: the added layers in all three modules, unmasked (each attends over every query
# of its module: plain self-attention). Every other key is the `cpu` profile's.
profile: cpu
attention_mode: full
perception_intra: true
prediction_intra: true
planning_intra: true
