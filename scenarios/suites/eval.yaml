# Held-out evaluation: the default scenarios with seeds train never uses, plus
# scenarios on map variants (intersection4_wide, town_grid_b) that train never sees.
name: eval
scenarios: [../smoke/*.yaml, ../urban/*.yaml, ../highway/*.yaml, ../events/*.yaml, ../eval_only/*.yaml]
seeds: [100, 101]
