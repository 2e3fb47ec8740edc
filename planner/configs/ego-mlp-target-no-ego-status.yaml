# ego-mlp-target.yaml without the ego status (speed, acceleration and yaw rate read as zeros): the
# plan prior of cpu-nav-both-prior-no-ego-status.yaml (`invdrive train --ego-mlp --config ...`).
# Keys mirror EgoMlpConfig (planner/invdriver/ego_mlp.h).
hidden: 128
layers: 2
future_steps: 6
target: true
ego_status: false
