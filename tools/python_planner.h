// `--planner python:MODULE:CALLABLE`: a Python planner imported into an embedded interpreter
// (built when pybind11 is found; otherwise refused with the reason).
#pragma once

#include <memory>
#include <string>

#include "planner/planner_factory.h"
#include "sim/world/camera_rig.h"

namespace invd {

inline bool isPythonPlanner(const std::string& name) { return name.rfind("python:", 0) == 0; }

// MODULE is an importable module (PYTHONPATH, the working folder) or a .py file; CALLABLE a
// name in it, called with each observation dict. With `weights`, CALLABLE(weights) is called
// once and what it returns plans. Throws ConfigError naming what failed (exit 2).
std::unique_ptr<Planner> makePythonPlanner(const std::string& spec, const std::string& weights,
                                           const CameraRig& rig);

// PlannerOptions::extension of the planner factory: python:... names, nullptr for others.
inline std::unique_ptr<Planner> makePythonPlannerByName(const std::string& name,
                                                        const PlannerOptions& options) {
  return isPythonPlanner(name) ? makePythonPlanner(name, options.weights, options.rig) : nullptr;
}

}  // namespace invd
