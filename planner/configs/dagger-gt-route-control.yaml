# The control of dagger-gt-route.yaml: the same round from round 5 (gt/invdriver-gt-r5.pt) on
# the same collection (copy that run's round-0/data and initial/ into this one's --out first),
# without the route input (cpu-gt-clearance.yaml, round 5's own config).
model_config: cpu-gt-clearance.yaml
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
