// Values between C++ and Python: observations, ticks and scenes as dicts of numpy arrays, plans
// from arrays or dicts, JSON as Python objects. The GIL must be held.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include "planner/planner.h"
#include "sim/metrics/records.h"
#include "sim/world/camera_rig.h"

namespace invd::py {

// {"time", "images" (uint8 (6, H, W, 3) or None), "cameras", "rig" {"K" (6, 3, 3),
// "camera_to_ego" (6, 4, 4)}, "speed", "accel", "yaw_rate", "command", "target" (2,), "route"
// (6, 2): the route ahead, sim/world/route_ahead.h}.
pybind11::dict observation(const Observation& obs, const CameraRig& rig);
// {"time", "ego" [x, y, yaw], "speed", "route_progress", "off_road", "in_corridor",
//  "wrong_way", "red_light_crossed", "ttc", "collisions" [{agent, class, at_fault, kind}]}.
pybind11::dict tick(const TickRecord& t);
// The ground truth: time, ego, agents, stop lines, route progress, speed limit, command, target
// (world frame).
pybind11::dict scene(const Scene& s);
// Points as an (N, 2) array.
pybind11::array_t<double> pointsArray(const std::vector<Vec2>& pts);
// An (N, 2) array of ego-frame points (dt 0.5 s); a (K, N, 2) array or a list of them with a
// chosen index as (modes, chosen); or a dict {"modes", "chosen", "dt", "scores", "stop"}. Throws
// std::invalid_argument saying what is wrong.
Plan plan(pybind11::handle obj);
pybind11::object fromJson(const nlohmann::json& j);
nlohmann::json toJson(pybind11::handle obj);
// Flushes sys.stdout and sys.stderr (before fork, _exit and at the end of a run).
void flushStreams();

}  // namespace invd::py
