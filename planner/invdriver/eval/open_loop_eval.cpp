#include "planner/invdriver/eval/open_loop_eval.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "planner/invdriver/eval/open_loop_ap.h"
#include "planner/invdriver/eval/open_loop_geometry.h"

namespace invd {
using nlohmann::json;

namespace {

constexpr int kMapClassCount = 3, kAgentClassCount = 6;
const char* const kMapClassNames[kMapClassCount] = {"divider", "ped_crossing", "boundary"};

constexpr double kStepSeconds = 0.5;  // between future points (dataset.h kFutureSteps)

json meanOrNull(double sum, double n) { return n > 0 ? json(sum / n) : json(nullptr); }

// NAME_jerk (RMS, m/s^3) and NAME_oscillation (share of flips), each with its NAME_..._gt.
void roughnessFigures(const std::string& name, const Roughness& pred, const Roughness& gt,
                      json& r) {
  auto rms = [](const Roughness& x) {
    return x.jerk_n > 0 ? json(std::sqrt(x.jerk_sq_sum / x.jerk_n)) : json(nullptr);
  };
  r[name + "_jerk"] = rms(pred);
  r[name + "_jerk_gt"] = rms(gt);
  r[name + "_oscillation"] = meanOrNull(pred.flips, pred.pairs);
  r[name + "_oscillation_gt"] = meanOrNull(gt.flips, gt.pairs);
}

// Mean over the first `steps` per-step rates (steps without samples are left out).
json stepMean(const std::vector<double>& sum, const std::vector<double>& n, size_t steps) {
  double acc = 0;
  int k = 0;
  for (size_t t = 0; t < steps && t < sum.size(); ++t)
    if (n[t] > 0) {
      acc += sum[t] / n[t];
      ++k;
    }
  return k > 0 ? json(acc / k) : json(nullptr);
}

json meanOfNonNull(const std::vector<json>& v) {
  double acc = 0;
  int k = 0;
  for (const auto& x : v)
    if (x.is_number()) {
      acc += x.get<double>();
      ++k;
    }
  return k > 0 ? json(acc / k) : json(nullptr);
}

// Step t's weight in the mean of the 1, 2 and 3 s figures (each the mean of its first 2 s steps).
double horizonWeight(size_t t) {
  double w = 0;
  for (size_t s = 1; s <= 3; ++s)
    if (t < 2 * s) w += 1.0 / double(2 * s);
  return w / 3;
}

// The GT agent boxes at future step t (heading from the motion, else the last heading).
std::vector<std::vector<Box2>> agentFutureBoxes(const DatasetSample& gt, size_t steps) {
  std::vector<std::vector<Box2>> out(steps);
  for (const auto& a : gt.agents) {
    Vec2 prev = a.box.centre();
    double yaw = a.box.yaw;
    for (size_t t = 0; t < steps && t < a.future.size(); ++t) {
      if (t >= a.future_valid.size() || !a.future_valid[t]) continue;
      const Vec2 d = a.future[t] - prev;
      if (d.norm() > 0.2) yaw = std::atan2(d.y(), d.x());
      prev = a.future[t];
      out[t].push_back({a.future[t].x(), a.future[t].y(), yaw, a.box.length, a.box.width});
    }
  }
  return out;
}

bool anyOverlap(const Box2& b, const std::vector<Box2>& others) {
  for (const auto& o : others)
    if (boxesIntersect(b, o)) return true;
  return false;
}

std::vector<Vec2> withOrigin(const std::vector<Vec2>& pts) {
  std::vector<Vec2> v{Vec2(0, 0)};
  v.insert(v.end(), pts.begin(), pts.end());
  return v;
}

}  // namespace

const std::vector<SampleFigure>& sampleFigures() {
  static const std::vector<SampleFigure> figures = {
      {"l2_avg", false},      {"col_avg", false},           {"smooth_plan", false},
      {"plan_jerk", true},    {"plan_oscillation", false},  {"smooth_map", false},
      {"map_chamfer", false}, {"min_ade", false},           {"min_fde", false},
      {"motion_jerk", true},  {"motion_oscillation", false}};
  return figures;
}

std::vector<double> OpenLoopEvaluator::totals() const {
  double l2 = 0, l2_n = 0, hit = 0, col_n = 0;
  for (size_t t = 0; t < l2_sum_.size(); ++t) {
    const double w = horizonWeight(t);
    l2 += w * l2_sum_[t], l2_n += w * l2_n_[t], hit += w * col_hit_[t], col_n += w * col_n_[t];
  }
  const double motion_n = double(motion_n_);
  return {l2,
          l2_n,
          hit,
          col_n,
          smooth_plan_[0],
          smooth_plan_[1],
          rough_plan_.jerk_sq_sum,
          rough_plan_.jerk_n,
          rough_plan_.flips,
          rough_plan_.pairs,
          smooth_map_[0],
          smooth_map_[1],
          map_chamfer_[0],
          map_chamfer_[1],
          ade_sum_,
          motion_n,
          fde_sum_,
          motion_n,
          rough_motion_.jerk_sq_sum,
          rough_motion_.jerk_n,
          rough_motion_.flips,
          rough_motion_.pairs};
}

json OpenLoopEvaluator::samplesJson() const {
  json out = json::object();
  const auto& figures = sampleFigures();
  for (size_t f = 0; f < figures.size(); ++f) {
    std::vector<double> num, den;
    for (const auto& s : per_sample_) num.push_back(s[2 * f]), den.push_back(s[2 * f + 1]);
    out[figures[f].name] = {{"root", figures[f].root}, {"num", num}, {"den", den}};
  }
  return out;
}

OpenLoopEvaluator::OpenLoopEvaluator(const OpenLoopOptions& options)
    : opt_(options),
      l2_sum_(kFutureSteps, 0),
      l2_n_(kFutureSteps, 0),
      col_hit_(kFutureSteps, 0),
      col_n_(kFutureSteps, 0),
      map_dets_(kMapClassCount),
      agent_dets_(kAgentClassCount + 1),
      map_gts_(kMapClassCount, 0),
      agent_gts_(kAgentClassCount + 1, 0) {}

void OpenLoopEvaluator::add(const DatasetSample& gt, const OpenLoopPrediction& p) {
  std::vector<double> added = totals();
  ++samples_;
  addPlan(gt, p);
  if (p.perception) {
    ++perception_samples_;
    addMap(gt, p);
    addDetection(gt, p);
    addMotion(gt, p);
  }
  const std::vector<double> after = totals();
  for (size_t i = 0; i < added.size(); ++i) added[i] = after[i] - added[i];
  per_sample_.push_back(std::move(added));
}

void OpenLoopEvaluator::addPlan(const DatasetSample& gt, const OpenLoopPrediction& p) {
  const size_t steps = size_t(kFutureSteps);

  // Planning: samples whose expert future is valid over the whole horizon (VAD's fut_valid_flag).
  bool valid = gt.ego_future.size() >= steps && gt.ego_future_valid.size() >= steps;
  for (size_t t = 0; valid && t < steps; ++t) valid = gt.ego_future_valid[t] != 0;
  if (valid && !p.plan.empty()) {
    ++plan_samples_;
    const size_t n = std::min(steps, p.plan.size());
    const std::vector<Vec2> expert(gt.ego_future.begin(), gt.ego_future.begin() + long(steps));
    const auto plan_boxes = egoBoxesAlong(p.plan, opt_.ego);
    const auto expert_boxes = egoBoxesAlong(expert, opt_.ego);
    const auto agents = agentFutureBoxes(gt, steps);
    for (size_t t = 0; t < n; ++t) {
      l2_sum_[t] += (p.plan[t] - expert[t]).norm();
      l2_n_[t] += 1;
      if (anyOverlap(expert_boxes[t], agents[t])) continue;  // the expert itself collides
      col_n_[t] += 1;
      col_hit_[t] += anyOverlap(plan_boxes[t], agents[t]) ? 1 : 0;
    }
    const auto hp =
        headingChanges(withOrigin(std::vector<Vec2>(p.plan.begin(), p.plan.begin() + long(n))));
    smooth_plan_[0] += hp.first;
    smooth_plan_[1] += hp.second;
    const auto hg = headingChanges(withOrigin(expert));
    smooth_plan_gt_[0] += hg.first;
    smooth_plan_gt_[1] += hg.second;
    rough_plan_ += trajectoryRoughness(
        withOrigin(std::vector<Vec2>(p.plan.begin(), p.plan.begin() + long(n))), kStepSeconds);
    rough_plan_gt_ += trajectoryRoughness(withOrigin(expert), kStepSeconds);
  }
}

void OpenLoopEvaluator::addMap(const DatasetSample& gt, const OpenLoopPrediction& p) {
  // Map: per class, MapTR's matching in score order at each Chamfer threshold.
  const size_t nth = opt_.map_thresholds.size();
  for (int c = 0; c < kMapClassCount; ++c) {
    std::vector<const SampleMapElement*> g;
    for (const auto& m : gt.map)
      if (int(m.cls) == c && m.points.size() >= 2) g.push_back(&m);
    std::vector<size_t> pi;
    for (size_t i = 0; i < p.map.size(); ++i)
      if (int(p.map[i].cls) == c && !p.map[i].points.empty()) pi.push_back(i);
    std::stable_sort(pi.begin(), pi.end(),
                     [&](size_t a, size_t b) { return p.map_scores[a] > p.map_scores[b]; });
    map_gts_[size_t(c)] += g.size();
    std::vector<std::vector<double>> d(pi.size(), std::vector<double>(g.size()));
    for (size_t i = 0; i < pi.size(); ++i)
      for (size_t j = 0; j < g.size(); ++j)
        d[i][j] = chamferDistance(p.map[pi[i]].points, p.map[pi[i]].closed, g[j]->points,
                                  g[j]->closed, opt_.chamfer_points);
    std::vector<Det> dets(pi.size());
    for (size_t i = 0; i < pi.size(); ++i) {
      dets[i].score = p.map_scores[pi[i]];
      dets[i].tp.assign(nth, 0);
    }
    for (size_t k = 0; k < nth; ++k) {
      std::vector<uint8_t> covered(g.size(), 0);
      for (size_t i = 0; i < pi.size(); ++i) {
        if (g.empty()) break;
        const size_t j = size_t(std::min_element(d[i].begin(), d[i].end()) - d[i].begin());
        if (d[i][j] <= opt_.map_thresholds[k] && !covered[j]) {
          covered[j] = 1;
          dets[i].tp[k] = 1;
        }
      }
    }
    map_dets_[size_t(c)].insert(map_dets_[size_t(c)].end(), dets.begin(), dets.end());
    for (size_t i = 0; i < pi.size() && !g.empty(); ++i)
      if (p.map_scores[pi[i]] >= opt_.score_threshold) {
        map_chamfer_[0] += *std::min_element(d[i].begin(), d[i].end());
        map_chamfer_[1] += 1;
      }
  }
  // Smoothness of the map polylines (confident predictions; every GT element).
  for (size_t i = 0; i < p.map.size(); ++i) {
    if (p.map_scores[i] < opt_.score_threshold) continue;
    const auto h = headingChanges(p.map[i].points);
    smooth_map_[0] += h.first;
    smooth_map_[1] += h.second;
  }
  for (const auto& m : gt.map) {
    const auto h = headingChanges(m.points);
    smooth_map_gt_[0] += h.first;
    smooth_map_gt_[1] += h.second;
  }
}

void OpenLoopEvaluator::addDetection(const DatasetSample& gt, const OpenLoopPrediction& p) {
  // Detection: per class, greedy in score order to the nearest unmatched centre (nuScenes), and
  // once more with every class as one (c == kAgentClassCount: class-agnostic).
  const size_t ndt = opt_.det_thresholds.size();
  for (int c = 0; c <= kAgentClassCount; ++c) {
    auto counts = [c](AgentClass k) { return c == kAgentClassCount || int(k) == c; };
    std::vector<Vec2> g;
    for (const auto& a : gt.agents)
      if (counts(a.cls)) g.push_back(a.box.centre());
    std::vector<size_t> pi;
    for (size_t i = 0; i < p.agents.size(); ++i)
      if (counts(p.agents[i].cls)) pi.push_back(i);
    std::stable_sort(pi.begin(), pi.end(),
                     [&](size_t a, size_t b) { return p.agent_scores[a] > p.agent_scores[b]; });
    agent_gts_[size_t(c)] += g.size();
    std::vector<Det> dets(pi.size());
    for (size_t i = 0; i < pi.size(); ++i) {
      dets[i].score = p.agent_scores[pi[i]];
      dets[i].tp.assign(ndt, 0);
    }
    for (size_t k = 0; k < ndt; ++k) {
      std::vector<uint8_t> taken(g.size(), 0);
      for (size_t i = 0; i < pi.size(); ++i) {
        double best = 1e300;
        size_t bj = 0;
        for (size_t j = 0; j < g.size(); ++j) {
          const double dist = (p.agents[pi[i]].box.centre() - g[j]).norm();
          if (!taken[j] && dist < best) {
            best = dist;
            bj = j;
          }
        }
        if (best < opt_.det_thresholds[k]) {
          taken[bj] = 1;
          dets[i].tp[k] = 1;
        }
      }
    }
    agent_dets_[size_t(c)].insert(agent_dets_[size_t(c)].end(), dets.begin(), dets.end());
  }
}

void OpenLoopEvaluator::addMotion(const DatasetSample& gt, const OpenLoopPrediction& p) {
  // Roughness of the confident agents' most probable futures, and of the ground truth's complete
  // futures.
  for (size_t i = 0; i < p.agents.size() && i < p.futures.size(); ++i) {
    if (p.agent_scores[i] < opt_.score_threshold || p.futures[i].empty()) continue;
    const auto& sc = i < p.future_scores.size() ? p.future_scores[i] : std::vector<double>();
    const size_t best = sc.size() == p.futures[i].size()
                            ? size_t(std::max_element(sc.begin(), sc.end()) - sc.begin())
                            : 0;
    std::vector<Vec2> path{p.agents[i].box.centre()};
    path.insert(path.end(), p.futures[i][best].begin(), p.futures[i][best].end());
    rough_motion_ += trajectoryRoughness(path, kStepSeconds);
  }
  for (const auto& a : gt.agents) {
    bool complete =
        a.future.size() >= size_t(kFutureSteps) && a.future_valid.size() >= a.future.size();
    for (size_t t = 0; complete && t < a.future.size(); ++t) complete = a.future_valid[t] != 0;
    if (!complete) continue;
    std::vector<Vec2> path{a.box.centre()};
    path.insert(path.end(), a.future.begin(), a.future.end());
    rough_motion_gt_ += trajectoryRoughness(path, kStepSeconds);
  }
  // Motion: GT agents with a future, matched greedily by centre distance to confident
  // predictions; best of the modes.
  struct Pair {
    double d;
    size_t g, p;
  };
  std::vector<Pair> pairs;
  for (size_t j = 0; j < gt.agents.size(); ++j) {
    const auto& a = gt.agents[j];
    bool any = false;
    for (size_t t = 0; t < a.future_valid.size() && t < a.future.size(); ++t)
      any |= a.future_valid[t] != 0;
    if (!any) continue;
    for (size_t i = 0; i < p.agents.size(); ++i) {
      if (p.agent_scores[i] < opt_.score_threshold || i >= p.futures.size() || p.futures[i].empty())
        continue;
      const double d = (p.agents[i].box.centre() - a.box.centre()).norm();
      if (d < opt_.match_distance) pairs.push_back({d, j, i});
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const Pair& a, const Pair& b) { return a.d < b.d; });
  std::vector<uint8_t> g_used(gt.agents.size(), 0), p_used(p.agents.size(), 0);
  for (const auto& pr : pairs) {
    if (g_used[pr.g] || p_used[pr.p]) continue;
    g_used[pr.g] = p_used[pr.p] = 1;
    const auto& a = gt.agents[pr.g];
    double min_ade = 1e300, min_fde = 1e300;
    for (const auto& mode : p.futures[pr.p]) {
      double acc = 0, fde = 0;
      int n = 0;
      for (size_t t = 0; t < a.future.size() && t < a.future_valid.size() && t < mode.size(); ++t) {
        if (!a.future_valid[t]) continue;
        const double e = (mode[t] - a.future[t]).norm();
        acc += e;
        ++n;
        fde = e;
      }
      if (n == 0) continue;
      min_ade = std::min(min_ade, acc / n);
      min_fde = std::min(min_fde, fde);
    }
    if (min_ade > 1e299) continue;
    ade_sum_ += min_ade;
    fde_sum_ += min_fde;
    ++motion_n_;
    if (min_fde > opt_.miss_distance) ++misses_;
  }
}

json OpenLoopEvaluator::result() const {
  json r;
  r["samples"] = samples_;
  r["plan_samples"] = plan_samples_;
  std::vector<json> l2, col;
  for (int s = 1; s <= 3; ++s) {
    l2.push_back(stepMean(l2_sum_, l2_n_, size_t(2 * s)));
    col.push_back(stepMean(col_hit_, col_n_, size_t(2 * s)));
    r["l2_" + std::to_string(s) + "s"] = l2.back();
    r["col_" + std::to_string(s) + "s"] = col.back();
  }
  r["l2_avg"] = meanOfNonNull(l2);
  r["col_avg"] = meanOfNonNull(col);
  r["smooth_plan"] = meanOrNull(smooth_plan_[0], smooth_plan_[1]);
  r["smooth_plan_gt"] = meanOrNull(smooth_plan_gt_[0], smooth_plan_gt_[1]);
  roughnessFigures("plan", rough_plan_, rough_plan_gt_, r);

  const bool perc = perception_samples_ > 0;
  // One class's AP averaged over the matching thresholds; null without ground truth.
  using ApFn = double (*)(std::vector<std::pair<double, bool>>, size_t);
  auto classAp = [perc](const std::vector<Det>& dets, size_t num_gt, size_t thresholds,
                        ApFn ap_of) -> json {
    if (!perc || num_gt == 0) return nullptr;
    double acc = 0;
    for (size_t k = 0; k < thresholds; ++k) {
      std::vector<std::pair<double, bool>> d;
      for (const auto& det : dets) d.emplace_back(det.score, det.tp[k] != 0);
      acc += ap_of(d, num_gt);
    }
    return acc / double(thresholds);
  };
  std::vector<json> map_aps;
  for (int c = 0; c < kMapClassCount; ++c) {
    const json ap =
        classAp(map_dets_[size_t(c)], map_gts_[size_t(c)], opt_.map_thresholds.size(), apArea);
    r[std::string("map_ap_") + kMapClassNames[c]] = ap;
    map_aps.push_back(ap);
  }
  r["map_map"] = meanOfNonNull(map_aps);
  // Detection AP per class, their mean, and class-agnostic.
  std::vector<json> det_aps;
  for (int c = 0; c <= kAgentClassCount; ++c) {
    const json ap = classAp(agent_dets_[size_t(c)], agent_gts_[size_t(c)],
                            opt_.det_thresholds.size(), apNuScenes);
    if (c == kAgentClassCount) {
      r["det_ap_agnostic"] = ap;
    } else {
      r[std::string("det_ap_") + toString(AgentClass(c))] = ap;
      det_aps.push_back(ap);
    }
  }
  r["det_ap"] = meanOfNonNull(det_aps);
  const double mn = perc ? double(motion_n_) : 0;
  r["min_ade"] = meanOrNull(ade_sum_, mn);
  r["min_fde"] = meanOrNull(fde_sum_, mn);
  r["miss_rate"] = meanOrNull(double(misses_), mn);
  r["motion_matched"] = perc ? json(motion_n_) : json(nullptr);
  r["smooth_map"] = perc ? meanOrNull(smooth_map_[0], smooth_map_[1]) : json(nullptr);
  r["smooth_map_gt"] = perc ? meanOrNull(smooth_map_gt_[0], smooth_map_gt_[1]) : json(nullptr);
  r["map_chamfer"] = perc ? meanOrNull(map_chamfer_[0], map_chamfer_[1]) : json(nullptr);
  if (perc) roughnessFigures("motion", rough_motion_, rough_motion_gt_, r);
  return r;
}

}  // namespace invd
