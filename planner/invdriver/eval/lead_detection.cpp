#include "planner/invdriver/eval/lead_detection.h"

#include <cmath>
#include <limits>

#include "planner/invdriver/eval/agent_removal_probe.h"
#include "planner/invdriver/eval/median.h"

namespace invd {
namespace {

double medianAbs(std::vector<double> v) {
  for (double& x : v) x = std::abs(x);
  return median(std::move(v));
}

}  // namespace

void LeadDetection::add(const DatasetSample& gt, const OpenLoopPrediction& p) {
  const int lead = leadVehicle(gt);
  if (lead < 0) return;
  const Box2& truth = gt.agents[size_t(lead)].box;
  const int bin = std::min(kBins - 1, int(truth.x / kBinMetres));
  Bin& b = bins_[size_t(bin)];
  ++b.samples;
  bool found = false;
  double matched = std::numeric_limits<double>::infinity(), matched_speed = 0;
  double nearest_x = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < p.agents.size(); ++i) {
    if (i >= p.agent_scores.size() || p.agent_scores[i] < score_threshold_) continue;
    const Box2& q = p.agents[i].box;
    const double d = std::hypot(q.x - truth.x, q.y - truth.y);
    if (d <= match_distance_) found = true;
    if (d <= match_distance_ && d < matched) {
      matched = d;
      matched_speed = p.agents[i].velocity.norm();
    }
    // In the ego's lane, as leadVehicle reads it, and ahead of the rear axle.
    if (q.x > 0 && std::abs(q.y) <= kLeadLaneHalfWidth &&
        std::abs(q.x - truth.x) < std::abs(nearest_x - truth.x))
      nearest_x = q.x;
  }
  if (found) {
    ++b.found;
    b.speed_errors.push_back(matched_speed - gt.agents[size_t(lead)].velocity.norm());
  }
  if (std::isfinite(nearest_x)) b.x_errors.push_back(nearest_x - truth.x);
}

nlohmann::json LeadDetection::result() const {
  int total = 0;
  for (const Bin& b : bins_) total += b.samples;
  if (total == 0) return nullptr;
  nlohmann::json out{{"score_threshold", score_threshold_},
                     {"match_distance_m", match_distance_},
                     {"bins", nlohmann::json::array()}};
  for (int k = 0; k < kBins; ++k) {
    const Bin& b = bins_[size_t(k)];
    out["bins"].push_back(
        {{"from_m", kBinMetres * k},
         {"to_m", kBinMetres * (k + 1)},
         {"samples", b.samples},
         {"found", b.samples ? nlohmann::json(double(b.found) / b.samples) : nlohmann::json()},
         {"in_lane", b.x_errors.size()},
         {"x_error_m_median",
          b.x_errors.empty() ? nlohmann::json() : nlohmann::json(median(b.x_errors))},
         {"speed_error_m_s_median",
          b.speed_errors.empty() ? nlohmann::json() : nlohmann::json(median(b.speed_errors))},
         {"speed_abs_error_m_s_median",
          b.speed_errors.empty() ? nlohmann::json() : nlohmann::json(medianAbs(b.speed_errors))}});
  }
  return out;
}

}  // namespace invd
