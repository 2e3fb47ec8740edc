# Ground-truth-perception ablation, row "prediction + planning, masked (InVDriver)": InVDriver on ground-truth perception
# (../cpu-gt.yaml) with only the intra-instance switches changed. Every other key is the cpu
# profile's; the rows differ only in the four switches.
profile: cpu
perception: ground_truth
map_layers: 2
plan_layers: 2
navigation: both
ego_status: true
ego_accel: false
attention_mode: grouped
perception_intra: true
prediction_intra: true
planning_intra: true
