# The paper's Table 2 in closed loop: `invdrive ablate planner/configs/table2/table2.yaml --out
# out/table2`. Six rows that differ only in the intra-instance switches (the row files), each
# trained with the same recipe at every training seed, scored open loop on the eval split and
# closed loop on the held-out closed-eval suite (4 seeds per scenario), and compared with the
# full model (InVDriver) by a hierarchical bootstrap over training seeds and (scenario, seed)
# pairs. Resumable: a step with its done marker is never redone (tools/ablate_config.h).
name: table2
rows:
  - {name: vad, label: "VAD (no intra-instance layers)", config: 1-vad.yaml}
  - {name: perception-prediction, label: "perception + prediction", config: 2-perception-prediction.yaml}
  - {name: prediction-planning, label: "prediction + planning", config: 3-prediction-planning.yaml}
  - {name: perception-planning, label: "perception + planning", config: 4-perception-planning.yaml}
  - {name: all-unmasked, label: "all three, unmasked", config: 5-all-unmasked.yaml}
  - {name: invdriver, label: "all three, masked (InVDriver)", config: 6-invdriver.yaml}
full: invdriver
seeds: [0, 1]
# One recipe for every row, trained from scratch so that no row inherits another row's layers: the
# plan-prior model of the InVDriver-that-drives issue (planner/README.md "The plan prior"),
# without the ego status (planner/README.md "Ego status in closed loop": driving score 0.657
# against 0.686 with it, the same within the paired interval, and fewer at-fault collisions).
# Navigation by command and target point; an ego-MLP plan prior proposes each mode's trajectory
# (the no-ego-status prior trained on the round-2 aggregate, in
# planner/weights/ablations/ego-status/) and the decoder adds the scene's correction. Without the
# ego status the plan reads the cameras (an image swap moves it 18 %, against 0.7 % with it), so
# what the intra-instance layers do to perception can reach the plan. Data: the round-2 aggregate
# with its rare cases oversampled (71,926 samples counting the oversampling links). This machine's
# copy is out/prior-ft/agg2o, linked by hand on 2026-12-15 (commit 2422f8e) as planner/README.md
# "The plan prior" describes; on a fresh machine `tools/train-shipped` builds the same aggregate
# as out/train-shipped/agg2, and `data` should point there. The shipped model's schedule shortened
# from 9000 to 3000 steps, the stage-1 share kept (1800 / 9000 = 600 / 3000). About 15-20 min per
# training with the cores to itself, and 16-40 min per closed-eval run (the unmasked row plans
# 2.6-3.3x slower).
recipe:
  data: ../../../out/prior-ft/agg2o
  validation: ../../../data/eval
  prior_from: ../../weights/ablations/ego-status/ego-mlp-prior-off.pt
  steps: 3000
  batch: 2
  lr: 4.0e-4
  warmup: 100
  stage1_steps: 600
  eval_every: 500
  checkpoint_minutes: 4
  threads: 2
  overrides: {navigation: both, plan_prior: true, ego_status: false}
open_loop:
  data: ../../../data/eval
  max_samples: 120
  threads: 2
closed_loop:
  suite: ../../../scenarios/suites/closed-eval.yaml
  workers: 2
  threads: 1
  min_seeds: 3
bootstrap:
  resamples: 2000
  seed: 20240601
  confidence: 0.95
