#include "render/bev_canvas.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "sim/world/frames.h"

namespace invd {
namespace {

const Pose2 kEgo{300.0, -120.0, 1.1};

Scene sceneWithAgentAt(double x, double y) {
  Scene s;
  s.ego.pose = kEgo;
  s.ego_box = egoBox(kEgo, s.ego_geometry);
  Agent a;
  a.id = "veh1";
  const Vec2 w = egoToWorld(kEgo, Vec2(x, y));
  a.box = {w.x(), w.y(), kEgo.yaw, 4.0, 2.0};  // aligned with the ego
  s.agents.push_back(a);
  return s;
}

TEST(BevCanvas, SizeAndPixelMapping) {
  const BevStyle st;
  const cv::Mat img = drawBev(sceneWithAgentAt(10, 5), nullptr, st);
  EXPECT_EQ(img.rows, 480);
  EXPECT_EQ(img.cols, 240);
  EXPECT_EQ(img.type(), CV_8UC3);
  const cv::Point2d p = bevPixel(st, {10, 5});  // x forward is up, y left is left
  EXPECT_DOUBLE_EQ(p.x, 80);
  EXPECT_DOUBLE_EQ(p.y, 160);
  EXPECT_DOUBLE_EQ(bevPixel(st, {0, 0}).x, 120);
  EXPECT_DOUBLE_EQ(bevPixel(st, {0, 0}).y, 240);
}

TEST(BevCanvas, AgentBoxLandsAtTheExpectedPixels) {
  BevStyle st;
  st.draw_grid = false;
  const cv::Mat with = drawBev(sceneWithAgentAt(10, 5), nullptr, st);
  Scene empty = sceneWithAgentAt(10, 5);
  empty.agents.clear();
  const cv::Mat without = drawBev(empty, nullptr, st);
  cv::Mat diff;
  cv::absdiff(with, without, diff);
  cv::Mat mask;
  cv::cvtColor(diff, mask, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point> changed;
  cv::findNonZero(mask > 30, changed);
  ASSERT_FALSE(changed.empty());
  const cv::Rect r = cv::boundingRect(changed);
  // Box 4 m x 2 m at (10, 5): columns 72..88, rows 144..176 (the heading tick goes further up).
  EXPECT_NEAR(r.x, 72, 2);
  EXPECT_NEAR(r.x + r.width, 88, 2);
  EXPECT_NEAR(r.y + r.height, 176, 2);
  EXPECT_LE(r.y, 144);
  EXPECT_EQ(mask.at<uint8_t>(168, 80), 0);  // the box is drawn as an outline
}

TEST(BevCanvas, PlanAndMarksDraw) {
  Scene s = sceneWithAgentAt(10, 5);
  Plan plan;
  for (int k = 0; k < 3; ++k) {
    Trajectory t;
    for (int i = 1; i <= 6; ++i) t.points.push_back({3.0 * i, 0.3 * (k - 1) * i});
    plan.modes.push_back(t);
  }
  plan.chosen = 1;
  plan.debug.agents.push_back(s.agents[0]);
  plan.debug.agents[0].box = {10, -5, 0, 4, 2};
  plan.debug.agent_futures = {{{{12, -5}, {14, -5}}}};
  BevMarks marks;
  marks.collision = true;
  const cv::Mat plain = drawBev(s, nullptr);
  const cv::Mat drawn = drawBev(s, &plan, {}, marks);
  cv::Mat diff;
  cv::absdiff(plain, drawn, diff);
  EXPECT_GT(cv::countNonZero(diff.reshape(1)), 500);
  // The chosen mode passes straight ahead: pixel at x = 9 m, y = 0.
  const cv::Point2d p = bevPixel({}, {9, 0});
  const cv::Vec3b c = drawn.at<cv::Vec3b>(int(p.y), int(p.x));
  EXPECT_GT(c[1], 200);  // yellow-ish (BGR 60, 255, 255)
  EXPECT_GT(c[2], 200);
}

}  // namespace
}  // namespace invd
