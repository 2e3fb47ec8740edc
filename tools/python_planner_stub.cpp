// Without pybind11: `--planner python:...` is refused.
#include "sim/loop/config.h"
#include "tools/python_planner.h"

namespace invd {

std::unique_ptr<Planner> makePythonPlanner(const std::string& spec, const std::string&,
                                           const CameraRig&) {
  throw ConfigError("--planner " + spec +
                    ": this invdrive was built without Python (install pybind11-dev "
                    "python3-dev and rebuild)");
}

}  // namespace invd
