# The DAgger recipe of `invdrive dagger --config planner/configs/dagger.yaml --rounds N --out DIR`:
# InVDriver drives the train split's scenarios with idm as teacher (idm's plan executed with
# probability beta, halved each round), every state is labelled with idm's plan, the data are
# aggregated with the expert split and all earlier rounds, the last weights are fine-tuned on
# the aggregate, and each round is scored on closed-eval (never seen in training).
model_config: cpu.yaml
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
