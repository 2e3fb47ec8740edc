# Every scenario except the eval-only map variants.
name: default
scenarios: [../smoke/*.yaml, ../urban/*.yaml, ../highway/*.yaml, ../events/*.yaml]
seeds: [0]
