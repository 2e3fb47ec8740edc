# Masked against unmasked prediction and planning in closed loop, on ground-truth perception
# (issue "InVDriver on ground-truth perception", item 6): `invdrive ablate
# planner/configs/ablations-gt/gt.yaml --out out/ablations-gt` after `tools/train-gt --until
# aggregate` has built the data. Five rows, each trained from scratch with one recipe at three
# training seeds, scored open loop and on closed-eval, and compared with the masked row by the
# hierarchical bootstrap. The map encoder's intra-instance layers stay on except in the VAD row.
name: ablations-gt
rows:
  - {name: vad, label: "VAD (no intra-instance layers)", config: 1-vad.yaml}
  - {name: prediction, label: "prediction only", config: 2-prediction.yaml}
  - {name: planning, label: "planning only", config: 3-planning.yaml}
  - {name: unmasked, label: "prediction + planning, unmasked", config: 5-unmasked.yaml}
  - {name: invdriver, label: "prediction + planning, masked (InVDriver)", config: 4-invdriver.yaml}
full: invdriver
seeds: [0, 1, 2]
recipe:
  data: ../../../data/gt-bc
  validation: ../../../data/gt-eval
  steps: 3000
  batch: 32
  lr: 5.0e-4
  warmup: 200
  stage1_steps: 0
  eval_every: 1000
  checkpoint_minutes: 4
  threads: 2
  oversample_turns: 3
  oversample_braking: 4
open_loop:
  data: ../../../data/gt-eval
  max_samples: 400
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
