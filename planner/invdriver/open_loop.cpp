#include "planner/invdriver/open_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "planner/baselines.h"
#include "planner/invdriver/batch.h"
#include "planner/invdriver/dataset_index.h"
#include "planner/invdriver/ego_mlp.h"
#include "planner/invdriver/layers.h"
#include "planner/invdriver/runtime.h"
#include "sim/world/polyline.h"

namespace invd {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMinSegment = 0.1;  // m: shorter segments have no heading
constexpr int kMapClassCount = 3, kAgentClassCount = 6;
const char* const kMapClassNames[kMapClassCount] = {"divider", "ped_crossing", "boundary"};

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

json meanOrNull(double sum, double n) { return n > 0 ? json(sum / n) : json(nullptr); }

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

// --- pieces -------------------------------------------------------------------------------------

Polyline resampleForChamfer(const Polyline& line, bool closed, int n) {
  if (line.empty()) return {};
  Polyline l = line;
  if (closed && l.size() > 2) l.push_back(l.front());
  if (l.size() < 2 || length(l) < 1e-9) return Polyline(size_t(n), line.front());
  return resample(l, size_t(std::max(2, n)));
}

double chamferDistance(const Polyline& a, bool a_closed, const Polyline& b, bool b_closed, int n) {
  const Polyline pa = resampleForChamfer(a, a_closed, n), pb = resampleForChamfer(b, b_closed, n);
  if (pa.empty() || pb.empty()) return 1e9;
  auto directed = [](const Polyline& x, const Polyline& y) {
    double acc = 0;
    for (const auto& p : x) {
      double best = 1e300;
      for (const auto& q : y) best = std::min(best, (p - q).squaredNorm());
      acc += std::sqrt(best);
    }
    return acc / double(x.size());
  };
  return 0.5 * (directed(pa, pb) + directed(pb, pa));
}

bool boxesIntersect(const Box2& a, const Box2& b) {
  const auto ca = a.corners(), cb = b.corners();
  for (const Box2* box : {&a, &b})
    for (double ang : {box->yaw, box->yaw + kPi / 2}) {
      const Vec2 axis(std::cos(ang), std::sin(ang));
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const auto& p : ca) {
        amin = std::min(amin, p.dot(axis));
        amax = std::max(amax, p.dot(axis));
      }
      for (const auto& p : cb) {
        bmin = std::min(bmin, p.dot(axis));
        bmax = std::max(bmax, p.dot(axis));
      }
      if (amax < bmin || bmax < amin) return false;
    }
  return true;
}

std::vector<Box2> egoBoxesAlong(const std::vector<Vec2>& pts, const EgoGeometry& ego) {
  std::vector<Box2> out;
  Vec2 prev(0, 0);
  double yaw = 0;
  for (const auto& p : pts) {
    const Vec2 d = p - prev;
    if (d.norm() > kMinSegment) yaw = std::atan2(d.y(), d.x());
    prev = p;
    const Vec2 c = p + ego.rear_axle_to_centre * Vec2(std::cos(yaw), std::sin(yaw));
    out.push_back({c.x(), c.y(), yaw, ego.length, ego.width});
  }
  return out;
}

std::pair<double, double> headingChanges(const std::vector<Vec2>& pts) {
  double sum = 0, n = 0;
  bool have = false;
  double last = 0;
  for (size_t i = 1; i < pts.size(); ++i) {
    const Vec2 d = pts[i] - pts[i - 1];
    if (d.norm() < kMinSegment) continue;
    const double h = std::atan2(d.y(), d.x());
    if (have) {
      sum += std::abs(wrap(h - last));
      n += 1;
    }
    last = h;
    have = true;
  }
  return {sum, n};
}

namespace {
// Sorted by descending score (stable), cumulative precision and recall.
void precisionRecall(std::vector<std::pair<double, bool>>& dets, size_t num_gt,
                     std::vector<double>& prec, std::vector<double>& rec) {
  std::stable_sort(dets.begin(), dets.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  double tp = 0, fp = 0;
  for (const auto& d : dets) {
    (d.second ? tp : fp) += 1;
    prec.push_back(tp / (tp + fp));
    rec.push_back(tp / double(num_gt));
  }
}
}  // namespace

double apArea(std::vector<std::pair<double, bool>> dets, size_t num_gt) {
  if (num_gt == 0 || dets.empty()) return 0;
  std::vector<double> prec, rec;
  precisionRecall(dets, num_gt, prec, rec);
  std::vector<double> mrec{0}, mpre{0};
  mrec.insert(mrec.end(), rec.begin(), rec.end());
  mpre.insert(mpre.end(), prec.begin(), prec.end());
  mrec.push_back(1);
  mpre.push_back(0);
  for (size_t i = mpre.size() - 1; i > 0; --i) mpre[i - 1] = std::max(mpre[i - 1], mpre[i]);
  double ap = 0;
  for (size_t i = 0; i + 1 < mrec.size(); ++i)
    if (mrec[i + 1] != mrec[i]) ap += (mrec[i + 1] - mrec[i]) * mpre[i + 1];
  return ap;
}

double apNuScenes(std::vector<std::pair<double, bool>> dets, size_t num_gt) {
  if (num_gt == 0 || dets.empty()) return 0;
  std::vector<double> prec, rec;
  precisionRecall(dets, num_gt, prec, rec);
  const double min_recall = 0.1, min_precision = 0.1;
  // np.interp(linspace(0, 1, 101), rec, prec, right=0)
  std::vector<double> interp;
  for (int i = 0; i <= 100; ++i) {
    const double x = i / 100.0;
    double v;
    if (x > rec.back() + 1e-12) {
      v = 0;
    } else if (x <= rec.front()) {
      v = prec.front();
    } else {
      const size_t j = size_t(std::upper_bound(rec.begin(), rec.end(), x) - rec.begin()) - 1;
      if (j + 1 >= rec.size()) {
        v = prec[j];
      } else {
        const double f = (x - rec[j]) / (rec[j + 1] - rec[j]);
        v = prec[j] + f * (prec[j + 1] - prec[j]);
      }
    }
    interp.push_back(v);
  }
  double acc = 0;
  int k = 0;
  for (size_t i = size_t(std::lround(100 * min_recall)) + 1; i < interp.size(); ++i, ++k)
    acc += std::max(0.0, interp[i] - min_precision);
  return k > 0 ? acc / k / (1 - min_precision) : 0;
}

// --- the evaluator ------------------------------------------------------------------------------

OpenLoopEvaluator::OpenLoopEvaluator(const OpenLoopOptions& options)
    : opt_(options),
      l2_sum_(kFutureSteps, 0),
      l2_n_(kFutureSteps, 0),
      col_hit_(kFutureSteps, 0),
      col_n_(kFutureSteps, 0),
      map_dets_(kMapClassCount),
      agent_dets_(kAgentClassCount),
      map_gts_(kMapClassCount, 0),
      agent_gts_(kAgentClassCount, 0) {}

void OpenLoopEvaluator::add(const DatasetSample& gt, const OpenLoopPrediction& p) {
  ++samples_;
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
  }
  if (!p.perception) return;
  ++perception_samples_;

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
  }

  // Detection: per class, greedy in score order to the nearest unmatched centre (nuScenes).
  const size_t ndt = opt_.det_thresholds.size();
  for (int c = 0; c < kAgentClassCount; ++c) {
    std::vector<Vec2> g;
    for (const auto& a : gt.agents)
      if (int(a.cls) == c) g.push_back(a.box.centre());
    std::vector<size_t> pi;
    for (size_t i = 0; i < p.agents.size(); ++i)
      if (int(p.agents[i].cls) == c) pi.push_back(i);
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

const std::vector<std::string>& OpenLoopEvaluator::figureNames() {
  static const std::vector<std::string> names = {
      "l2_1s",           "l2_2s",      "l2_3s",      "l2_avg",         "col_1s",
      "col_2s",          "col_3s",     "col_avg",    "map_ap_divider", "map_ap_ped_crossing",
      "map_ap_boundary", "map_map",    "det_ap",     "min_ade",        "min_fde",
      "miss_rate",       "smooth_map", "smooth_plan"};
  return names;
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

  const bool perc = perception_samples_ > 0;
  std::vector<json> map_aps;
  for (int c = 0; c < kMapClassCount; ++c) {
    json ap = nullptr;
    if (perc && map_gts_[size_t(c)] > 0) {
      double acc = 0;
      for (size_t k = 0; k < opt_.map_thresholds.size(); ++k) {
        std::vector<std::pair<double, bool>> d;
        for (const auto& det : map_dets_[size_t(c)]) d.emplace_back(det.score, det.tp[k] != 0);
        acc += apArea(d, map_gts_[size_t(c)]);
      }
      ap = acc / double(opt_.map_thresholds.size());
    }
    r[std::string("map_ap_") + kMapClassNames[c]] = ap;
    map_aps.push_back(ap);
  }
  r["map_map"] = meanOfNonNull(map_aps);
  std::vector<json> det_aps;
  for (int c = 0; c < kAgentClassCount; ++c) {
    if (!perc || agent_gts_[size_t(c)] == 0) continue;
    double acc = 0;
    for (size_t k = 0; k < opt_.det_thresholds.size(); ++k) {
      std::vector<std::pair<double, bool>> d;
      for (const auto& det : agent_dets_[size_t(c)]) d.emplace_back(det.score, det.tp[k] != 0);
      acc += apNuScenes(d, agent_gts_[size_t(c)]);
    }
    det_aps.push_back(acc / double(opt_.det_thresholds.size()));
  }
  r["det_ap"] = meanOfNonNull(det_aps);
  const double mn = perc ? double(motion_n_) : 0;
  r["min_ade"] = meanOrNull(ade_sum_, mn);
  r["min_fde"] = meanOrNull(fde_sum_, mn);
  r["miss_rate"] = meanOrNull(double(misses_), mn);
  r["motion_matched"] = perc ? json(motion_n_) : json(nullptr);
  r["smooth_map"] = perc ? meanOrNull(smooth_map_[0], smooth_map_[1]) : json(nullptr);
  r["smooth_map_gt"] = perc ? meanOrNull(smooth_map_gt_[0], smooth_map_gt_[1]) : json(nullptr);
  return r;
}

std::string OpenLoopEvaluator::markdown(const std::vector<std::pair<std::string, json>>& rows) {
  std::ostringstream s;
  s << "| planner |";
  for (const auto& n : figureNames()) s << " " << n << " |";
  s << "\n|---|";
  for (size_t i = 0; i < figureNames().size(); ++i) s << "---:|";
  s << "\n";
  auto cell = [](const json& v, const char* fmt) {
    if (!v.is_number()) return std::string("–");
    char buf[32];
    std::snprintf(buf, sizeof buf, fmt, v.get<double>());
    return std::string(buf);
  };
  for (const auto& [name, r] : rows) {
    s << "| " << name << " |";
    for (const auto& n : figureNames()) {
      const json v = r.value(n, json(nullptr));
      std::string c = cell(v, n.rfind("col_", 0) == 0 ? "%.4f" : "%.3f");
      if (n == "smooth_map" || n == "smooth_plan") {
        const json g = r.value(n + "_gt", json(nullptr));
        if (v.is_number() && g.is_number()) c += " (GT " + cell(g, "%.3f") + ")";
      }
      s << " " << c << " |";
    }
    s << "\n";
  }
  return s.str();
}

// --- InVDriver output ---------------------------------------------------------------------------

std::vector<OpenLoopPrediction> decodePredictions(const ModelOutput& out,
                                                  const torch::Tensor& command,
                                                  const InvDriverConfig& cfg) {
  auto f = [](const torch::Tensor& t) {
    return t.detach().to(torch::kCPU, torch::kFloat).contiguous();
  };
  const auto map_pts = f(out.map_points), map_prob = f(torch::sigmoid(out.map_logits));
  const auto agent_prob = f(torch::sigmoid(out.agent_logits)), boxes = f(out.agent_boxes);
  const auto motion = f(out.motion), plan = f(out.plan);
  const auto cmd = command.to(torch::kCPU, torch::kLong).contiguous();
  const int64_t b = map_pts.size(0), mi = map_pts.size(1), mp = map_pts.size(2);
  const int64_t na = boxes.size(1), modes = motion.size(2), np = motion.size(3);
  const int64_t ki = plan.size(1), kp = plan.size(2);
  auto m = map_pts.accessor<float, 4>();
  auto mpr = map_prob.accessor<float, 3>();
  auto apr = agent_prob.accessor<float, 3>();
  auto bx = boxes.accessor<float, 3>();
  auto mo = motion.accessor<float, 5>();
  auto pl = plan.accessor<float, 4>();
  const double sx = cfg.range_x_max - cfg.range_x_min, sy = cfg.range_y_max - cfg.range_y_min;
  std::vector<OpenLoopPrediction> preds(static_cast<size_t>(b));
  for (int64_t i = 0; i < b; ++i) {
    OpenLoopPrediction& p = preds[size_t(i)];
    p.perception = true;
    for (int64_t e = 0; e < mi; ++e) {
      MapElement el;
      int best = 0;
      for (int64_t c = 1; c < map_prob.size(2); ++c)
        if (mpr[i][e][c] > mpr[i][e][best]) best = int(c);
      el.cls = MapClass(std::min(best, kMapClassCount - 1));
      el.closed = el.cls == MapClass::ped_crossing;
      for (int64_t q = 0; q < mp; ++q)
        el.points.emplace_back(cfg.range_x_min + m[i][e][q][0] * sx,
                               cfg.range_y_min + m[i][e][q][1] * sy);
      p.map.push_back(std::move(el));
      p.map_scores.push_back(mpr[i][e][best]);
    }
    for (int64_t a = 0; a < na; ++a) {
      Agent ag;
      int best = 0;
      for (int64_t c = 1; c < agent_prob.size(2); ++c)
        if (apr[i][a][c] > apr[i][a][best]) best = int(c);
      ag.cls = AgentClass(std::min(best, kAgentClassCount - 1));
      ag.id = "pred" + std::to_string(a);
      ag.box = {bx[i][a][0], bx[i][a][1], std::atan2(bx[i][a][4], bx[i][a][5]),
                std::exp(double(bx[i][a][2])), std::exp(double(bx[i][a][3]))};
      ag.velocity = Vec2(bx[i][a][6], bx[i][a][7]);
      ag.speed = ag.velocity.norm();
      p.agents.push_back(ag);
      p.agent_scores.push_back(apr[i][a][best]);
      std::vector<Polyline> fut(static_cast<size_t>(modes));
      for (int64_t k = 0; k < modes; ++k)
        for (int64_t t = 0; t < np; ++t)
          fut[size_t(k)].emplace_back(ag.box.x + mo[i][a][k][t][0], ag.box.y + mo[i][a][k][t][1]);
      p.futures.push_back(std::move(fut));
    }
    for (int64_t k = 0; k < ki; ++k) {
      std::vector<Vec2> mode;
      for (int64_t t = 0; t < kp; ++t) mode.emplace_back(pl[i][k][t][0], pl[i][k][t][1]);
      p.plan_modes.push_back(std::move(mode));
    }
    p.chosen = int(std::clamp<int64_t>(planMode(cfg, cmd[i].item<int64_t>()), 0, ki - 1));
    p.plan = p.plan_modes[size_t(p.chosen)];
  }
  return preds;
}

// --- drawing ------------------------------------------------------------------------------------

void drawOpenLoopBev(const DatasetSample& gt, const OpenLoopPrediction& p, const std::string& title,
                     const std::string& path) {
  const double s = 10;  // px per metre
  const int head = 66, w = int(2 * kRangeY * s), h = int(2 * kRangeX * s) + head;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(28, 28, 28));
  auto px = [&](const Vec2& v) {
    return cv::Point(int(std::lround((kRangeY - v.y()) * s)),
                     head + int(std::lround((kRangeX - v.x()) * s)));
  };
  auto poly = [&](const std::vector<Vec2>& pts) {
    std::vector<cv::Point> out;
    for (const auto& v : pts) out.push_back(px(v));
    return out;
  };
  auto box = [&](const Box2& b, const cv::Scalar& c, int thick) {
    cv::polylines(img, poly(b.corners()), true, c, thick, cv::LINE_AA);
    const Vec2 f = b.centre() + 0.5 * b.length * Vec2(std::cos(b.yaw), std::sin(b.yaw));
    cv::line(img, px(b.centre()), px(f), c, 1, cv::LINE_AA);
  };
  const cv::Scalar map_colour[3] = {{0, 165, 255}, {255, 140, 40}, {60, 60, 230}};  // BGR
  for (const auto& m : gt.map)
    cv::polylines(img, poly(m.points), m.closed, cv::Scalar(120, 120, 120), 3, cv::LINE_AA);
  if (p.perception) {
    for (size_t i = 0; i < p.map.size(); ++i)
      if (p.map_scores[i] >= 0.5)
        cv::polylines(img, poly(p.map[i].points), p.map[i].closed,
                      map_colour[std::min(2, int(p.map[i].cls))], 1, cv::LINE_AA);
  }
  for (const auto& a : gt.agents) {
    box(a.box, cv::Scalar(235, 235, 235), 2);
    std::vector<Vec2> fut{a.box.centre()};
    for (size_t t = 0; t < a.future.size() && t < a.future_valid.size(); ++t)
      if (a.future_valid[t]) fut.push_back(a.future[t]);
    cv::polylines(img, poly(fut), false, cv::Scalar(200, 200, 200), 1, cv::LINE_AA);
  }
  if (p.perception)
    for (size_t i = 0; i < p.agents.size(); ++i) {
      if (p.agent_scores[i] < 0.5) continue;
      box(p.agents[i].box, cv::Scalar(80, 220, 80), 1);
      if (i < p.futures.size())
        for (const auto& mode : p.futures[i]) {
          std::vector<Vec2> line{p.agents[i].box.centre()};
          line.insert(line.end(), mode.begin(), mode.end());
          cv::polylines(img, poly(line), false, cv::Scalar(60, 150, 60), 1, cv::LINE_AA);
        }
    }
  // Ego, expert future, plans.
  const EgoGeometry ego;
  box({ego.rear_axle_to_centre, 0, 0, ego.length, ego.width}, cv::Scalar(255, 200, 0), 2);
  std::vector<Vec2> expert{Vec2(0, 0)};
  for (size_t t = 0; t < gt.ego_future.size() && t < gt.ego_future_valid.size(); ++t)
    if (gt.ego_future_valid[t]) expert.push_back(gt.ego_future[t]);
  cv::polylines(img, poly(expert), false, cv::Scalar(80, 255, 80), 2, cv::LINE_AA);
  for (const auto& q : expert) cv::circle(img, px(q), 3, cv::Scalar(80, 255, 80), cv::FILLED);
  for (size_t k = 0; k < p.plan_modes.size(); ++k)
    if (int(k) != p.chosen)
      cv::polylines(img, poly(withOrigin(p.plan_modes[k])), false, cv::Scalar(180, 120, 255), 1,
                    cv::LINE_AA);
  cv::polylines(img, poly(withOrigin(p.plan)), false, cv::Scalar(60, 60, 255), 2, cv::LINE_AA);
  for (const auto& q : p.plan) cv::circle(img, px(q), 3, cv::Scalar(60, 60, 255), cv::FILLED);
  cv::rectangle(img, {0, 0}, {w, head}, cv::Scalar(0, 0, 0), cv::FILLED);
  // The title wraps at "  " (two spaces) onto further lines.
  int y = 14;
  for (size_t from = 0; from < title.size() && y < head;) {
    const size_t to = std::min(title.find("  ", from), title.size());
    cv::putText(img, title.substr(from, to - from), {4, y}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                {240, 240, 240}, 1, cv::LINE_AA);
    y += 15;
    from = to + 2;
  }
  cv::putText(img, "GT grey/white, expert green, plan red", {4, head - 6}, cv::FONT_HERSHEY_SIMPLEX,
              0.33, {180, 180, 180}, 1, cv::LINE_AA);
  cv::imwrite(path, img);
}

// --- evaluate -----------------------------------------------------------------------------------

namespace {

// How much InVDriver reads its cameras: each sample is run again with the images (and rig) of the
// next sample in its batch, keeping its own ego status and command. Mean displacement (m) of the
// planned points, predicted map points and agent centres, and the plan's change as a share of
// its change when the whole input is the other sample's (0: the plan ignores the images).
struct ImageSwapProbe {
  double plan = 0, plan_other = 0, map = 0, agent = 0;
  int64_t batches = 0;
  void add(const ModelOutput& out, InvDriverModel& model, const ModelInput& in,
           const InvDriverConfig& cfg) {
    ModelInput swapped = in;
    swapped.images = in.images.roll(1, 0);
    swapped.intrinsics = in.intrinsics.roll(1, 0);
    swapped.extrinsics = in.extrinsics.roll(1, 0);
    const ModelOutput s = model->forward(swapped);
    const BevRange range = BevRange::of(cfg);
    auto dist = [](const torch::Tensor& a, const torch::Tensor& b) {
      return (a - b).norm(2, -1).mean().item<double>();
    };
    plan += dist(out.plan, s.plan);
    plan_other += dist(out.plan, out.plan.roll(1, 0));
    map += dist(range.denormalize(out.map_points), range.denormalize(s.map_points));
    agent += dist(out.agent_boxes.narrow(-1, 0, 2), s.agent_boxes.narrow(-1, 0, 2));
    ++batches;
  }
  json result() const {
    if (batches == 0) return nullptr;
    const double n = double(batches);
    return {{"plan_m", plan / n},
            {"plan_share", plan_other > 0 ? plan / plan_other : 0.0},
            {"map_m", map / n},
            {"agent_m", agent / n}};
  }
};

}  // namespace

int evaluate(const EvalOptions& o) {
  auto fail = [](const std::string& m) {
    std::cerr << "evaluate: " << m << "\n";
    return 1;
  };
  if (o.out_dir.empty()) return fail("no output folder");
  torch::set_num_threads(std::max(1, o.threads));
  retainFreedMemory();
  ShardDataset data(o.data_dir, /*preload=*/false);
  if (data.size() == 0) return fail("no samples under " + o.data_dir + "/shards");
  const std::vector<size_t> idx =
      data.evenSubset(o.max_samples > 0 ? size_t(o.max_samples) : data.size());
  fs::create_directories(o.out_dir);

  InvDriverConfig cfg;
  InvDriverModel model{nullptr};
  EgoMlp mlp{nullptr};
  try {
    if (!o.weights.empty()) {
      cfg = readCheckpointConfig(o.weights);
      model = InvDriverModel(cfg);
      loadCheckpoint(o.weights, model);
      model->eval();
    }
    if (!o.ego_mlp_weights.empty()) {
      mlp = loadEgoMlp(o.ego_mlp_weights);
      mlp->eval();
    }
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  OpenLoopEvaluator ev_model(o.metrics), ev_cv(o.metrics), ev_mlp(o.metrics);
  // The same figures per navigation command (right, left, straight): turns are where the
  // learned planners fail in closed loop, and the split is mostly straight.
  std::vector<OpenLoopEvaluator> cmd_model(3, OpenLoopEvaluator(o.metrics)), cmd_cv = cmd_model,
                                                                             cmd_mlp = cmd_model;
  ConstantVelocityPlanner cv_planner;
  std::vector<size_t> draw_at;
  for (int k = 0; k < o.bev_images && !idx.empty(); ++k)
    draw_at.push_back(size_t(k) * idx.size() / size_t(std::max(1, o.bev_images)) +
                      idx.size() / size_t(2 * std::max(1, o.bev_images)));
  double model_secs = 0;
  ImageSwapProbe probe;
  const size_t bs = size_t(std::max(1, o.batch_size));
  const auto t_start = std::chrono::steady_clock::now();
  try {
    for (size_t i = 0; i < idx.size(); i += bs) {
      std::vector<SampleHandle> handles;
      std::vector<SampleRef> refs;
      for (size_t j = i; j < std::min(idx.size(), i + bs); ++j) {
        handles.push_back(data.get(idx[j]));
        refs.push_back(handles.back().ref());
      }
      std::vector<OpenLoopPrediction> inv(refs.size()), mlp_p(refs.size());
      torch::NoGradGuard no_grad;
      if (model) {
        const Batch batch = makeBatch(refs, cfg);
        const auto t0 = std::chrono::steady_clock::now();
        const ModelOutput out = model->forward(batch.input);
        model_secs += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        inv = decodePredictions(out, batch.input.command, cfg);
        if (refs.size() > 1) probe.add(out, model, batch.input, cfg);
      }
      if (mlp) {
        const Batch batch = makeBatch(refs, cfg, /*with_images=*/false);
        const auto plan =
            mlp->forward(batch.input.ego_status, batch.input.command, batch.input.target)
                .contiguous();
        auto a = plan.accessor<float, 3>();
        for (size_t j = 0; j < refs.size(); ++j) {
          for (int64_t t = 0; t < plan.size(1); ++t)
            mlp_p[j].plan.emplace_back(a[int64_t(j)][t][0], a[int64_t(j)][t][1]);
          mlp_p[j].plan_modes = {mlp_p[j].plan};
        }
      }
      for (size_t j = 0; j < refs.size(); ++j) {
        const DatasetSample& s = *refs[j].second;
        Observation obs;
        obs.time = s.time;
        obs.speed = s.speed;
        obs.accel = s.accel;
        obs.yaw_rate = s.yaw_rate;
        obs.command = s.command;
        OpenLoopPrediction cvp;
        cvp.plan = cv_planner.plan(obs, Scene{}).best().points;
        cvp.plan_modes = {cvp.plan};
        const size_t c = size_t(s.command);
        ev_cv.add(s, cvp);
        cmd_cv[c].add(s, cvp);
        if (model) ev_model.add(s, inv[j]), cmd_model[c].add(s, inv[j]);
        if (mlp) ev_mlp.add(s, mlp_p[j]), cmd_mlp[c].add(s, mlp_p[j]);
        if (std::find(draw_at.begin(), draw_at.end(), i + j) != draw_at.end()) {
          const OpenLoopPrediction& shown = model ? inv[j] : mlp ? mlp_p[j] : cvp;
          char name[64];
          std::snprintf(name, sizeof name, "bev_%02zu.png",
                        size_t(std::find(draw_at.begin(), draw_at.end(), i + j) - draw_at.begin()));
          char title[160];
          std::snprintf(title, sizeof title, "%s  %s s%d  t=%.1f s, command %s",
                        model ? "invdriver"
                        : mlp ? "ego-mlp"
                              : "constant-velocity",
                        refs[j].first->scenario.c_str(), refs[j].first->seed, s.time,
                        toString(s.command));
          drawOpenLoopBev(s, shown, title, (fs::path(o.out_dir) / name).string());
        }
      }
      const size_t done = std::min(idx.size(), i + bs);
      if (done % 200 < bs || done == idx.size())
        std::cerr << "[eval] " << done << "/" << idx.size() << " samples\n";
    }
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  std::vector<std::pair<std::string, json>> rows;
  if (model) rows.emplace_back("invdriver", ev_model.result());
  rows.emplace_back("constant-velocity", ev_cv.result());
  if (mlp) rows.emplace_back("ego-mlp", ev_mlp.result());
  std::vector<std::pair<std::string, json>> cmd_rows;
  for (const Command c : {Command::left, Command::right, Command::straight}) {
    const std::string tag = std::string(", ") + toString(c);
    if (model) cmd_rows.emplace_back("invdriver" + tag, cmd_model[size_t(c)].result());
    cmd_rows.emplace_back("constant-velocity" + tag, cmd_cv[size_t(c)].result());
    if (mlp) cmd_rows.emplace_back("ego-mlp" + tag, cmd_mlp[size_t(c)].result());
  }
  json j;
  j["split"] = o.data_dir;
  j["samples"] = idx.size();
  j["weights"] = o.weights;
  j["ego_mlp_weights"] = o.ego_mlp_weights;
  j["planners"] = json::object();
  for (const auto& [n, r] : rows) j["planners"][n] = r;
  j["by_command"] = json::object();
  for (const auto& [n, r] : cmd_rows) j["by_command"][n] = r;
  if (model && !idx.empty()) j["invdriver_ms_per_sample"] = 1000 * model_secs / double(idx.size());
  if (model) j["invdriver_image_swap"] = probe.result();
  j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  std::ofstream(fs::path(o.out_dir) / "open_loop.json") << j.dump(2) << "\n";
  std::ofstream md(fs::path(o.out_dir) / "open_loop.md");
  md << "# Open-loop evaluation\n\n"
     << "Split `" << o.data_dir << "`, " << idx.size() << " samples"
     << (o.weights.empty() ? "" : ", InVDriver `" + o.weights + "`") << ".\n\n"
     << OpenLoopEvaluator::markdown(rows) << "\n"
     << "L2 in m and collision rate as a fraction (mean over the steps up to t, VAD/ST-P3 style; "
        "samples with a full expert future); APs in [0, 1]; minADE/minFDE in m; smoothness: "
        "mean |heading change| per segment in rad (ground truth in brackets); – where a planner "
        "has no such output.\n\n"
     << "## By navigation command\n\n"
     << OpenLoopEvaluator::markdown(cmd_rows) << "\n";
  if (model && !j["invdriver_image_swap"].is_null()) {
    const json& sw = j["invdriver_image_swap"];
    char line[320];
    std::snprintf(line, sizeof line,
                  "\nImage dependence: given the next sample's images (own ego status and "
                  "command), InVDriver's planned points move %.3f m (%.2f of their move when "
                  "the whole input is the next sample's), map points %.3f m, agent centres "
                  "%.3f m.\n",
                  sw["plan_m"].get<double>(), sw["plan_share"].get<double>(),
                  sw["map_m"].get<double>(), sw["agent_m"].get<double>());
    md << line;
  }
  std::cerr << "evaluate: wrote " << (fs::path(o.out_dir) / "open_loop.json").string() << " and "
            << "open_loop.md\n";
  return 0;
}

}  // namespace invd
