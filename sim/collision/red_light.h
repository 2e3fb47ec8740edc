// Red-light infractions: the ego front crossing a signalised stop line on its route while the
// signal is red, each stop line counted once per scenario.
#pragma once

#include <vector>

#include "sim/world/types.h"

namespace invd {

class RedLightMonitor {
 public:
  // True when, during this tick, the ego front arc length moved over a stop line
  // (front_s_before < line.s <= front_s_after) whose state is red, and that line has not been
  // counted before. Stop lines are told apart by their arc length s along the route.
  bool update(double front_s_before, double front_s_after, const std::vector<StopLine>& stop_lines);

  int count() const { return static_cast<int>(counted_.size()); }
  void reset() { counted_.clear(); }

 private:
  bool counted(double s) const;
  std::vector<double> counted_;  // s of the stop lines already counted
};

}  // namespace invd
