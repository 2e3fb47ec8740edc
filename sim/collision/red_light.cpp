#include "sim/collision/red_light.h"

#include <cmath>

namespace invd {
namespace {
constexpr double kSameLine = 0.01;  // m: stop lines closer than this in s are one line
}  // namespace

bool RedLightMonitor::counted(double s) const {
  for (double c : counted_)
    if (std::abs(c - s) < kSameLine) return true;
  return false;
}

bool RedLightMonitor::update(double front_s_before, double front_s_after,
                             const std::vector<StopLine>& stop_lines) {
  bool crossed = false;
  for (const StopLine& line : stop_lines) {
    if (line.state != LightState::red) continue;
    if (!(front_s_before < line.s && line.s <= front_s_after)) continue;
    if (counted(line.s)) continue;
    counted_.push_back(line.s);
    crossed = true;
  }
  return crossed;
}

}  // namespace invd
