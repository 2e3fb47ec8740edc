// The parts of the `invdrive` Python module, each defined in its own file.
#pragma once

#include <pybind11/pybind11.h>

namespace invd::py {

void bindScenarios(pybind11::module_& m);  // Scenario, Suite
void bindSimulator(pybind11::module_& m);  // Simulator
void bindSuite(pybind11::module_& m);      // run_suite
void bindDataset(pybind11::module_& m);    // list_shards, read_shard

}  // namespace invd::py
