// The plan in the route's frame (planner/invdriver/model/route_frame.h): zero offset lies on the
// route, through a bend too, the map is continuous, degenerate routes extend straight, and the
// gradient reaches both coordinates.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "planner/invdriver/model/route_frame.h"

namespace invd {
namespace {

// Six points 5 m of arc apart on a left-turning circle of radius `radius` that leaves the ego
// origin along +x; (1, 6, 2).
torch::Tensor leftCircle(double radius) {
  std::vector<float> xy;
  for (int k = 1; k <= 6; ++k) {
    const double a = 5.0 * k / radius;
    xy.push_back(float(radius * std::sin(a)));
    xy.push_back(float(radius * (1 - std::cos(a))));
  }
  return torch::tensor(xy).view({1, 6, 2});
}

torch::Tensor at(const torch::Tensor& route, double s, double d) {
  return routeFrameToEgo(torch::tensor({float(s), float(d)}).view({1, 1, 1, 2}), route).view({2});
}

TEST(RouteFrame, AStraightRouteIsTheEgoFrame) {
  auto route = torch::tensor({5.f, 0.f, 10.f, 0.f, 15.f, 0.f, 20.f, 0.f, 25.f, 0.f, 30.f, 0.f})
                   .view({1, 6, 2});
  for (double s : {-3.0, 0.0, 7.5, 30.0, 55.0})
    for (double d : {-1.5, 0.0, 2.0}) {
      auto p = at(route, s, d);
      EXPECT_NEAR(p[0].item<float>(), s, 1e-4) << s << " " << d;
      EXPECT_NEAR(p[1].item<float>(), d, 1e-4) << s << " " << d;
    }
}

TEST(RouteFrame, ZeroOffsetFollowsABendAndTheOffsetPointsLeft) {
  const double radius = 20.0;
  auto route = leftCircle(radius);
  const double chord = 2 * radius * std::sin(2.5 / radius);  // 5 m of arc as one segment
  for (int k = 1; k <= 6; ++k) {
    auto p = at(route, k * chord, 0.0);
    EXPECT_NEAR(p[0].item<float>(), route[0][k - 1][0].item<float>(), 1e-3) << k;
    EXPECT_NEAR(p[1].item<float>(), route[0][k - 1][1].item<float>(), 1e-3) << k;
  }
  // At a route point, +1 m of offset moves 1 m towards the circle's centre (0, radius).
  auto on = at(route, 3 * chord, 0.0), left = at(route, 3 * chord, 1.0);
  auto centre = torch::tensor({0.f, float(radius)});
  EXPECT_NEAR((left - on).norm().item<float>(), 1.0, 1e-4);
  EXPECT_NEAR((centre - left).norm().item<float>(), radius - 1.0, 0.05);
  // Past the route's end the plan goes on along its last direction.
  auto end = at(route, 6 * chord, 0.0), beyond = at(route, 6 * chord + 10, 0.0);
  auto dir = route[0][5] - route[0][4];
  EXPECT_NEAR((beyond - end).norm().item<float>(), 10.0, 1e-3);
  EXPECT_GT(((beyond - end) * dir).sum().item<float>() / dir.norm().item<float>(), 9.99);
}

TEST(RouteFrame, OffsetPointsAreContinuousAcrossVertices) {
  auto route = leftCircle(10.0);  // 0.5 rad per segment: a sharp bend
  const auto sd = torch::stack({torch::linspace(0, 35, 701), torch::full({701}, 1.5)}, 1);
  auto p = routeFrameToEgo(sd.view({1, 1, 701, 2}), route).view({701, 2});
  auto step = (p.narrow(0, 1, 700) - p.narrow(0, 0, 700)).norm(2, 1);
  // 5 cm of arc: on the offset curve at most 5 cm * (1 + 1.5 / 10) plus the blend's slack.
  EXPECT_LT(step.max().item<float>(), 0.08);
}

TEST(RouteFrame, ARouteClampedAtItsEndOrEmptyExtendsStraight) {
  // The path ends 12 m ahead: the last four points repeat its end.
  auto clamped = torch::tensor({5.f, 0.f, 10.f, 0.f, 12.f, 0.f, 12.f, 0.f, 12.f, 0.f, 12.f, 0.f})
                     .view({1, 6, 2});
  auto p = at(clamped, 20.0, 1.0);
  EXPECT_NEAR(p[0].item<float>(), 20.0, 1e-3);
  EXPECT_NEAR(p[1].item<float>(), 1.0, 1e-3);
  auto zeros = torch::zeros({1, 6, 2});  // every point at the origin
  p = at(zeros, 8.0, -2.0);
  EXPECT_NEAR(p[0].item<float>(), 8.0, 1e-3);
  EXPECT_NEAR(p[1].item<float>(), -2.0, 1e-3);
}

TEST(RouteFrame, GradientReachesArcLengthAndOffset) {
  auto route = leftCircle(15.0);
  auto sd = torch::tensor({12.0f, 0.5f, 31.0f, -0.3f}).view({1, 2, 1, 2}).requires_grad_();
  auto out = routeFrameToEgo(sd, route);
  ASSERT_EQ(out.sizes(), sd.sizes());
  (out * torch::tensor({1.0f, 3.0f})).sum().backward();  // weights: no normal sums to zero
  auto g = sd.grad();
  EXPECT_TRUE(torch::isfinite(g).all().item<bool>());
  EXPECT_GT(g.abs().min().item<float>(), 1e-3);
}

}  // namespace
}  // namespace invd
