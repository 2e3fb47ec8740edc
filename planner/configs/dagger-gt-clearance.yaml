# DAgger rounds after round 4 of dagger-gt-oversampled.yaml with the clearance constraint on
# (cpu-gt-clearance.yaml): on a copy of that run's --out, --rounds 6 keeps rounds 0-4 and trains
# rounds 5 and 6 with it.
model_config: cpu-gt-clearance.yaml
initial_weights: ../../out/train-gt/invdriver-gt-bc.pt
expert_data: ../../data/gt-bc
validation_data: ../../data/gt-eval
collect_suite: ../../scenarios/suites/train.yaml
eval_suite: ../../scenarios/suites/closed-eval.yaml
teacher: idm
beta: 0.5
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
