# DAgger from the plan-prior model (cpu-nav-both-prior.yaml): round 0 drives with the checkpoint
# fine-tuned from the shipped weights with an ego-MLP prior (README "The plan prior"), and the
# expert data is that fine-tuning's aggregate (the expert split and the earlier on-policy rounds,
# all folders of symbolic links to their shards). Every other key is dagger.yaml's.
model_config: cpu-nav-both-prior.yaml
initial_weights: ../weights/prior/invdriver-masked-prior.pt
expert_data: ../../out/prior-ft/agg  # the aggregate AGG of the README, built first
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
