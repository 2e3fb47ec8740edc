// The `invdrive` Python module: scenarios, the step-wise Simulator, run_suite and the dataset.
#include <cstdlib>

#include "tools/pybind/bindings.h"

PYBIND11_MODULE(_invdrive, m) {
  // OSMesa's llvmpipe renders on worker threads that a fork does not copy: a run_suite worker
  // forked after a camera Simulator rendered would wait for them forever. Rendering on the
  // calling thread keeps fork safe (the images are small); a user's own setting wins, and then
  // run_suite refuses to fork (bind_suite.cpp).
  setenv("LP_NUM_THREADS", "0", 0);
  m.doc() = "InvDrive: closed-loop driving simulation (SUMO traffic, six cameras) for any planner.";
  invd::py::bindScenarios(m);
  invd::py::bindSimulator(m);
  invd::py::bindSuite(m);
  invd::py::bindDataset(m);
}
