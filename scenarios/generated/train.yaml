# Generator spec of the training networks: `invdrive generate scenarios/generated/train.yaml
# --out data/generated-train` writes one network and scenario per seed (tools/network_generator.h).
# Its seeds never overlap closed-eval.yaml's (tests/tools/network_generator_test.cpp checks it).
name: gen-train
kinds: [grid, spider, random]
seeds: [1000, 1239]
