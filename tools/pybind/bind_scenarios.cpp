// Scenario.load and Suite.load: files loaded and checked as `invdrive check` does.
#include <pybind11/stl.h>

#include "sim/loop/config.h"
#include "tools/pybind/bindings.h"
#include "tools/pybind/step_simulator.h"
#include "tools/suite/suite_jobs.h"

namespace invd::py {
namespace pb = pybind11;

namespace {

struct LoadedSuite {
  std::string path, name;
  std::vector<SuiteJob> jobs;
};

}  // namespace

void bindScenarios(pb::module_& m) {
  static pb::exception<ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  pb::class_<LoadedScenario>(m, "Scenario", "a scenario file, checked against its network")
      .def_static("load", &LoadedScenario::load, pb::arg("path"))
      .def_readonly("path", &LoadedScenario::path)
      .def_property_readonly("name", [](const LoadedScenario& s) { return s.spec.name; })
      .def_property_readonly("duration", [](const LoadedScenario& s) { return s.spec.duration; })
      .def_property_readonly("seed", [](const LoadedScenario& s) { return s.spec.seed; })
      .def("__repr__",
           [](const LoadedScenario& s) { return "<invdrive.Scenario " + s.spec.name + ">"; });
  pb::class_<LoadedSuite>(m, "Suite", "a suite file: its (scenario, seed) runs, all checked")
      .def_static(
          "load",
          [](const std::string& path) {
            LoadedSuite s;
            s.path = path;
            s.jobs = planJobs(path, -1, &s.name);
            return s;
          },
          pb::arg("path"))
      .def_readonly("path", &LoadedSuite::path)
      .def_readonly("name", &LoadedSuite::name)
      .def_property_readonly("runs",
                             [](const LoadedSuite& s) {
                               pb::list out;
                               for (const SuiteJob& j : s.jobs)
                                 out.append(pb::make_tuple(j.scenario_file, j.name, j.seed));
                               return out;
                             })
      .def("__len__", [](const LoadedSuite& s) { return s.jobs.size(); })
      .def("__repr__", [](const LoadedSuite& s) {
        return "<invdrive.Suite " + s.name + ", " + std::to_string(s.jobs.size()) + " runs>";
      });
}

}  // namespace invd::py
