# Data generation / training: the default scenarios on the default maps, seeds disjoint from eval.
name: train
scenarios: [../smoke/*.yaml, ../urban/*.yaml, ../highway/*.yaml, ../events/*.yaml]
seeds: [0, 1, 2, 3]
