# The paper's Table 2 on the shared camera trunk: `tools/table2-camera`, which builds the data and
# runs `invdrive ablate planner/configs/table2/table2-camera.yaml --out out/table2-camera`. The six
# rows are the row files beside this one (they differ only in the intra-instance switches);
# recipe.overrides makes each the camera InVDriver of planner/configs/camera-temporal.yaml (a test
# checks that every key but the switches is that file's). Every row and seed starts from the same
# parts — the frozen trunk (planner/weights/trunk/trunk.pt) and the ground-truth model's prediction
# and planning (gt/invdriver-gt.pt; a row without an intra-instance layer leaves that layer's
# tensors unread) — and trains on the same cached BEV features of the same data: the camera DAgger
# aggregate (every on-policy round of the camera chain, the last collected by
# planner/weights/camera/generated-r0.pt on the generated training networks; `idm` labels, 92,586
# samples),
# with the rare cases oversampled as in planner/configs/dagger-camera.yaml. tools/table2-camera
# builds that aggregate in data/table2-camera from the committed suites and checkpoints; the cache
# is written from the trunk (through invdriver.pt, below) before the first row trains when it is
# missing (about 40 min on two cores). One fixed schedule for every row: 3000 steps of batch 16
# (about 40 min a training on two cores), then open loop on 600 held-out samples and closed-eval
# (224 runs, about 7 min; the unmasked row plans about 2x slower and trains about 2x slower, its
# attentions over 2,000 map points: under 2 h on two cores). The full row trains first at
# every seed: its first training and closed-eval score are the pilot that says whether the recipe
# drives (the issue asks for a driving score of at least 0.85 of the InVDriver row).
name: table2-camera
rows:
  - {name: vad, label: "VAD (no intra-instance layers)", config: 1-vad.yaml}
  - {name: perception-prediction, label: "perception + prediction", config: 2-perception-prediction.yaml}
  - {name: prediction-planning, label: "prediction + planning", config: 3-prediction-planning.yaml}
  - {name: perception-planning, label: "perception + planning", config: 4-perception-planning.yaml}
  - {name: all-unmasked, label: "all three, unmasked", config: 5-all-unmasked.yaml}
  - {name: invdriver, label: "all three, masked (InVDriver)", config: 6-invdriver.yaml}
full: invdriver
seeds: [0, 1, 2]
recipe:
  data: ../../../data/table2-camera
  init_parts: [../../weights/trunk/trunk.pt, ../../weights/gt/invdriver-gt.pt]
  bev_cache: ../../../data/table2-camera.bevcache
  # The default camera model's trunk is the trunk bit for bit (its cached features equal
  # trunk.pt's, as camera/generated-r0.pt's do); trunk.pt's own config trains depth, which the on-policy shards do not record.
  cache_weights: ../../weights/invdriver.pt
  steps: 3000
  batch: 16
  lr: 5.0e-4
  warmup: 300
  stage1_steps: 0
  eval_every: 0
  checkpoint_minutes: 15
  threads: 2
  oversample_turns: 3
  oversample_braking: 4
  oversample_stopping: 4
  overrides:
    depth_bins: 40
    depth_min: 1.0
    depth_max: 41.0
    depth_lift: true
    bev_heads: true
    agent_queries_from_heatmap: true
    agent_mask_score: 0.1
    map_layers: 2
    plan_layers: 2
    navigation: both
    route_points: true
    route_frame: true
    ego_status: true
    ego_accel: false
    plan_stop_speed: 0.4
    temporal_bev: true
    loss: {plan_clearance: 1.0, velocity_code_weight: 1.0}
open_loop:
  data: ../../../data/cam-perception-eval
  max_samples: 600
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
