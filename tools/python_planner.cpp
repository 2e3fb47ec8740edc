// The embedded interpreter of `--planner python:MODULE:CALLABLE` (pybind11 embed).
#include "tools/python_planner.h"

#include <pybind11/embed.h>

#include <filesystem>

#include "sim/loop/config.h"
#include "tools/pybind/py_planner.h"

namespace invd {
namespace pb = pybind11;

namespace {

// Started once and never finalized: a planner's threads (PyTorch) may outlive main.
void startInterpreter() {
  if (Py_IsInitialized()) return;
  pb::initialize_interpreter();
  pb::module_::import("sys").attr("path").attr("insert")(0,
                                                         std::filesystem::current_path().string());
}

pb::object importModule(const std::string& module) {
  if (module.size() > 3 && module.compare(module.size() - 3, 3, ".py") == 0) {
    if (!std::filesystem::is_regular_file(module)) throw ConfigError(module + ": no such file");
    const pb::module_ util = pb::module_::import("importlib.util");
    const std::string name = std::filesystem::path(module).stem().string();
    const pb::object spec = util.attr("spec_from_file_location")(name, module);
    const pb::object mod = util.attr("module_from_spec")(spec);
    pb::module_::import("sys").attr("modules")[pb::str(name)] = mod;
    spec.attr("loader").attr("exec_module")(mod);
    return mod;
  }
  return pb::module_::import("importlib").attr("import_module")(module);
}

}  // namespace

std::unique_ptr<Planner> makePythonPlanner(const std::string& spec, const std::string& weights,
                                           const CameraRig& rig) {
  const std::string rest = spec.substr(std::string("python:").size());
  const size_t colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == rest.size())
    throw ConfigError("--planner " + spec + ": expected python:MODULE:CALLABLE");
  const std::string module = rest.substr(0, colon), callable = rest.substr(colon + 1);
  startInterpreter();
  try {
    pb::object obj = importModule(module);
    size_t from = 0;
    while (from <= callable.size()) {  // dotted names: Class.method, object.attribute
      const size_t dot = std::min(callable.find('.', from), callable.size());
      obj = obj.attr(callable.substr(from, dot - from).c_str());
      from = dot + 1;
    }
    if (!weights.empty()) obj = obj(weights);
    if (!PyCallable_Check(obj.ptr()))
      throw ConfigError("--planner " + spec + ": " + callable + " is not callable");
    const bool images = py::wantsImages(obj);
    return std::make_unique<py::PythonPlanner>(obj, spec, images, rig);
  } catch (const pb::error_already_set& e) {
    throw ConfigError("--planner " + spec + ": " + e.what());
  }
}

}  // namespace invd
