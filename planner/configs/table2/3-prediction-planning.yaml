# Table 2, row 3: masked intra-instance layers in prediction and planning, none in perception.
# Every other key is the `cpu` profile's; the six rows differ only in the four switches.
profile: cpu
attention_mode: grouped
perception_intra: false
prediction_intra: true
planning_intra: true
