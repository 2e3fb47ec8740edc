# DAgger rounds after the shipped round 3 of dagger-gt.yaml, with the rare cases repeated in each
# fine-tuning as behaviour cloning had them (turns x3, braking labels x4): run it on the same --out
# with --rounds 5 and the finished rounds 0-3 are kept, round 4 is collected and trained with these.
model_config: cpu-gt.yaml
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
