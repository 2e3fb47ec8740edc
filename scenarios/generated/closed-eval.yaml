# Generator spec of the held-out networks in closed-eval: `invdrive generate
# scenarios/generated/closed-eval.yaml --out scenarios/generated_eval` wrote the networks and
# scenarios committed there. No training spec uses these seeds (tests/tools/network_generator_test.cpp).
name: gen-closed-eval
kinds: [grid, spider, random]
seeds: [9000, 9011]
