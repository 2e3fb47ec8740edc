#include "tools/pybind/py_planner.h"

#include <stdexcept>

#include "tools/pybind/convert.h"

namespace invd::py {
namespace pb = pybind11;

PythonPlanner::PythonPlanner(pb::object callable, std::string name, bool images, CameraRig rig)
    : callable_(std::move(callable)),
      name_(std::move(name)),
      images_(images),
      rig_(std::move(rig)) {}

PythonPlanner::~PythonPlanner() {
  try {
    flushStreams();
  } catch (...) {
  }
}

Plan PythonPlanner::plan(const Observation& obs) {
  try {
    return py::plan(callable_(observation(obs, rig_)));
  } catch (const pb::error_already_set& e) {
    throw std::runtime_error(e.what());
  } catch (const pb::cast_error& e) {
    throw std::runtime_error(std::string("the plan cannot be read: ") + e.what());
  }
}

bool wantsImages(pb::handle callable) {
  return !pb::hasattr(callable, "cameras") || callable.attr("cameras").cast<bool>();
}

std::string describe(pb::handle callable) {
  const std::string module = pb::str(pb::getattr(callable, "__module__", pb::str("?")));
  pb::object name = pb::getattr(callable, "__qualname__", pb::none());
  if (name.is_none()) name = pb::getattr(pb::type::of(callable), "__qualname__", pb::str("?"));
  return "python:" + module + "." + std::string(pb::str(name));
}

}  // namespace invd::py
