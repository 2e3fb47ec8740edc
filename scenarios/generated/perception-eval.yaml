# Generator spec of the camera perception's evaluation networks: `invdrive generate
# scenarios/generated/perception-eval.yaml --out data/generated-perception-eval` (tools/train-trunk).
# No training spec and no closed-eval network uses these seeds (tests/tools/network_generator_test.cpp).
name: gen-perception-eval
kinds: [grid, spider, random]
seeds: [5000, 5023]
