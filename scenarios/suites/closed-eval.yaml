# Closed-loop evaluation that training never sees: the default scenarios at seeds no other suite
# uses, plus the eval_only scenarios on map variants (intersection4_wide, town_grid_b) that no
# training scenario drives on. tests/loop/suites_test.cpp checks both.
name: closed-eval
scenarios: [../smoke/*.yaml, ../urban/*.yaml, ../highway/*.yaml, ../events/*.yaml, ../eval_only/*.yaml]
seeds: [200, 201, 202, 203]
