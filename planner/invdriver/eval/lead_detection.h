// Does perception see the lead vehicle? On samples with a lead on the ego's lane (leadVehicle),
// per range of the lead (0-10, 10-20, 20-30 m): the share whose lead has a predicted agent
// (score at least the threshold) within a match distance of its centre, and the median
// longitudinal error of the prediction in the ego's lane nearest to it, and the matched
// prediction's speed minus the lead's (a single frame cannot see speed: a braking or stopped
// lead predicted at traffic speed is not braked for). Braking leads are where
// the camera model fails in closed loop; this separates "not seen" from "seen, not acted on".
// Torch-free.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <vector>

#include "planner/dataset.h"
#include "planner/invdriver/eval/prediction.h"

namespace invd {

class LeadDetection {
 public:
  static constexpr int kBins = 3;           // 0-10, 10-20, 20-30 m ahead
  static constexpr double kBinMetres = 10;  // width of a range bin
  explicit LeadDetection(double score_threshold = 0.1, double match_distance = 2.0)
      : score_threshold_(score_threshold), match_distance_(match_distance) {}
  void add(const DatasetSample& gt, const OpenLoopPrediction& p);
  // {"score_threshold", "match_distance_m", "bins": [{"from_m", "to_m", "samples", "found"
  // (share, null without samples), "x_error_m_median" (predicted minus true, null where no
  // prediction lay in the lane), "in_lane", "speed_error_m_s_median" and
  // "speed_abs_error_m_s_median" (matched leads; null without)}]}; null before any sample.
  nlohmann::json result() const;

 private:
  struct Bin {
    int samples = 0, found = 0;
    std::vector<double> x_errors, speed_errors;
  };
  double score_threshold_, match_distance_;
  std::array<Bin, kBins> bins_{};
};

}  // namespace invd
