# Table 2, row 6 (InVDriver, the full model): masked intra-instance layers in all three modules,
# the same model as ../cpu.yaml. Every other key is the `cpu` profile's.
profile: cpu
attention_mode: grouped
perception_intra: true
prediction_intra: true
planning_intra: true
