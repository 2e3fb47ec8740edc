# DAgger for InVDriver on ground-truth perception (tools/train-gt): it drives the train split with
# idm as teacher, every state labelled with idm's plan and recorded without images, aggregated
# with the expert split and the earlier rounds, fine-tuned, and scored on closed-eval.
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
