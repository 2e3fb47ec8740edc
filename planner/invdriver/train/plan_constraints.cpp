#include "planner/invdriver/train/plan_constraints.h"

#include <cmath>

#include "sim/world/types.h"

namespace invd {
namespace {

constexpr double kEgoLength = EgoGeometry{}.length, kEgoWidth = EgoGeometry{}.width;

// Pairs (p1, p2) and (q1, q2) broadcastable (..., 2) -> (...) bool.
torch::Tensor segmentsIntersect(const torch::Tensor& p1, const torch::Tensor& p2,
                                const torch::Tensor& q1, const torch::Tensor& q2) {
  auto d1 = p2 - p1, d2 = q2 - q1, w = q1 - p1;
  auto d1x = d1.select(-1, 0), d1y = d1.select(-1, 1), d2x = d2.select(-1, 0),
       d2y = d2.select(-1, 1), wx = w.select(-1, 0), wy = w.select(-1, 1);
  auto det = d1x * d2y - d2x * d1y;
  auto ok = det != 0;
  auto safe = torch::where(ok, det, torch::ones_like(det));
  auto t1 = (wx * d2y - wy * d2x) / safe, t2 = (wx * d1y - wy * d1x) / safe;
  return ok.logical_and(t1 >= 0).logical_and(t1 <= 1).logical_and(t2 >= 0).logical_and(t2 <= 1);
}

// For each (b, t), the points of element index[b, t]: elements (B, V, P, 2) -> (B, T, P, 2).
torch::Tensor gatherElements(const torch::Tensor& elements, const torch::Tensor& index) {
  const int64_t b = elements.size(0), v = elements.size(1), p = elements.size(2);
  const int64_t t = index.size(1);
  return elements.unsqueeze(1)
      .expand({b, t, v, p, 2})
      .gather(2, index.view({b, t, 1, 1, 1}).expand({b, t, 1, p, 2}))
      .squeeze(2);
}

}  // namespace

torch::Tensor stepStarts(const torch::Tensor& ego) {
  return torch::cat({torch::zeros_like(ego.narrow(1, 0, 1)), ego.narrow(1, 0, ego.size(1) - 1)}, 1);
}

torch::Tensor planCollisionCost(const torch::Tensor& ego, const torch::Tensor& agents,
                                const torch::Tensor& valid, const LossConfig& l) {
  const int64_t b = ego.size(0), t = ego.size(1);
  if (agents.size(1) == 0) return torch::zeros({b, t, 2}, ego.options());
  auto e = ego.unsqueeze(1);  // (B, 1, T, 2)
  torch::Tensor keep;
  {
    torch::NoGradGuard no_grad;
    auto ok = valid.to(torch::kBool);
    if (ok.dim() == 2) ok = ok.unsqueeze(-1);  // per agent, else per agent and step
    keep = ok.logical_and((e - agents).norm(2, -1) <= l.collision_radius);
  }
  auto dx =
      (e.select(-1, 0) - agents.select(-1, 0)).abs().masked_fill(keep.logical_not(), kFarAway);
  auto dy =
      (e.select(-1, 1) - agents.select(-1, 1)).abs().masked_fill(keep.logical_not(), kFarAway);
  auto lat = (l.collision_lateral - std::get<0>(dy.min(1))).clamp_min(0);
  auto lon = (l.collision_longitudinal - std::get<0>(dx.min(1))).clamp_min(0);
  return torch::stack({lat, lon}, -1);
}

torch::Tensor planClearanceCost(const torch::Tensor& centre, const torch::Tensor& heading,
                                const torch::Tensor& agents, const torch::Tensor& shapes,
                                const torch::Tensor& valid, const LossConfig& l) {
  const int64_t b = centre.size(0), t = centre.size(1);
  if (agents.size(1) == 0) return torch::zeros({b, t}, centre.options());
  auto d = agents - centre.unsqueeze(1);  // (B, A, T, 2)
  auto ux = heading.select(-1, 0).unsqueeze(1), uy = heading.select(-1, 1).unsqueeze(1);
  auto along = d.select(-1, 0) * ux + d.select(-1, 1) * uy;  // (B, A, T)
  auto across = d.select(-1, 1) * ux - d.select(-1, 0) * uy;
  torch::Tensor reach_along, reach_across, keep;
  {
    torch::NoGradGuard no_grad;
    // The agent box's half extent along and across the ego's heading, plus the ego's and the
    // margins.
    auto rel = shapes.select(-1, 2).unsqueeze(-1) - torch::atan2(uy, ux);  // (B, A, T)
    auto half_l = 0.5 * shapes.select(-1, 0).unsqueeze(-1);
    auto half_w = 0.5 * shapes.select(-1, 1).unsqueeze(-1);
    reach_along = rel.cos().abs() * half_l + rel.sin().abs() * half_w +
                  (0.5 * kEgoLength + l.clearance_longitudinal);
    reach_across = rel.sin().abs() * half_l + rel.cos().abs() * half_w +
                   (0.5 * kEgoWidth + l.clearance_lateral);
    auto ok = valid.to(torch::kBool);
    if (ok.dim() == 2) ok = ok.unsqueeze(-1);
    keep = ok.logical_and(along > 0);
  }
  auto overlap = torch::min(reach_along - along.abs(), reach_across - across.abs()).clamp_min(0);
  return std::get<0>(overlap.masked_fill(keep.logical_not(), 0).max(1));
}

torch::Tensor planBoundaryCost(const torch::Tensor& ego, const torch::Tensor& boundaries,
                               const torch::Tensor& valid, const LossConfig& l) {
  const int64_t b = ego.size(0), t = ego.size(1);
  if (boundaries.size(1) == 0) return torch::zeros({b, t}, ego.options());
  auto pts =
      boundaries.masked_fill(valid.to(torch::kBool).logical_not().view({b, -1, 1, 1}), kFarAway);
  auto diff = ego.view({b, t, 1, 1, 2}) - pts.unsqueeze(1);  // (B, T, V, P, 2)
  auto dist = (diff.pow(2).sum(-1) + 1e-12).sqrt();          // (B, T, V, P)
  auto d_inst = std::get<0>(dist.min(-1));                   // (B, T, V)
  auto cost = (l.boundary_distance - std::get<0>(d_inst.min(-1))).clamp_min(0);
  torch::Tensor crossed;
  {
    torch::NoGradGuard no_grad;
    auto inst = gatherElements(pts, d_inst.argmin(-1));  // (B, T, P, 2)
    const int64_t p = inst.size(2);
    auto hit = segmentsIntersect(stepStarts(ego).unsqueeze(2), ego.unsqueeze(2),
                                 inst.narrow(2, 0, p - 1), inst.narrow(2, 1, p - 1))
                   .any(-1);
    crossed = std::get<0>(hit.to(torch::kLong).cummax(1)) > 0;
  }
  return cost.masked_fill(crossed, 0);
}

torch::Tensor planDirectionCost(const torch::Tensor& ego, const torch::Tensor& dividers,
                                const torch::Tensor& valid, const LossConfig& l) {
  const int64_t b = ego.size(0), t = ego.size(1);
  if (dividers.size(1) == 0) return torch::zeros({b, t}, ego.options());
  torch::Tensor lane_yaw, far;
  {
    torch::NoGradGuard no_grad;
    auto pts =
        dividers.masked_fill(valid.to(torch::kBool).logical_not().view({b, -1, 1, 1}), kFarAway);
    auto dist = (ego.view({b, t, 1, 1, 2}) - pts.unsqueeze(1)).norm(2, -1);  // (B, T, V, P)
    auto inst = gatherElements(pts, std::get<0>(dist.min(-1)).argmin(-1));   // (B, T, P, 2)
    const int64_t p = inst.size(2);
    auto [dmin, idx] = (ego.unsqueeze(2) - inst).norm(2, -1).min(-1);  // (B, T)
    auto s = idx.clamp_max(p - 2);
    auto a = inst.gather(2, s.view({b, t, 1, 1}).expand({b, t, 1, 2})).squeeze(2);
    auto e = inst.gather(2, (s + 1).view({b, t, 1, 1}).expand({b, t, 1, 2})).squeeze(2);
    auto dir = e - a;
    lane_yaw = torch::atan2(dir.select(-1, 1), dir.select(-1, 0));
    far = dmin > l.direction_distance;
  }
  auto seg = ego - stepStarts(ego);
  auto short_seg = seg.detach().norm(2, -1) < 1e-4;  // heading undefined
  auto safe = torch::where(short_seg.unsqueeze(-1), torch::tensor({1.0, 0.0}, seg.options()), seg);
  auto diff = torch::atan2(safe.select(-1, 1), safe.select(-1, 0)) - lane_yaw;
  diff = torch::atan2(diff.sin(), diff.cos());  // (-pi, pi]
  diff =
      torch::where(diff > M_PI / 2, diff - M_PI, torch::where(diff < -M_PI / 2, diff + M_PI, diff));
  auto moved = (ego.select(1, t - 1) - ego.select(1, 0)).detach().norm(2, -1);  // (B)
  auto still = (moved < l.direction_min_motion).unsqueeze(1).expand({b, t});
  return diff.abs().masked_fill(far.logical_or(short_seg).logical_or(still), 0);
}

}  // namespace invd
