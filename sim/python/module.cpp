// The `invdrive` Python module: scenarios, the step-wise Simulator, run_suite and the dataset.
#include "sim/python/bindings.h"

PYBIND11_MODULE(invdrive, m) {
  m.doc() = "InvDrive: closed-loop driving simulation (SUMO traffic, six cameras) for any planner.";
  invd::py::bindScenarios(m);
  invd::py::bindSimulator(m);
  invd::py::bindSuite(m);
  invd::py::bindDataset(m);
}
