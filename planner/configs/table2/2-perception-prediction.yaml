# Table 2, row 2: masked intra-instance layers in perception and prediction, none in planning.
# Every other key is the `cpu` profile's; the six rows differ only in the four switches.
profile: cpu
attention_mode: grouped
perception_intra: true
prediction_intra: true
planning_intra: false
