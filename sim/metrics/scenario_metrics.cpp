#include "sim/metrics/scenario_metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "sim/metrics/motion_profile.h"

namespace invd {
namespace {

void countEvents(const RunRecord& run, ScenarioMetrics& m) {
  bool was_off = false;
  size_t off_ticks = 0;
  for (const TickRecord& t : run.ticks) {
    for (const CollisionEvent& c : t.new_collisions) {
      ++m.collisions;
      ++(isVulnerable(c.agent_class) ? m.collisions_pedestrian : m.collisions_vehicle);
      if (c.at_fault) ++m.at_fault_collisions;
    }
    if (t.off_road) {
      ++off_ticks;
      if (!was_off) ++m.off_road_events;
    }
    was_off = t.off_road;
    if (t.red_light_crossed) ++m.red_light;
    if (t.ttc < m.min_ttc) m.min_ttc = std::max(0.0, t.ttc);
  }
  for (const EventOutcome& e : run.events) m.events_skipped += !e.applied;
  m.off_road = off_ticks > 0 ? 1 : 0;
  m.off_road_fraction = run.ticks.empty() ? 0.0 : double(off_ticks) / run.ticks.size();
}

bool credited(const TickRecord& t) { return t.in_corridor && !t.off_road && !t.wrong_way; }

void progress(const RunRecord& run, ScenarioMetrics& m) {
  if (!run.ticks.empty()) {
    const double s0 = run.ticks.front().route_progress;
    const double to_go = run.route_length - s0;
    double high = s0;
    for (const TickRecord& t : run.ticks) {
      if (t.route_progress <= high) continue;
      if (credited(t)) m.progress_m += t.route_progress - high;
      high = t.route_progress;
    }
    if (run.route_completed && credited(run.ticks.back()))
      m.progress_m += std::max(0.0, to_go - (high - s0));
    m.route_completion = to_go > 0 ? std::clamp(m.progress_m / to_go, 0.0, 1.0) : 0.0;
  }
  if (run.expert_progress >= 0) {
    m.progress_ratio = std::min(1.0, std::max(m.progress_m, kProgressThreshold) /
                                         std::max(run.expert_progress, kProgressThreshold));
  }
}

void motion(const RunRecord& run, double dt, ScenarioMetrics& m) {
  const size_t n = run.ticks.size();
  if (n == 0) return;
  const MotionProfile p = motionProfile(run.ticks, dt);
  const std::vector<bool> ok = comfortableTicks(p);
  m.comfort = double(std::count(ok.begin(), ok.end(), true)) / n;
  int changes = 0, last_sign = 0;
  for (double a : p.lat_accel) {
    if (std::abs(a) <= kOscillationMinAccel) continue;
    const int sign = a > 0 ? 1 : -1;
    if (last_sign != 0 && sign != last_sign) ++changes;
    last_sign = sign;
  }
  const double driven = n * dt;
  m.oscillation = changes * 10.0 / driven;
  double overspeed = 0;
  for (const TickRecord& t : run.ticks) {
    if (std::isfinite(t.speed_limit) && t.speed_limit > 0)
      overspeed += std::max(0.0, t.speed - t.speed_limit) * dt;
  }
  m.speed_compliance = std::max(0.0, 1.0 - overspeed / (kMaxOverspeed * driven));
  std::vector<double> wrong(n, 0.0);  // wrong-way distance driven into each tick
  bool was_wrong = false;
  for (size_t i = 0; i < n; ++i) {
    const TickRecord& t = run.ticks[i];
    if (t.wrong_way && !was_wrong) ++m.wrong_way;
    was_wrong = t.wrong_way;
    if (i == 0) continue;
    const double step = (t.ego_pose.position() - run.ticks[i - 1].ego_pose.position()).norm();
    m.distance_m += step;
    if (t.wrong_way) wrong[i] = step;
  }
  const size_t window = std::max<size_t>(1, size_t(std::lround(1.0 / dt)));
  double in_window = 0;
  for (size_t i = 0; i < n; ++i) {
    m.wrong_way_m += wrong[i];
    in_window += wrong[i];
    if (i >= window) in_window -= wrong[i - window];
    m.wrong_way_1s_max_m = std::max(m.wrong_way_1s_max_m, in_window);
  }
}

void timing(const std::vector<double>& ms, ScenarioMetrics& m) {
  if (ms.empty()) return;
  m.planner_ms_mean = std::accumulate(ms.begin(), ms.end(), 0.0) / ms.size();
  std::vector<double> s = ms;
  std::sort(s.begin(), s.end());
  const double pos = 0.95 * (s.size() - 1);
  const size_t lo = static_cast<size_t>(pos);
  const size_t hi = std::min(lo + 1, s.size() - 1);
  m.planner_ms_p95 = s[lo] + (pos - lo) * (s[hi] - s[lo]);
}

}  // namespace

double drivingScore(const ScenarioMetrics& m, bool route_completed) {
  double p = std::pow(0.50, m.collisions_pedestrian) * std::pow(0.60, m.collisions_vehicle) *
             std::pow(0.70, m.red_light);
  if (!route_completed) p *= 0.70;
  return m.route_completion * p;
}

double closedLoopScore(const ScenarioMetrics& m) {
  const double collision = m.at_fault_collisions > 0 ? 0.0 : (m.collisions > 0 ? 0.5 : 1.0);
  const double on_road = m.off_road ? 0.0 : 1.0;
  const double direction =
      m.wrong_way_1s_max_m < kWrongWayFull ? 1.0 : (m.wrong_way_1s_max_m < kWrongWayHalf ? 0.5 : 0);
  const double prog = std::isnan(m.progress_ratio) ? m.route_completion : m.progress_ratio;
  const double making_progress = prog >= kMakingProgressRatio ? 1.0 : 0.0;
  const double ttc = m.min_ttc >= kTtcBound ? 1.0 : 0.0;
  const double comfortable = m.comfort >= 1.0 ? 1.0 : 0.0;
  const double weighted = (5 * prog + 5 * ttc + 4 * m.speed_compliance + 2 * comfortable) / 16;
  return collision * on_road * direction * making_progress * weighted;
}

ScenarioMetrics computeMetrics(const RunRecord& run) {
  ScenarioMetrics m;
  double dt = run.dt;
  const size_t n = run.ticks.size();
  if (dt <= 0) dt = n > 1 ? (run.ticks.back().time - run.ticks.front().time) / (n - 1) : 0.1;
  if (!(dt > 0)) dt = 0.1;
  countEvents(run, m);
  progress(run, m);
  motion(run, dt, m);
  timing(run.planner_ms, m);
  m.driving_score = drivingScore(m, run.route_completed);
  m.cls = closedLoopScore(m);
  m.planner_faults = run.planner_faults;
  const size_t calls = std::max<size_t>(run.planner_ms.size(), size_t(run.planner_faults));
  m.planner_fault_rate = calls ? double(run.planner_faults) / double(calls) : 0.0;
  m.success = run.route_completed && m.collisions == 0 && !m.off_road && m.red_light == 0 &&
              m.wrong_way == 0 && m.planner_faults == 0;
  return m;
}

}  // namespace invd
