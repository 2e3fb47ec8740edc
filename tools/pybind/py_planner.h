// A Python callable planner(obs) -> plan as a C++ Planner: the run-one child's embedded
// interpreter and run_suite's workers drive it through the same loop as the built-in planners.
// Not privileged: it gets the observation dict only, never the Scene.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "planner/planner.h"
#include "sim/world/camera_rig.h"

namespace invd::py {

class __attribute__((visibility("hidden"))) PythonPlanner : public Planner {
 public:
  // `images`: render the six cameras for it (the callable's `cameras` attribute by default).
  PythonPlanner(pybind11::object callable, std::string name, bool images, CameraRig rig);
  ~PythonPlanner() override;
  std::string name() const override { return name_; }
  bool needsImages() const override { return images_; }
  // What the callable raises, or a plan that cannot be read, is thrown as std::runtime_error
  // with Python's message: the loop counts it as a planner fault.
  Plan plan(const Observation& obs) override;

 private:
  pybind11::object callable_;
  std::string name_;
  bool images_;
  CameraRig rig_;
};

// Whether the callable asks for camera images: its `cameras` attribute, else true.
bool wantsImages(pybind11::handle callable);
// "python:MODULE.QUALNAME" for a callable passed from Python.
std::string describe(pybind11::handle callable);

}  // namespace invd::py
