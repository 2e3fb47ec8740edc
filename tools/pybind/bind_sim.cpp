// invdrive.Simulator: reset() -> obs, step(plan) -> (obs, done, info), result(), scene().
#include <pybind11/stl.h>

#include <optional>

#include "sim/loop/config.h"
#include "tools/pybind/bindings.h"
#include "tools/pybind/convert.h"
#include "tools/pybind/step_simulator.h"

namespace invd::py {
namespace pb = pybind11;

namespace {

std::unique_ptr<Simulator> make(const LoadedScenario& scenario, std::optional<int> seed,
                                bool cameras, bool privileged, int width, int height,
                                const std::string& loop_config) {
  SimulatorOptions o;
  o.seed = seed.value_or(-1);
  o.cameras = cameras;
  o.privileged = privileged;
  o.width = width;
  o.height = height;
  if (!loop_config.empty()) o.loop = loadLoopConfig(loop_config);
  return std::make_unique<Simulator>(scenario, o);
}

// The step's ticks, and their infractions gathered: collisions that began, and whether the ego
// was off road, on the wrong way or crossed a red light in any of them.
pb::dict info(const StepOutcome& out) {
  pb::dict d;
  pb::list ticks, collisions;
  bool off_road = false, wrong_way = false, red_light = false, outside = false;
  for (const TickRecord& t : out.ticks) {
    const pb::dict td = tick(t);
    for (pb::handle c : td["collisions"]) collisions.append(c);
    off_road |= t.off_road;
    wrong_way |= t.wrong_way;
    red_light |= t.red_light_crossed;
    outside |= !t.in_corridor;
    ticks.append(td);
  }
  pb::dict inf;
  inf["collisions"] = collisions;
  inf["off_road"] = off_road;
  inf["wrong_way"] = wrong_way;
  inf["red_light"] = red_light;
  inf["outside_corridor"] = outside;
  d["infractions"] = inf;
  d["ticks"] = ticks;
  d["planner_fault"] =
      out.planner_fault.empty() ? pb::object(pb::none()) : pb::object(pb::str(out.planner_fault));
  return d;
}

}  // namespace

void bindSimulator(pb::module_& m) {
  pb::class_<Simulator>(m, "Simulator",
                        "one scenario driven step by step; one started Simulator per process")
      .def(pb::init(&make), pb::arg("scenario"), pb::arg("seed") = pb::none(),
           pb::arg("cameras") = true, pb::arg("privileged") = false,
           pb::arg("width") = CameraRig::kDefaultWidth,
           pb::arg("height") = CameraRig::kDefaultHeight, pb::arg("loop_config") = "")
      .def(
          "reset", [](Simulator& s) { return observation(s.reset(), s.rig()); },
          "starts the drive (the first call also runs the sumo-expert reference): the first "
          "observation")
      .def(
          "step",
          [](Simulator& s, pb::handle plan_obj) {
            Plan p;
            std::string fault;
            try {
              p = plan(plan_obj);
            } catch (const std::exception& e) {
              fault = std::string("the plan cannot be read: ") + e.what();
            }
            const StepOutcome out = s.step(p, fault);
            pb::dict i = info(out);
            const nlohmann::json r = out.done ? s.result() : nlohmann::json();
            const bool failed = out.done && r.value("status", "") != "ok";
            if (out.done) i["ended_by"] = r.value("ended_by", "");
            if (failed) i["error"] = r.value("error", "");
            const pb::object obs =
                failed ? pb::object(pb::none()) : pb::object(observation(out.obs, s.rig()));
            return pb::make_tuple(obs, out.done, i);
          },
          pb::arg("plan"),
          "follows the plan ((N, 2) ego-frame points at 0.5 s, (modes, chosen) or a dict) to "
          "the next planning time: (obs, done, info)")
      .def(
          "result", [](const Simulator& s) { return fromJson(s.result()); },
          "the scenario's result as run-one writes it (after the drive has ended)")
      .def(
          "scene", [](const Simulator& s) { return scene(s.scene()); },
          "the ground-truth scene (privileged=True only)")
      .def_property_readonly("done", &Simulator::done)
      .def_property_readonly("seed", &Simulator::seed)
      .def_property_readonly(
          "rig", [](const Simulator& s) { return observation(Observation{}, s.rig())["rig"]; })
      .def("close", &Simulator::close, "stops the simulation so that another may start");
}

}  // namespace invd::py
