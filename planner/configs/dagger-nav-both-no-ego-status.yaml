# The DAgger recipe of planner/configs/dagger.yaml with both navigation inputs and no ego status
# (cpu-nav-both-no-ego-status.yaml): the route point 30 m ahead enters the planning head, the
# command picks the mode, and speed, acceleration and yaw rate are not read. Round 0 fine-tunes
# from the shipped weights; the new target input starts at zero.
model_config: cpu-nav-both-no-ego-status.yaml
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
