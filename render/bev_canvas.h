// Bird's-eye-view canvas of a tick for videos and debugging (OpenCV, BGR): ground truth in the ego
// frame (x forward = up, y left = left), the route, the plan's modes and its perception output.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "sim/world/plan.h"
#include "sim/world/types.h"

namespace invd {

struct BevStyle {
  double px_per_m = 8;
  double x_min = -30, x_max = 30, y_min = -15, y_max = 15;  // ego frame, metres
  bool draw_route = true;
  bool draw_grid = true;    // 10 m rings
  double route_ahead = 60;  // metres of route drawn past the ego
};

// Infractions this tick, marked on the canvas (red frame and labels).
struct BevMarks {
  bool collision = false, off_road = false, red_light = false;
  std::string text;  // free text drawn in the bottom-left corner
};

// The canvas is (x_max - x_min) * px_per_m rows by (y_max - y_min) * px_per_m columns.
// `plan` may be null; `plan_pose` is the ego pose the plan was made at (null: the current pose).
cv::Mat drawBev(const Scene& scene, const Plan* plan, const BevStyle& style = {},
                const BevMarks& marks = {}, const Pose2* plan_pose = nullptr);

// Continuous pixel (column, row) of an ego-frame point; pixel centres at +0.5.
cv::Point2d bevPixel(const BevStyle& style, const Vec2& ego_xy);

}  // namespace invd
