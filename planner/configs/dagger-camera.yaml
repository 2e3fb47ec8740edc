# DAgger for the camera InVDriver on the shared trunk (`invdrive dagger --config
# planner/configs/dagger-camera.yaml --rounds N --out DIR`): the model of tools/train-camera's
# decoders stage drives the train split's scenarios with idm as teacher; each round aggregates
# the data with the trunk's training split, caches the aggregate's BEV features with the round's
# starting weights (bev_cache: the trunk stays frozen, so every round's features come from the
# same trunk) and fine-tunes the decoders, motion and plan on them with the ground-truth model's
# rare-case oversampling (dagger-gt-route-frame-stops.yaml); each round is scored on closed-eval.
model_config: camera.yaml
initial_weights: ../weights/camera/decoders.pt
expert_data: ../../data/cam-trunk-0of1
validation_data: ../../data/cam-perception-eval
collect_suite: ../../scenarios/suites/train.yaml
eval_suite: ../../scenarios/suites/closed-eval.yaml
teacher: idm
beta: 0.3
beta_decay: 0.5
perturb: 0.1
steps: 2000
batch: 16
lr: 2.0e-4
warmup: 100
workers: 2
threads: 1
oversample_turns: 3
oversample_braking: 4
oversample_stopping: 4
bev_cache: true
