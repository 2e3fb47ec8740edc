# dagger-gt-route-frame.yaml with the samples whose label comes to a standstill while the ego
# still moves repeated 4 times per epoch (oversample_stopping), against the plan that creeps into
# a stopped car: on a copy of that run's --out, --rounds 4 trains round 3 with it.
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
oversample_stopping: 4
