// Open-loop metrics on hand-made cases (L2, collisions with the expert exclusion, Chamfer, map
// and detection AP, motion, smoothness), the model output decoding, the image-swap probe on
// models with a known answer and evaluate() end to end.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "invdriver_synthetic.h"
#include "planner/invdriver/ego_mlp.h"
#include "planner/invdriver/eval/image_swap_probe.h"
#include "planner/invdriver/eval/open_loop.h"
#include "planner/invdriver/model/model.h"

namespace invd {
namespace {
using namespace invd::synthetic;
namespace fs = std::filesystem;

// An expert driving straight at 4 m/s, no agents, one divider.
DatasetSample straightSample() {
  DatasetSample s;
  s.speed = 4;
  for (int t = 1; t <= kFutureSteps; ++t) s.ego_future.emplace_back(2.0 * t, 0.0);
  s.ego_future_valid.assign(kFutureSteps, 1);
  s.map.push_back({MapClass::divider, line({-30, 1.75}, {30, 1.75}), false});
  return s;
}

SampleAgent parked(double x, double y) {
  SampleAgent a;
  a.id = "parked";
  a.box = {x, y, 0, 4.5, 1.8};
  a.future.assign(kFutureSteps, Vec2(x, y));
  a.future_valid.assign(kFutureSteps, 1);
  return a;
}

TEST(OpenLoop, L2OfTheExpertIsZeroAndOfAnOffsetPlanOne) {
  const DatasetSample s = straightSample();
  OpenLoopEvaluator exact, offset;
  OpenLoopPrediction p;
  p.plan = s.ego_future;
  exact.add(s, p);
  for (auto& q : p.plan) q.y() += 1.0;
  offset.add(s, p);
  const auto a = exact.result(), b = offset.result();
  for (const char* k : {"l2_1s", "l2_2s", "l2_3s", "l2_avg", "col_avg"}) {
    EXPECT_DOUBLE_EQ(a[k].get<double>(), 0.0) << k;
  }
  for (const char* k : {"l2_1s", "l2_2s", "l2_3s", "l2_avg"})
    EXPECT_NEAR(b[k].get<double>(), 1.0, 1e-12) << k;
  EXPECT_EQ(a["plan_samples"], 1);
  // Without perception those figures are null.
  EXPECT_TRUE(a["map_map"].is_null());
  EXPECT_TRUE(a["det_ap"].is_null());
  EXPECT_TRUE(a["min_ade"].is_null());
  EXPECT_TRUE(a["smooth_map"].is_null());
  EXPECT_DOUBLE_EQ(a["smooth_plan"].get<double>(), 0.0);

  // L2 at t averages the steps up to t: errors 1..6 m -> 1.5, 2.5, 3.5.
  OpenLoopEvaluator growing;
  p.plan = s.ego_future;
  for (int t = 0; t < kFutureSteps; ++t) p.plan[size_t(t)].y() += t + 1;
  growing.add(s, p);
  EXPECT_DOUBLE_EQ(growing.result()["l2_1s"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(growing.result()["l2_3s"].get<double>(), 3.5);
  EXPECT_DOUBLE_EQ(growing.result()["l2_avg"].get<double>(), 2.5);

  // An incomplete expert future leaves the sample out of the planning figures.
  DatasetSample cut = s;
  cut.ego_future_valid[5] = 0;
  OpenLoopEvaluator none;
  none.add(cut, p);
  EXPECT_TRUE(none.result()["l2_1s"].is_null());
  EXPECT_EQ(none.result()["plan_samples"], 0);
}

TEST(OpenLoop, CollisionWithAGroundTruthAgent) {
  // A car parked 2.5 m left of the lane centre, 9 m ahead: the expert passes it; a plan that
  // swerves left into it collides at the steps it overlaps.
  DatasetSample s = straightSample();
  s.agents.push_back(parked(9.0, 2.5));
  OpenLoopPrediction p;
  p.plan = s.ego_future;
  for (auto& q : p.plan) q.y() = 2.5;
  OpenLoopEvaluator ev;
  ev.add(s, p);
  const auto r = ev.result();
  // Ego box centre = rear axle + 1.3 m: at x 4, ..., 12 (heading 0) the box spans
  // [x - 0.74, x + 3.34]; the agent spans [6.75, 11.25]: steps 2 (x 4), 3, 4, 5 (x 10) overlap;
  // 6 (x 12: from 11.26) does not, nor step 1 (x 2, heading 51 deg from the origin).
  EXPECT_DOUBLE_EQ(r["col_1s"].get<double>(), 0.5);   // steps 1, 2
  EXPECT_DOUBLE_EQ(r["col_2s"].get<double>(), 0.75);  // steps 1..4
  EXPECT_NEAR(r["col_3s"].get<double>(), 4.0 / 6.0, 1e-12);
  OpenLoopEvaluator expert;
  OpenLoopPrediction e;
  e.plan = s.ego_future;
  expert.add(s, e);
  EXPECT_DOUBLE_EQ(expert.result()["col_3s"].get<double>(), 0.0);

  // Steps where the expert itself collides are excluded (a car in the lane 10 m ahead; the
  // plan stays far to the right and never collides).
  DatasetSample blocked = straightSample();
  blocked.agents.push_back(parked(10.0, 0.0));
  OpenLoopEvaluator ex;
  OpenLoopPrediction wide;
  wide.plan = blocked.ego_future;
  for (auto& q : wide.plan) q.y() = -5;
  ex.add(blocked, wide);
  // Expert boxes: step 1 [1.26, 5.34] vs agent [7.75, 12.25] no; step 2 [3.26, 7.34] no;
  // step 3 [5.26, 9.34] yes: steps 3..6 are excluded, 1 and 2 count, without collision.
  EXPECT_DOUBLE_EQ(ex.result()["col_3s"].get<double>(), 0.0);
  OpenLoopEvaluator ex2;
  OpenLoopPrediction straight;
  straight.plan = blocked.ego_future;
  ex2.add(blocked, straight);  // the expert's own plan: every counted step is collision-free
  EXPECT_DOUBLE_EQ(ex2.result()["col_3s"].get<double>(), 0.0);
}

TEST(OpenLoop, GeometryPieces) {
  EXPECT_TRUE(boxesIntersect({0, 0, 0, 4, 2}, {3.9, 0, 0, 4, 2}));
  EXPECT_FALSE(boxesIntersect({0, 0, 0, 4, 2}, {4.1, 0, 0, 4, 2}));
  EXPECT_TRUE(boxesIntersect({0, 0, 0, 4, 2}, {4, 0, 0, 4, 2}));           // touching counts
  EXPECT_TRUE(boxesIntersect({0, 0, 0, 4, 2}, {0.5, 0, 0, 1, 1}));         // one inside the other
  EXPECT_TRUE(boxesIntersect({0, 0, 0, 4, 2}, {0, 2.3, 0.785, 2, 2}));     // rotated corner reaches
  EXPECT_FALSE(boxesIntersect({0, 0, 0, 4, 2}, {2.9, 2.1, 0.785, 1, 1}));  // diagonal gap
  const auto boxes = egoBoxesAlong({{0, 2}, {0, 4}}, EgoGeometry{});
  EXPECT_NEAR(boxes[0].yaw, M_PI / 2, 1e-12);
  EXPECT_NEAR(boxes[0].y, 3.3, 1e-12);

  // Chamfer of a polyline shifted sideways by d is d; shifted along itself, close to zero.
  const Polyline a = line({0, 0}, {10, 0}, 20), b = line({0, 0.7}, {10, 0.7}, 7);
  EXPECT_NEAR(chamferDistance(a, false, b, false), 0.7, 1e-9);
  EXPECT_NEAR(chamferDistance(a, false, a, false), 0.0, 1e-12);
  Polyline reversed(a.rbegin(), a.rend());
  EXPECT_NEAR(chamferDistance(a, false, reversed, false), 0.0, 1e-9);
  const Polyline sq = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const Polyline sq_shift = {{0.5, 0}, {2.5, 0}, {2.5, 2}, {0.5, 2}};
  const double c = chamferDistance(sq, true, sq_shift, true);
  EXPECT_GT(c, 0.1);
  EXPECT_LT(c, 0.5);

  const auto straight = headingChanges({{0, 0}, {1, 0}, {2, 0}, {3, 0}});
  EXPECT_DOUBLE_EQ(straight.first, 0.0);
  EXPECT_DOUBLE_EQ(straight.second, 2.0);
  const auto zig = headingChanges({{0, 0}, {1, 1}, {2, 0}, {3, 1}});
  EXPECT_NEAR(zig.first / zig.second, M_PI / 2, 1e-12);

  EXPECT_DOUBLE_EQ(apArea({{0.9, true}, {0.8, true}}, 2), 1.0);
  EXPECT_DOUBLE_EQ(apArea({{0.9, true}, {0.8, false}}, 2), 0.5);
  EXPECT_DOUBLE_EQ(apArea({{0.9, false}, {0.8, true}}, 1), 0.5);
  EXPECT_DOUBLE_EQ(apNuScenes({{0.9, true}, {0.8, true}}, 2), 1.0);
  EXPECT_DOUBLE_EQ(apNuScenes({{0.9, false}}, 2), 0.0);
  EXPECT_DOUBLE_EQ(apNuScenes({}, 2), 0.0);
  // Half recall at full precision: recalls above 0.5 get precision 0.
  EXPECT_NEAR(apNuScenes({{0.9, true}}, 2), (0.9 * 40) / 90 / 0.9, 1e-9);
}

// Roughness on hand-made trajectories: no jerk on constant speed or acceleration, a known jerk
// on a cubic, no flips on a line or an arc, a flip at every pair of a zig-zag.
TEST(OpenLoop, RoughnessOfHandMadeTrajectories) {
  std::vector<Vec2> steady, accelerating, cubic, arc;
  const double dt = 0.5;
  for (int i = 0; i <= 6; ++i) {
    const double t = i * dt;
    steady.emplace_back(4 * t, 0);
    accelerating.emplace_back(2 * t + 1.5 * t * t, 0.5 * t);
    cubic.emplace_back(t * t * t, 0);  // jerk 6 m/s^3 throughout
    arc.emplace_back(10 * std::sin(0.2 * i), 10 * (1 - std::cos(0.2 * i)));
  }
  const Roughness s = trajectoryRoughness(steady, dt), a = trajectoryRoughness(accelerating, dt);
  EXPECT_EQ(s.jerk_n, 4);  // seven points: four third differences
  EXPECT_NEAR(s.jerk_sq_sum, 0, 1e-18);
  EXPECT_NEAR(a.jerk_sq_sum, 0, 1e-12);
  const Roughness c = trajectoryRoughness(cubic, dt);
  EXPECT_NEAR(std::sqrt(c.jerk_sq_sum / c.jerk_n), 6.0, 1e-9);
  EXPECT_EQ(s.flips, 0);
  EXPECT_EQ(s.pairs, 0);  // no turn at all
  const Roughness r = trajectoryRoughness(arc, dt);
  EXPECT_EQ(r.pairs, 4);  // six segments, five turns of 0.2 rad, four pairs
  EXPECT_EQ(r.flips, 0);
  const Roughness z = trajectoryRoughness({{0, 0}, {1, 1}, {2, 0}, {3, 1}, {4, 0}}, dt);
  EXPECT_EQ(z.pairs, 2);
  EXPECT_EQ(z.flips, 2);

  // In the evaluator: a zig-zag plan and a straight expert; a map element 0.7 m off its truth.
  OpenLoopEvaluator ev;
  DatasetSample gt = straightSample();
  OpenLoopPrediction p;
  p.perception = true;
  for (int t = 1; t <= kFutureSteps; ++t) p.plan.emplace_back(2.0 * t, t % 2 ? 0.5 : -0.5);
  p.map.push_back({MapClass::divider, line({-30, 2.45}, {30, 2.45}), false});
  p.map_scores.push_back(0.9);
  ev.add(gt, p);
  const auto res = ev.result();
  EXPECT_DOUBLE_EQ(res["plan_oscillation"].get<double>(), 1.0);
  EXPECT_TRUE(res["plan_oscillation_gt"].is_null());  // a straight expert has no turn
  EXPECT_GT(res["plan_jerk"].get<double>(), 10.0);
  EXPECT_NEAR(res["plan_jerk_gt"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(res["map_chamfer"].get<double>(), 0.7, 1e-9);
  EXPECT_TRUE(res["motion_jerk"].is_null());  // no agent predicted
}

OpenLoopPrediction perfectPerception(const DatasetSample& s) {
  OpenLoopPrediction p;
  p.perception = true;
  p.plan = s.ego_future;
  for (const auto& m : s.map) {
    p.map.push_back({m.cls, m.points, m.closed});
    p.map_scores.push_back(0.9);
  }
  for (const auto& a : s.agents) {
    Agent g;
    g.cls = a.cls;
    g.box = a.box;
    p.agents.push_back(g);
    p.agent_scores.push_back(0.8);
    p.futures.push_back({Polyline(a.future.begin(), a.future.end())});
  }
  return p;
}

TEST(OpenLoop, PerfectPerceptionScoresOne) {
  OpenLoopEvaluator ev;
  for (int k = 0; k < 3; ++k) {
    const DatasetSample s = syntheticSample(k, 16, 16);
    ev.add(s, perfectPerception(s));
  }
  const auto r = ev.result();
  EXPECT_DOUBLE_EQ(r["map_ap_divider"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(r["map_ap_ped_crossing"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(r["map_ap_boundary"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(r["map_map"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(r["det_ap"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(r["det_ap_agnostic"].get<double>(), 1.0);
  for (int c = 0; c <= int(AgentClass::pedestrian); ++c) {
    const std::string key = std::string("det_ap_") + toString(AgentClass(c));
    ASSERT_TRUE(r.contains(key)) << key;
    EXPECT_TRUE(r[key].is_null() || std::abs(r[key].get<double>() - 1.0) < 1e-9) << key;
  }

  // Every box in its place but of the wrong class: no class scores, class-agnostic AP is 1.
  OpenLoopEvaluator wrong_class;
  for (int k = 0; k < 3; ++k) {
    const DatasetSample s = syntheticSample(k, 16, 16);
    OpenLoopPrediction p = perfectPerception(s);
    for (auto& a : p.agents)
      a.cls = a.cls == AgentClass::pedestrian ? AgentClass::car : AgentClass::pedestrian;
    wrong_class.add(s, p);
  }
  const auto w = wrong_class.result();
  EXPECT_DOUBLE_EQ(w["det_ap"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(w["det_ap_agnostic"].get<double>(), 1.0);
  EXPECT_NEAR(r["min_ade"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(r["min_fde"].get<double>(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(r["miss_rate"].get<double>(), 0.0);
  EXPECT_EQ(r["motion_matched"], 6);
  EXPECT_NEAR(r["smooth_map"].get<double>(), r["smooth_map_gt"].get<double>(), 1e-12);

  // Map elements 1.2 m off: a match at 1.5 m only; boxes 1.5 m off: at 2 and 4 m only; futures
  // 3 m off (with a second, exact mode for the first agent): misses except that one.
  OpenLoopEvaluator off;
  const DatasetSample s = syntheticSample(0, 16, 16);
  OpenLoopPrediction p = perfectPerception(s);
  for (auto& m : p.map)
    for (auto& q : m.points) q.y() += 1.2;
  for (auto& a : p.agents) a.box.x += 1.5;
  for (auto& f : p.futures)
    for (auto& q : f[0]) q.y() += 3;
  p.futures[0].push_back(Polyline(s.agents[0].future.begin(), s.agents[0].future.end()));
  off.add(s, p);
  const auto o = off.result();
  EXPECT_NEAR(o["map_ap_divider"].get<double>(), 1.0 / 3, 1e-12);
  EXPECT_NEAR(o["map_ap_boundary"].get<double>(), 1.0 / 3, 1e-12);
  EXPECT_NEAR(o["det_ap"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(o["det_ap_agnostic"].get<double>(), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(o["miss_rate"].get<double>(), 0.5);
  EXPECT_NEAR(o["min_fde"].get<double>(), 1.5, 1e-12);  // (0 + 3) / 2

  // A duplicate with a lower score is a false positive.
  OpenLoopEvaluator dup;
  OpenLoopPrediction d = perfectPerception(s);
  d.map.push_back(d.map[0]);
  d.map_scores.push_back(0.95);  // ranks first: TP, then its original FP, the other TP
  dup.add(s, d);
  EXPECT_NEAR(dup.result()["map_ap_divider"].get<double>(), 0.5 + 0.5 * 2 / 3, 1e-12);
  d.map_scores.back() = 0.1;  // ranks last: precision drops only after full recall
  OpenLoopEvaluator dup2;
  dup2.add(s, d);
  EXPECT_DOUBLE_EQ(dup2.result()["map_ap_divider"].get<double>(), 1.0);

  const std::string md =
      openLoopMarkdown({{"perfect", r}, {"const", OpenLoopEvaluator().result()}});
  EXPECT_NE(md.find("| perfect |"), std::string::npos);
  EXPECT_NE(md.find("map_map"), std::string::npos);
  EXPECT_NE(md.find("–"), std::string::npos);
}

// Each sample's parts of a figure, summed over any set of samples, give that set's figure: over
// all of them result()'s, and over a subset the figure of an evaluator that saw only it.
TEST(OpenLoop, PerSamplePartsPoolToTheFiguresOfAnySubset) {
  std::vector<DatasetSample> samples;
  std::vector<OpenLoopPrediction> preds;
  for (int k = 0; k < 4; ++k) {
    samples.push_back(syntheticSample(k, 16, 16));
    OpenLoopPrediction p = perfectPerception(samples.back());
    for (size_t t = 0; t < p.plan.size(); ++t) p.plan[t].y() += 0.3 * k * double(t % 3);
    for (auto& m : p.map)
      for (size_t i = 0; i < m.points.size(); ++i) m.points[i].y() += 0.2 * k * double(i % 2);
    for (auto& f : p.futures)
      for (size_t i = 0; i < f[0].size(); ++i)
        f[0][i] += Vec2(0.5 * k, 0.3 * double((i + size_t(k)) % 2));  // a zig-zag
    preds.push_back(p);
  }
  auto pooled = [](const nlohmann::json& parts, const std::vector<size_t>& at) {
    nlohmann::json out;
    for (const auto& [name, f] : parts.items()) {
      double num = 0, den = 0;
      for (size_t i : at) num += f["num"][i].get<double>(), den += f["den"][i].get<double>();
      out[name] = f["root"].get<bool>() ? std::sqrt(num / den) : num / den;
    }
    return out;
  };
  OpenLoopEvaluator all, some;
  for (size_t k = 0; k < samples.size(); ++k) all.add(samples[k], preds[k]);
  for (size_t k : {1, 3}) some.add(samples[k], preds[k]);
  const nlohmann::json parts = all.samplesJson();
  ASSERT_EQ(parts.size(), sampleFigures().size());
  for (const auto& [subset, ev] : {std::pair{std::vector<size_t>{0, 1, 2, 3}, &all},
                                   std::pair{std::vector<size_t>{1, 3}, &some}}) {
    const nlohmann::json want = ev->result(), got = pooled(parts, subset);
    for (const SampleFigure& f : sampleFigures()) {
      ASSERT_EQ(parts[f.name]["num"].size(), samples.size()) << f.name;
      ASSERT_TRUE(want[f.name].is_number()) << f.name;
      EXPECT_NEAR(got[f.name].get<double>(), want[f.name].get<double>(), 1e-9) << f.name;
    }
  }
  EXPECT_GT(all.result()["plan_jerk"].get<double>(), 0.0);  // the plans differ in shape
  EXPECT_GT(all.result()["l2_avg"].get<double>(), 0.0);
}

TEST(OpenLoop, DecodeAndEvaluateEndToEnd) {
  torch::set_num_threads(1);
  torch::manual_seed(0);
  const std::string dir = tempDir("openloop");
  writeSyntheticShard(dir + "/data", "a", 0, 3, 64, 36);
  const InvDriverConfig c = tinyConfig();
  InvDriverModel model(c);
  saveCheckpoint(dir + "/model.pt", model);
  EgoMlp mlp;
  saveEgoMlp(dir + "/mlp.pt", mlp);

  // Decoding: map points in metres, box sizes from logs, futures absolute, the command's plan.
  model->eval();
  torch::NoGradGuard no_grad;
  auto in = randomInput(c, 2);
  in.command = torch::tensor({0, 2}, torch::kLong);
  const ModelOutput out = model->forward(in);
  const auto preds = decodePredictions(out, in.command, c);
  ASSERT_EQ(preds.size(), 2u);
  ASSERT_EQ(preds[1].map.size(), 10u);
  ASSERT_EQ(preds[1].agents.size(), 8u);
  ASSERT_EQ(preds[1].futures[0].size(), size_t(c.motion_modes));
  EXPECT_EQ(preds[1].chosen, 2);
  EXPECT_NEAR(preds[1].plan[3].x(), out.plan[1][2][3][0].item<float>(), 1e-6);
  EXPECT_NEAR(preds[0].map[4].points[2].x(), -30 + 60 * out.map_points[0][4][2][0].item<float>(),
              1e-4);
  EXPECT_NEAR(preds[0].agents[3].box.length, std::exp(out.agent_boxes[0][3][2].item<float>()),
              1e-4);
  EXPECT_NEAR(preds[0].futures[3][1][2].y(),
              out.agent_boxes[0][3][1].item<float>() + out.motion[0][3][1][2][1].item<float>(),
              1e-4);
  // Mode probabilities: the softmax of the mode logits; one score per planned mode.
  ASSERT_EQ(preds[0].future_scores[3].size(), size_t(c.motion_modes));
  EXPECT_NEAR(preds[0].future_scores[3][1],
              torch::softmax(out.motion_logits[0][3], -1)[1].item<float>(), 1e-6);
  EXPECT_EQ(preds[0].plan_scores, planModeScores(preds[0]));
  ASSERT_EQ(preds[0].plan_scores.size(), 3u);

  EvalOptions o;
  o.weights = dir + "/model.pt";
  o.ego_mlp_weights = dir + "/mlp.pt";
  o.data_dir = dir + "/data";
  o.out_dir = dir + "/eval";
  o.threads = 1;
  o.bev_images = 2;
  ASSERT_EQ(evaluate(o), 0);
  std::ifstream in_json(dir + "/eval/open_loop.json");
  const auto j = nlohmann::json::parse(in_json);
  EXPECT_EQ(j["samples"], 3);
  EXPECT_TRUE(j["planners"]["invdriver"]["map_map"].is_number());
  EXPECT_TRUE(j["planners"]["constant-velocity"]["map_map"].is_null());
  EXPECT_TRUE(j["planners"]["ego-mlp"]["l2_1s"].is_number());
  // Constant velocity is the expert on the one straight-command sample (k = 2: constant speed,
  // straight ahead, no yaw rate) and not on the one that drifts sideways (k = 1, left).
  EXPECT_NEAR(j["by_command"]["constant-velocity, straight"]["l2_3s"].get<double>(), 0.0, 1e-3);
  EXPECT_GT(j["by_command"]["constant-velocity, left"]["l2_3s"].get<double>(), 0.05);
  EXPECT_TRUE(j["by_situation"].is_object());
  // The lead-vehicle table has a row for the decoder's agents (its figures: LeadDetection).
  ASSERT_TRUE(j["lead_detection"].is_object());
  EXPECT_TRUE(j["lead_detection"].contains("invdriver"));
  // The image-swap probe: the synthetic samples' images differ, so even an untrained model's
  // map points move when it is given its neighbour's images (its figures: ImageSwap tests).
  const auto& swap = j["invdriver_image_swap"];
  ASSERT_TRUE(swap.is_object());
  EXPECT_GT(swap["map_m"].get<double>(), 0.0);
  EXPECT_GT(swap["plan_m"].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(dir + "/eval/open_loop.md"));
  EXPECT_TRUE(fs::exists(dir + "/eval/bev_00.png"));
  EXPECT_TRUE(fs::exists(dir + "/eval/bev_01.png"));
  fs::remove_all(dir);
}

// A trunk (dense heads, no decoders, no plan) is evaluated on its rasters and its centre
// heatmap's peaks; it has no planning rows.
TEST(OpenLoop, ATrunkIsEvaluatedOnItsDenseHeads) {
  torch::set_num_threads(1);
  torch::manual_seed(0);
  const std::string dir = tempDir("openloop-trunk");
  writeSyntheticShard(dir + "/data", "a", 0, 3, 64, 36);
  InvDriverConfig c = tinyConfig();
  c.bev_heads = true;
  c.trunk_only = true;
  InvDriverModel model(c);
  saveCheckpoint(dir + "/trunk.pt", model);
  EvalOptions o;
  o.weights = dir + "/trunk.pt";
  o.data_dir = dir + "/data";
  o.out_dir = dir + "/eval";
  o.threads = 1;
  o.bev_images = 1;
  ASSERT_EQ(evaluate(o), 0);
  std::ifstream in_json(dir + "/eval/open_loop.json");
  const auto j = nlohmann::json::parse(in_json);
  EXPECT_FALSE(j["planners"].contains("invdriver"));
  EXPECT_TRUE(j["planners"].contains("constant-velocity"));
  const auto& d = j["dense"];
  ASSERT_TRUE(d.is_object());
  EXPECT_EQ(d["samples"], 3);
  for (const char* k : {"iou_divider", "iou_boundary", "iou_vehicle", "heatmap_det_ap_agnostic"}) {
    ASSERT_TRUE(d[k].is_number()) << k;
    EXPECT_GE(d[k].get<double>(), 0.0) << k;
    EXPECT_LE(d[k].get<double>(), 1.0) << k;
  }
  EXPECT_FALSE(d.contains("iou_drivable"));  // the synthetic samples carry no drivable mask
  std::ifstream md(dir + "/eval/open_loop.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("## Dense BEV heads"), std::string::npos);
  fs::remove_all(dir);
}

// A hand-made output (batch 1): a confident agent (class logit 5) parked 9 m ahead on the
// straight plan of mode 0 with two equally likely futures, one staying, one leaving to the right;
// an even-odds agent (logit 0) parked beside mode 2's plan, which heads left. Mode 1 stays put.
ModelOutput twoAgentsOutput() {
  ModelOutput o;
  o.map_points = torch::zeros({1, 1, 2, 2});
  o.map_logits = torch::zeros({1, 1, 3});
  o.agent_logits = torch::full({1, 2, 6}, -10.0);
  o.agent_logits[0][0][0] = 5.0;
  o.agent_logits[0][1][0] = 0.0;
  o.agent_boxes = torch::zeros({1, 2, 8});
  const float box[2][2] = {{9, 0}, {1, 6}};
  for (int a = 0; a < 2; ++a) {
    o.agent_boxes[0][a][0] = box[a][0];
    o.agent_boxes[0][a][1] = box[a][1];
    o.agent_boxes[0][a][2] = std::log(4.5);
    o.agent_boxes[0][a][3] = std::log(1.8);
    o.agent_boxes[0][a][5] = 1.0;  // cos yaw
  }
  o.motion = torch::zeros({1, 2, 2, 6, 2});
  for (int t = 0; t < 6; ++t) o.motion[0][0][1][t][1] = -4.0 * (t + 1);  // leaves to the right
  o.motion_logits = torch::zeros({1, 2, 2});
  o.plan = torch::zeros({1, 3, 6, 2});
  for (int t = 0; t < 6; ++t) {
    o.plan[0][0][t][0] = 2.0 * (t + 1);  // mode 0 straight ahead
    o.plan[0][2][t][1] = 1.0 * (t + 1);  // mode 2 to the left
  }
  return o;
}

TEST(OpenLoop, PlanModeScoresFollowThePredictedAgents) {
  const InvDriverConfig c = tinyConfig();
  const auto p = decodePredictions(twoAgentsOutput(), torch::tensor({0}, torch::kLong), c).at(0);
  const double sure = 1 / (1 + std::exp(-5.0));
  ASSERT_EQ(p.plan_scores.size(), 3u);
  // Mode 0 meets the confident agent in one of its two futures; mode 1 meets nobody; mode 2
  // meets the even-odds agent in both of its futures.
  EXPECT_NEAR(p.plan_scores[0], 1 - 0.5 * sure, 1e-6);
  EXPECT_DOUBLE_EQ(p.plan_scores[1], 1.0);
  EXPECT_NEAR(p.plan_scores[2], 0.5, 1e-6);
  EXPECT_EQ(p.chosen, 0);  // the command chooses, whatever the scores
  // A future that leaves too never meets the plan: the agent's risk vanishes.
  OpenLoopPrediction q = p;
  q.futures[0][0] = q.futures[0][1];
  EXPECT_NEAR(planModeScores(q)[0], 1.0, 1e-12);
  // The Plan carries them, and its debug output keeps the agents above the threshold, their
  // futures most likely first.
  q.future_scores[0] = {0.2, 0.8};
  const Plan plan = planFromPrediction(q, 0.5, 0.5, 0.9);
  ASSERT_EQ(plan.modes.size(), 3u);
  EXPECT_EQ(plan.best().score, p.plan_scores[0]);
  EXPECT_EQ(plan.modes[2].score, p.plan_scores[2]);
  ASSERT_EQ(plan.debug.agents.size(), 1u);
  EXPECT_EQ(plan.debug.agents[0].id, "det0");
  EXPECT_EQ(plan.debug.agent_futures[0][0], q.futures[0][1]);
  EXPECT_FALSE(plan.stop);  // no stop speed: never
}

TEST(Decode, APlanSlowerThanTheStopSpeedOverItsFirstSecondCommitsToAStop) {
  OpenLoopPrediction p;
  p.chosen = 0;
  p.plan_modes.emplace_back();
  for (double x : {0.1, 0.3, 1.0, 3.0, 6.0, 9.0}) p.plan_modes[0].emplace_back(x, 0.0);  // 0.3 m/s
  EXPECT_NEAR(meanSpeedOver(p.plan_modes[0], 0.5, 1.0), 0.3, 1e-12);
  EXPECT_TRUE(planFromPrediction(p, 0.5, 0.5, 0.5, 0.4).stop);
  EXPECT_FALSE(planFromPrediction(p, 0.5, 0.5, 0.5, 0.25).stop);
  EXPECT_FALSE(planFromPrediction(p, 0.5, 0.5, 0.5, 0.0).stop);
  p.plan_modes[0][1] = Vec2(0.5, 0.0);  // starting off: 0.5 m in the first second
  EXPECT_FALSE(planFromPrediction(p, 0.5, 0.5, 0.5, 0.4).stop);
}

// A model whose plan ignores the images: the ego-MLP prior with the decoder's head zeroed.
InvDriverModel imageBlindPlanner(const InvDriverConfig& c) {
  InvDriverConfig pc = c;
  pc.plan_prior = true;
  torch::manual_seed(4);
  InvDriverModel m(pc);
  torch::NoGradGuard no_grad;
  for (auto& p : m->planning_head->head->fc2->parameters()) p.zero_();
  m->eval();
  return m;
}

TEST(ImageSwap, AKnownAnswerPerModel) {
  torch::set_num_threads(1);
  torch::NoGradGuard no_grad;
  const InvDriverConfig c = tinyConfig();
  torch::manual_seed(2);
  ModelInput in = randomInput(c, 3);  // images differ, the rest is the same in every sample

  // Nothing but the images differs: swapping them moves the plan exactly as far as the other
  // sample's plan is, a share of 1.
  torch::manual_seed(0);
  InvDriverModel model(c);
  model->eval();
  ImageSwapProbe all;
  all.add(model->forward(in), model, in, c);
  const auto a = all.result();
  EXPECT_EQ(a["braking_lead_samples"], 0);
  EXPECT_TRUE(a["braking_lead_plan_m_median"].is_null());
  // The median over the marked samples is one of the marked samples' own displacements.
  ImageSwapProbe marked;
  const ModelOutput out = model->forward(in);
  marked.add(out, model, in, c, {true, false, false});
  const auto mk = marked.result();
  EXPECT_EQ(mk["braking_lead_samples"], 1);
  {
    ModelInput swapped = in;
    swapped.images = in.images.roll(1, 0);
    swapped.intrinsics = in.intrinsics.roll(1, 0);
    swapped.extrinsics = in.extrinsics.roll(1, 0);
    const auto first = (out.plan - model->forward(swapped).plan)[0].norm(2, -1).mean();
    EXPECT_NEAR(mk["braking_lead_plan_m_median"].get<double>(), first.item<double>(), 1e-5);
  }
  EXPECT_GT(a["plan_m"].get<double>(), 1e-4);
  EXPECT_NEAR(a["plan_share"].get<double>(), 1.0, 1e-4);
  EXPECT_GT(a["map_m"].get<double>(), 1e-4);
  EXPECT_GT(a["agent_m"].get<double>(), 1e-4);

  // Every sample with the same images: nothing moves.
  ModelInput same = in;
  same.images = in.images.narrow(0, 0, 1).expand_as(in.images).contiguous();
  ImageSwapProbe none;
  none.add(model->forward(same), model, same, c);
  for (const char* k : {"plan_m", "map_m", "agent_m"})
    EXPECT_LT(none.result()[k].get<double>(), 1e-5) << k;

  // A plan that ignores the images does not move, though the perception does; with another
  // ego status per sample its share is ~0.
  in.ego_status = torch::tensor({{2.0f, 0.0f, 0.0f}, {6.0f, 0.5f, 0.1f}, {10.0f, -1.0f, 0.0f}});
  InvDriverModel blind = imageBlindPlanner(c);
  ImageSwapProbe probe;
  probe.add(blind->forward(in), blind, in, c);
  const auto b = probe.result();
  EXPECT_LT(b["plan_m"].get<double>(), 1e-5);
  EXPECT_LT(b["plan_share"].get<double>(), 1e-4);
  EXPECT_GT(b["map_m"].get<double>(), 1e-4);
  EXPECT_LT(b["correction_m"].get<double>(), 1e-5);  // the plan is the prior's
  EXPECT_TRUE(a["correction_m"].is_null());          // no prior
  // With the head back, the scene moves the plan off the prior.
  {
    torch::manual_seed(6);
    for (auto& p : blind->planning_head->head->fc2->parameters()) p.normal_(0, 0.5);
  }
  ImageSwapProbe corrected;
  corrected.add(blind->forward(in), blind, in, c);
  EXPECT_GT(corrected.result()["correction_m"].get<double>(), 1e-3);
  EXPECT_TRUE(ImageSwapProbe().result().is_null());
}

}  // namespace
}  // namespace invd
