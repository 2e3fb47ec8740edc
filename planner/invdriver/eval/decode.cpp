#include "planner/invdriver/eval/decode.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "planner/invdriver/eval/open_loop_geometry.h"

namespace invd {
namespace {

constexpr int kMapClassCount = 3, kAgentClassCount = 6;
constexpr double kMinMotion = 0.2;  // m: smaller steps keep the agent's last heading

torch::Tensor cpuFloat(const torch::Tensor& t) {
  return t.detach().to(torch::kCPU, torch::kFloat).contiguous();
}

// Whether the agent's box, moved along `future`, overlaps the ego box at any common step.
bool collides(const std::vector<Box2>& ego_boxes, const Box2& agent, const Polyline& future) {
  const double ego_reach =
      ego_boxes.empty() ? 0 : 0.5 * std::hypot(ego_boxes[0].length, ego_boxes[0].width);
  const double reach = ego_reach + 0.5 * std::hypot(agent.length, agent.width);
  Vec2 prev = agent.centre();
  double yaw = agent.yaw;
  for (size_t t = 0; t < ego_boxes.size() && t < future.size(); ++t) {
    const Vec2 d = future[t] - prev;
    if (d.norm() > kMinMotion) yaw = std::atan2(d.y(), d.x());
    prev = future[t];
    if ((future[t] - ego_boxes[t].centre()).norm() > reach) continue;  // cannot overlap
    if (boxesIntersect(ego_boxes[t],
                       {future[t].x(), future[t].y(), yaw, agent.length, agent.width}))
      return true;
  }
  return false;
}

}  // namespace

std::vector<OpenLoopPrediction> decodePredictions(const ModelOutput& out,
                                                  const torch::Tensor& command,
                                                  const InvDriverConfig& cfg) {
  const auto map_pts = cpuFloat(out.map_points),
             map_prob = cpuFloat(torch::sigmoid(out.map_logits));
  const auto agent_prob = cpuFloat(torch::sigmoid(out.agent_logits));
  const auto boxes = cpuFloat(out.agent_boxes), motion = cpuFloat(out.motion);
  const auto motion_prob = cpuFloat(torch::softmax(out.motion_logits, -1));
  const auto plan = cpuFloat(out.plan);
  const auto cmd = command.to(torch::kCPU, torch::kLong).contiguous();
  const int64_t b = map_pts.size(0), mi = map_pts.size(1), mp = map_pts.size(2);
  const int64_t na = boxes.size(1), modes = motion.size(2), np = motion.size(3);
  const int64_t ki = plan.size(1), kp = plan.size(2);
  auto m = map_pts.accessor<float, 4>();
  auto mpr = map_prob.accessor<float, 3>();
  auto apr = agent_prob.accessor<float, 3>();
  auto bx = boxes.accessor<float, 3>();
  auto mo = motion.accessor<float, 5>();
  auto mop = motion_prob.accessor<float, 3>();
  auto pl = plan.accessor<float, 4>();
  auto cm = cmd.accessor<int64_t, 1>();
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
      ag.id = "det" + std::to_string(a);
      ag.box = {bx[i][a][0], bx[i][a][1], std::atan2(double(bx[i][a][4]), double(bx[i][a][5])),
                std::exp(double(bx[i][a][2])), std::exp(double(bx[i][a][3]))};
      ag.velocity = Vec2(bx[i][a][6], bx[i][a][7]);
      ag.speed = ag.velocity.norm();
      p.agents.push_back(ag);
      p.agent_scores.push_back(apr[i][a][best]);
      std::vector<Polyline> fut(static_cast<size_t>(modes));
      std::vector<double> prob;
      for (int64_t k = 0; k < modes; ++k) {
        for (int64_t t = 0; t < np; ++t)
          fut[size_t(k)].emplace_back(ag.box.x + mo[i][a][k][t][0], ag.box.y + mo[i][a][k][t][1]);
        prob.push_back(mop[i][a][k]);
      }
      p.futures.push_back(std::move(fut));
      p.future_scores.push_back(std::move(prob));
    }
    for (int64_t k = 0; k < ki; ++k) {
      std::vector<Vec2> mode;
      for (int64_t t = 0; t < kp; ++t) mode.emplace_back(pl[i][k][t][0], pl[i][k][t][1]);
      p.plan_modes.push_back(std::move(mode));
    }
    p.chosen = int(std::clamp<int64_t>(planMode(cfg, cm[i]), 0, ki - 1));
    p.plan = p.plan_modes[size_t(p.chosen)];
    p.plan_scores = planModeScores(p);
  }
  return preds;
}

std::vector<double> planModeScores(const OpenLoopPrediction& p, const EgoGeometry& ego) {
  std::vector<double> scores;
  for (const auto& mode : p.plan_modes) {
    const std::vector<Box2> ego_boxes = egoBoxesAlong(mode, ego);
    double risk = 0;
    for (size_t a = 0; a < p.agents.size() && a < p.futures.size(); ++a) {
      const auto& futures = p.futures[a];
      double hit = 0;
      for (size_t k = 0; k < futures.size(); ++k) {
        const double prob = a < p.future_scores.size() && k < p.future_scores[a].size()
                                ? p.future_scores[a][k]
                                : 1.0 / double(futures.size());
        if (collides(ego_boxes, p.agents[a].box, futures[k])) hit += prob;
      }
      risk = std::max(risk, std::min(1.0, p.agent_scores[a] * hit));
    }
    scores.push_back(1.0 - risk);
  }
  return scores;
}

double meanSpeedOver(const std::vector<Vec2>& points, double dt, double seconds) {
  double length = 0, t = 0;
  Vec2 prev = Vec2::Zero();
  for (const Vec2& q : points) {
    if (t + dt > seconds + 1e-9) break;
    length += (q - prev).norm();
    prev = q;
    t += dt;
  }
  return t > 0 ? length / t : 0.0;
}

Plan planFromPrediction(const OpenLoopPrediction& p, double dt, double map_score_threshold,
                        double agent_score_threshold, double stop_speed) {
  Plan plan;
  plan.dt = dt;
  for (size_t k = 0; k < p.plan_modes.size(); ++k) {
    Trajectory t;
    t.points = p.plan_modes[k];
    t.score = k < p.plan_scores.size() ? p.plan_scores[k] : 0.0;
    plan.modes.push_back(std::move(t));
  }
  plan.chosen = p.chosen;
  if (stop_speed > 0 && !plan.modes.empty())
    plan.stop = meanSpeedOver(plan.best().points, dt, 1.0) < stop_speed;
  for (size_t i = 0; i < p.map.size(); ++i)
    if (p.map_scores[i] >= map_score_threshold) plan.debug.map.push_back(p.map[i]);
  for (size_t i = 0; i < p.agents.size(); ++i) {
    if (p.agent_scores[i] < agent_score_threshold) continue;
    const auto& futures = p.futures[i];
    std::vector<size_t> order(futures.size());
    std::iota(order.begin(), order.end(), size_t(0));
    if (i < p.future_scores.size() && p.future_scores[i].size() == futures.size()) {
      const auto& prob = p.future_scores[i];
      std::stable_sort(order.begin(), order.end(),
                       [&](size_t x, size_t y) { return prob[x] > prob[y]; });
    }
    std::vector<Polyline> sorted;
    for (size_t k : order) sorted.push_back(futures[k]);
    plan.debug.agents.push_back(p.agents[i]);
    plan.debug.agent_futures.push_back(std::move(sorted));
  }
  return plan;
}

}  // namespace invd
