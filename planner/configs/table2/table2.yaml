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
# The shipped model's recipe (README "The shipped model"), shortened from 9000 to 3000 steps with
# the stage-1 share kept (1800 / 9000 = 600 / 3000): the ablation recipe of the README's
# earlier three-row table. About 15 min per training with the cores to itself.
recipe:
  data: ../../../data/train
  validation: ../../../data/eval
  steps: 3000
  batch: 2
  lr: 4.0e-4
  warmup: 100
  stage1_steps: 600
  eval_every: 500
  checkpoint_minutes: 4
  threads: 2
  overrides: {}          # InVDriver config keys set in every row (e.g. navigation: both)
  # init: ../../weights/invdriver-masked.pt        # optional: fine-tune every row from these
  # prior_from: ../../weights/ego-mlp/ego-mlp.pt   # optional: the ego-MLP of a plan_prior model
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
