# tools/pybind: the step API behind the Python Simulator.
invd_test(test_step_simulator step_simulator_test.cpp invd_step_api)
