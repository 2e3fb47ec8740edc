// `--planner python:MODULE:CALLABLE`: a Python planner imported into an embedded interpreter
// (built when pybind11 is found; otherwise refused with the reason).
#pragma once

#include <memory>
#include <string>

#include "planner/planner.h"
#include "sim/world/camera_rig.h"

namespace invd {

inline bool isPythonPlanner(const std::string& name) { return name.rfind("python:", 0) == 0; }

// MODULE is an importable module (PYTHONPATH, the working folder) or a .py file; CALLABLE a
// name in it, called with each observation dict. With `weights`, CALLABLE(weights) is called
// once and what it returns plans. Throws ConfigError naming what failed (exit 2).
std::unique_ptr<Planner> makePythonPlanner(const std::string& spec, const std::string& weights,
                                           const CameraRig& rig);

}  // namespace invd
