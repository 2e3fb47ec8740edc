# One DAgger round from the ground-truth checkpoint of DAgger round 5 (gt/invdriver-gt-r5.pt)
# with the route ahead (cpu-gt-route.yaml). Its control is dagger-gt-route-control.yaml: the same
# round on the same collection without the route input. Data from `tools/train-gt --until
# aggregate` (expert rollouts of shard version 4, which carry the route ahead).
model_config: cpu-gt-route.yaml
initial_weights: ../weights/gt/invdriver-gt-r5.pt
expert_data: ../../data/gt-bc
validation_data: ../../data/gt-eval
collect_suite: ../../scenarios/suites/train.yaml
eval_suite: ../../scenarios/suites/closed-eval.yaml
teacher: idm
beta: 0.1
beta_decay: 0.5
perturb: 0.1
steps: 3000
batch: 32
lr: 2.0e-4
warmup: 100
workers: 2
threads: 1
oversample_turns: 3
oversample_braking: 4
