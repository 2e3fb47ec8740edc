// One run's result JSON (what run-one writes and the suite reads back): status, ended_by,
// figures, events, timing, and the classes of scenario it belongs to.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/loop/scenario_runner.h"
#include "sim/traffic/network.h"

namespace invd {

// One scenario's result: status, ended_by, figures, events and timing. A failed run keeps its
// error kind and message and the figures of what it reached (failedRunMetrics).
nlohmann::json scenarioResult(const std::string& name, int seed, const ScenarioRun& run);
// The classes of scenario a run belongs to, for the per-class tables: "turn" (a connection of
// the ego route turns left or right), "braking_lead", "cut_in" (its events) and "pedestrian" (a
// pedestrian_crossing event or pedestrian traffic). From the scenario alone, so that every
// planner's run of a scenario is in the same classes.
std::vector<std::string> scenarioClasses(const ScenarioSpec& spec, const RoadNetwork& net);

}  // namespace invd
