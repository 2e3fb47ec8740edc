// InVDriver's planning constraints (planner/invdriver/train/plan_constraints.h): each is zero when
// respected and positive when violated, and its gradient moves the plan.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "planner/invdriver/train/plan_constraints.h"
#include "sim/world/types.h"

namespace invd {
namespace {

constexpr int64_t kP = 20;

// A straight line from a to b with kP points.
torch::Tensor line(double ax, double ay, double bx, double by) {
  auto s = torch::linspace(0, 1, kP).unsqueeze(1);
  return torch::cat({ax + (bx - ax) * s, ay + (by - ay) * s}, 1);
}

torch::Tensor straightPlan(double step = 2.5) {
  return (torch::arange(1, 7, torch::kFloat) * step).unsqueeze(1) *
         torch::tensor({1.0f, 0.0f}).unsqueeze(0);
}

TEST(PlanConstraints, CollisionConstraint) {
  const LossConfig l;
  auto ego = straightPlan().unsqueeze(0);  // (1, 6, 2) along +x
  auto at = [](double x, double y) {
    return torch::tensor({float(x), float(y)}).expand({1, 1, 6, 2});
  };
  auto yes = torch::ones({1, 1}, torch::kBool), no = torch::zeros({1, 1}, torch::kBool);
  EXPECT_EQ(planCollisionCost(ego, at(5, 6), yes, l).sum().item<double>(), 0.0);   // beside
  EXPECT_EQ(planCollisionCost(ego, at(40, 0), yes, l).sum().item<double>(), 0.0);  // far ahead
  auto hit = planCollisionCost(ego, at(5, 0.5), yes, l);
  EXPECT_GT(hit.sum().item<double>(), 0.0);
  EXPECT_NEAR(hit[0][1][0].item<double>(), 1.0, 1e-5);  // lateral 1.5 - 0.5 at x = 5
  EXPECT_NEAR(hit[0][1][1].item<double>(), 3.0, 1e-5);  // longitudinal 3.0 - 0
  EXPECT_EQ(planCollisionCost(ego, at(5, 0.5), no, l).sum().item<double>(), 0.0);  // low score
  // Gradients push the ego, not the agent.
  auto e = ego.clone().requires_grad_(true);
  planCollisionCost(e, at(5, 0.5), yes, l).sum().backward();
  EXPECT_GT(e.grad().abs().sum().item<double>(), 0.0);
}

TEST(PlanConstraints, BoundaryConstraint) {
  const LossConfig l;
  auto ego = straightPlan().unsqueeze(0);
  auto yes = torch::ones({1, 1}, torch::kBool), no = torch::zeros({1, 1}, torch::kBool);
  auto side = [](double y) { return line(-30, y, 30, y).view({1, 1, kP, 2}); };
  EXPECT_EQ(planBoundaryCost(ego, side(3), yes, l).sum().item<double>(), 0.0);
  EXPECT_GT(planBoundaryCost(ego, side(0.5), yes, l).sum().item<double>(), 0.0);
  EXPECT_EQ(planBoundaryCost(ego, side(0.5), no, l).sum().item<double>(), 0.0);
  // A plan that crosses a boundary across its path at x = 5.5 during step 2 and then lingers
  // near it: the cost counts before the crossing only.
  auto across = line(5.5, -10, 5.5, 10).view({1, 1, kP, 2});
  auto ego2 =
      torch::tensor({{2.5f, 0.f}, {5.f, 0.f}, {6.f, 0.f}, {6.2f, 0.f}, {6.4f, 0.f}, {6.6f, 0.f}})
          .unsqueeze(0);
  auto cost = planBoundaryCost(ego2, across, yes, l);
  EXPECT_GT(cost[0][1].item<double>(), 0.0);
  for (int t = 2; t < 6; ++t) EXPECT_EQ(cost[0][t].item<double>(), 0.0) << t;
}

TEST(PlanConstraints, DirectionConstraint) {
  const LossConfig l;
  auto yes = torch::ones({1, 1}, torch::kBool);
  auto div = [](double y, bool reversed) {
    auto p = line(-30, y, 30, y);
    return (reversed ? p.flip(0) : p).view({1, 1, kP, 2});
  };
  auto ego = straightPlan().unsqueeze(0);
  EXPECT_LT(planDirectionCost(ego, div(1, false), yes, l).sum().item<double>(), 1e-6);
  EXPECT_LT(planDirectionCost(ego, div(1, true), yes, l).sum().item<double>(), 1e-5);  // folded
  const double a = 30 * 3.14159265 / 180;
  auto slanted = ((torch::arange(1, 7, torch::kFloat) * 2.5).unsqueeze(1) *
                  torch::tensor({float(std::cos(a)), float(std::sin(a))}).unsqueeze(0))
                     .unsqueeze(0);
  auto cost = planDirectionCost(slanted, div(1, false), yes, l);
  EXPECT_NEAR(cost[0][0].item<double>(), a, 1e-4);  // first point 1.25 m from the divider
  EXPECT_EQ(planDirectionCost(slanted, div(12, false), yes, l).sum().item<double>(), 0.0);  // far
  EXPECT_EQ(planDirectionCost(slanted, div(1, false), torch::zeros({1, 1}, torch::kBool), l)
                .sum()
                .item<double>(),
            0.0);
  // A (nearly) static ego: no loss, and no NaN gradient from zero-length steps.
  auto still = torch::zeros({1, 6, 2}).requires_grad_(true);
  auto s = planDirectionCost(still, div(1, false), yes, l).sum();
  EXPECT_EQ(s.item<double>(), 0.0);
  s.backward();
  EXPECT_FALSE(torch::isnan(still.grad()).any().item<bool>());
}

// One ego step at the origin heading +x, against one agent of the given shape and place.
double clearanceCost(double x, double y, double yaw, const LossConfig& l,
                     torch::Tensor* grad = nullptr) {
  auto centre = torch::zeros({1, 1, 2}, torch::requires_grad());
  auto heading = torch::tensor({1.0f, 0.0f}).view({1, 1, 2});
  auto agents = torch::tensor({float(x), float(y)}).view({1, 1, 1, 2});
  auto shapes = torch::tensor({4.5f, 1.9f, float(yaw)}).view({1, 1, 3});
  auto cost =
      planClearanceCost(centre, heading, agents, shapes, torch::ones({1, 1}, torch::kBool), l);
  if (grad) {
    cost.sum().backward();
    *grad = centre.grad();
  }
  return cost.item<double>();
}

TEST(PlanConstraints, ClearanceCostsAPlanThatCreepsIntoAStoppedLeadBeforeItTouches) {
  const LossConfig l;
  const double reach = 0.5 * 4.5 + 0.5 * EgoGeometry{}.length + l.clearance_longitudinal;
  // A stopped car 6 m ahead (centres): the cars do not touch, but the gap is under the margin.
  torch::Tensor grad;
  EXPECT_NEAR(clearanceCost(6.0, 0.0, 0.0, l, &grad), reach - 6.0, 1e-5);
  EXPECT_GT(grad[0][0][0].item<double>(), 0.0);  // descent moves the ego back
  // VAD's collision term sees nothing there: the centre is farther than collision_radius.
  auto ego = torch::zeros({1, 1, 2});
  EXPECT_EQ(planCollisionCost(ego, torch::tensor({6.0f, 0.0f}).view({1, 1, 1, 2}),
                              torch::ones({1, 1}, torch::kBool), l)
                .sum()
                .item<double>(),
            0.0);
  EXPECT_EQ(clearanceCost(reach + 0.5, 0.0, 0.0, l), 0.0);  // far enough
  EXPECT_EQ(clearanceCost(-5.0, 0.0, 0.0, l), 0.0);         // behind: not the ego's to keep
  EXPECT_EQ(clearanceCost(5.0, 3.5, 0.0, l), 0.0);          // in the next lane
  // A car crossing in front, turned 90 degrees: its width, not its length, faces the ego.
  const double crossing = 0.5 * 1.9 + 0.5 * EgoGeometry{}.length + l.clearance_longitudinal;
  EXPECT_NEAR(clearanceCost(4.0, 0.0, M_PI / 2, l), crossing - 4.0, 1e-4);
}

}  // namespace
}  // namespace invd
