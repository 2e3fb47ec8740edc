# dagger-gt-route.yaml's round with the plan in the route's frame (cpu-gt-route-frame.yaml) from
# round 5 (gt/invdriver-gt-r5.pt) on the same collection (copy that run's round-0/data and
# initial/ into this one's --out first); --rounds 4 goes on with rounds 1-3 on its own
# collections. Its round 3 is the shipped gt/invdriver-gt.pt.
model_config: cpu-gt-route-frame.yaml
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
