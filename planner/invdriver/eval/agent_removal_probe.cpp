#include "planner/invdriver/eval/agent_removal_probe.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "planner/invdriver/eval/median.h"

namespace invd {
namespace {

double pathLength(const std::vector<Vec2>& pts) {
  double len = 0;
  Vec2 prev(0, 0);  // plans start at the rear axle
  for (const auto& p : pts) {
    len += (p - prev).norm();
    prev = p;
  }
  return len;
}

}  // namespace

int leadVehicle(const DatasetSample& s) {
  int best = -1;
  for (size_t i = 0; i < s.agents.size(); ++i) {
    const SampleAgent& a = s.agents[i];
    if (a.cls == AgentClass::pedestrian || a.cls == AgentClass::bicycle) continue;
    if (a.box.x <= 0 || a.box.x > 30 || std::abs(a.box.y) > kLeadLaneHalfWidth) continue;
    if (best < 0 || a.box.x < s.agents[size_t(best)].box.x) best = int(i);
  }
  return best;
}

bool expertSlowsForLead(const DatasetSample& s) {
  if (leadVehicle(s) < 0 || s.ego_future.empty()) return false;
  for (const uint8_t v : s.ego_future_valid)
    if (!v) return false;
  const double horizon = 0.5 * double(s.ego_future.size());
  return pathLength(s.ego_future) < s.speed * horizon - 3.0;
}

void AgentRemovalProbe::add(const DatasetSample& sample, const PlanOf& plan) {
  const int lead = leadVehicle(sample);
  if (lead < 0) return;
  DatasetSample without = sample;
  without.agents.erase(without.agents.begin() + lead);
  const auto with_lead = plan(sample), no_lead = plan(without);
  const size_t n = std::min(with_lead.size(), no_lead.size());
  if (n == 0) return;
  double moved = 0;
  for (size_t i = 0; i < n; ++i) moved += (with_lead[i] - no_lead[i]).norm();
  moved_.push_back(moved / double(n));
  longer_.push_back(pathLength(no_lead) - pathLength(with_lead));
  distance_.push_back(sample.agents[size_t(lead)].box.x);
}

nlohmann::json AgentRemovalProbe::result() const {
  if (moved_.empty()) return nullptr;
  return {
      {"samples", moved_.size()},
      {"moved_m_median", median(moved_)},
      {"moved_m_mean", std::accumulate(moved_.begin(), moved_.end(), 0.0) / double(moved_.size())},
      {"longer_m_median", median(longer_)},
      {"lead_distance_m_median", median(distance_)}};
}

}  // namespace invd
