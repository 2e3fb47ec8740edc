// What the loop accepts from a planner: a plan is checked before the ego follows it, and a
// refused plan (or a throw) is replaced by braking to a stop along the ego's lane.
#pragma once

#include <string>

#include "planner/planner.h"

namespace invd {

constexpr double kMaxPlanSpeed = 60.0;   // m/s between consecutive plan points
constexpr double kMaxPlanReach = 200.0;  // m from the ego

// Empty when the plan is valid: a chosen mode that exists, at least 2 finite points, a finite
// dt > 0 (strictly increasing times), no step faster than kMaxPlanSpeed (the first from the ego)
// and no point beyond kMaxPlanReach. Otherwise the first reason it is not.
std::string planFault(const Plan& plan);

// The fallback after a fault: brake at `decel` to a stop along the route's lane from the ego's
// position on it (straight ahead when the ego is more than 3 m off that lane), `points` points
// dt apart, ego frame.
Plan brakePlan(const Scene& scene, double decel, double dt = 0.5, int points = 6);

}  // namespace invd
