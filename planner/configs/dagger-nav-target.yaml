# The DAgger recipe of planner/configs/dagger.yaml with the target point alone: the route point
# 30 m ahead enters the planning head and the command is not read (cpu-nav-target.yaml). The new
# target input starts at zero, so round 0 fine-tunes from the shipped command-only weights.
model_config: cpu-nav-target.yaml
initial_weights: ../weights/invdriver-masked.pt
expert_data: ../../data/train
validation_data: ../../data/eval
collect_suite: ../../scenarios/suites/train.yaml
eval_suite: ../../scenarios/suites/closed-eval.yaml
teacher: idm
beta: 0.5
beta_decay: 0.5
perturb: 0.05
steps: 2000
batch: 2
lr: 1.0e-4
warmup: 50
workers: 2
threads: 1
