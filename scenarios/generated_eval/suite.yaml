# generated from gen-closed-eval (kinds and seeds 9000-9011); each scenario runs at its own seed
name: gen-closed-eval
scenarios: [scenarios/*.yaml]
