# The ego-status MLP baseline with the navigation target point as a further input (train with
# `invdrive train --ego-mlp --config planner/configs/ego-mlp-target.yaml`). Keys mirror
# EgoMlpConfig (planner/invdriver/ego_mlp.h); unset keys keep its defaults.
hidden: 128
layers: 2
future_steps: 6
target: true
