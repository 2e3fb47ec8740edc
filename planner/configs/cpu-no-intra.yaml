# Ablation: no added intra-instance layers in any module (the paper's baseline row of Table 2).
profile: cpu
perception_intra: false
prediction_intra: false
planning_intra: false
