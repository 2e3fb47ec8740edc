# Closed-loop evaluation that training never sees: the default scenarios at seeds no other suite
# uses, the eval_only scenarios on map variants (intersection4_wide, town_grid_b) that no
# training scenario drives on, and scenarios on generated networks whose generator seeds no
# training spec uses (scenarios/generated/). tests/loop/suites_test.cpp and
# tests/tools/network_generator_test.cpp check them.
name: closed-eval
scenarios: [../smoke/*.yaml, ../urban/*.yaml, ../highway/*.yaml, ../events/*.yaml, ../eval_only/*.yaml,
            ../generated_eval/scenarios/*.yaml]
seeds: [200, 201, 202, 203]
