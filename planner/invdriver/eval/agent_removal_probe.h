// Whether a plan reads the scene (open-loop evaluation of ground-truth perception): on samples
// with a lead vehicle on the ego's lane within 30 m, the planner is run again with that vehicle
// removed from its input, and the probe reports how far the plan moves and how much longer it
// gets. Torch-free: the planner is any function from a scene to its chosen plan.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "planner/dataset.h"

namespace invd {

// Half the width of the ego's lane as the lead-vehicle figures read it (m either side of its axis).
constexpr double kLeadLaneHalfWidth = 1.75;

// The nearest vehicle (car, truck, bus, motorcycle) whose centre is 0-30 m ahead of the rear
// axle and at most kLeadLaneHalfWidth to either side; -1 if none.
int leadVehicle(const DatasetSample& sample);

// A lead vehicle (above) and an expert future that covers at least 3 m less in its 3 s than the
// current speed would: the samples where reading the lead matters most.
bool expertSlowsForLead(const DatasetSample& sample);

class AgentRemovalProbe {
 public:
  // The chosen plan's points (ego frame) for a scene.
  using PlanOf = std::function<std::vector<Vec2>(const DatasetSample&)>;
  // Nothing for a sample without a lead; else the planner runs on it and on it without the lead.
  void add(const DatasetSample& sample, const PlanOf& plan);
  // Null before any lead sample; else "samples", "moved_m_median" (mean distance between the
  // two plans' points, median over samples), "moved_m_mean", "longer_m_median" (path length
  // without the lead minus with it), and "lead_distance_m_median".
  nlohmann::json result() const;

 private:
  std::vector<double> moved_, longer_, distance_;
};

}  // namespace invd
