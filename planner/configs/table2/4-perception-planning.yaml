# Table 2, row 4: masked intra-instance layers in perception and planning, none in prediction.
# Every other key is the `cpu` profile's; the six rows differ only in the four switches.
profile: cpu
attention_mode: grouped
perception_intra: true
prediction_intra: false
planning_intra: true
