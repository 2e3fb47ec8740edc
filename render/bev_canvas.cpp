#include "render/bev_canvas.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/world/frames.h"

namespace invd {
namespace {

const cv::Scalar kBackground(32, 32, 32), kGrid(60, 60, 60), kDivider(200, 200, 200),
    kBoundary(60, 140, 255), kCrossing(255, 160, 60), kRoute(90, 200, 90), kEgo(255, 255, 255),
    kAgent(70, 200, 255), kPedestrian(200, 110, 255), kMode(150, 150, 150), kChosen(60, 255, 255),
    kPredicted(255, 90, 200), kFuture(210, 120, 255);

cv::Scalar mapColour(MapClass c) {
  switch (c) {
    case MapClass::divider:
      return kDivider;
    case MapClass::boundary:
      return kBoundary;
    case MapClass::ped_crossing:
      return kCrossing;
  }
  return kDivider;
}

struct Canvas {
  cv::Mat img;
  const BevStyle& st;
  static constexpr int kShift = 3;  // sub-pixel precision of OpenCV's drawing calls

  cv::Point px(const Vec2& p) const {
    const cv::Point2d q = bevPixel(st, p);
    return {int(std::lround((q.x - 0.5) * (1 << kShift))),
            int(std::lround((q.y - 0.5) * (1 << kShift)))};
  }
  void line(const Polyline& pts, const cv::Scalar& c, int w, bool closed = false,
            bool dashed = false) {
    if (pts.size() < 2) return;
    std::vector<Vec2> p = pts;
    if (closed) p.push_back(pts.front());
    for (size_t i = 0; i + 1 < p.size(); ++i) {
      if (!dashed) {
        cv::line(img, px(p[i]), px(p[i + 1]), c, w, cv::LINE_AA, kShift);
        continue;
      }
      const double len = (p[i + 1] - p[i]).norm();
      for (double s = 0; s < len; s += 1.6)
        cv::line(img, px(p[i] + (p[i + 1] - p[i]) * (s / len)),
                 px(p[i] + (p[i + 1] - p[i]) * (std::min(len, s + 0.8) / len)), c, w, cv::LINE_AA,
                 kShift);
    }
  }
  void box(const Box2& b, const cv::Scalar& c, int w, bool heading, bool dashed = false) {
    const auto corners = b.corners();
    line(corners, c, w, true, dashed);
    if (heading) {
      const Vec2 f(std::cos(b.yaw), std::sin(b.yaw));
      line({b.centre(), b.centre() + f * (0.5 * b.length + 1.0)}, c, w);
    }
  }
};

Polyline toEgo(const Pose2& ego, const Polyline& world) {
  Polyline out;
  out.reserve(world.size());
  for (const Vec2& p : world) out.push_back(worldToEgo(ego, p));
  return out;
}

Box2 boxToEgo(const Pose2& ego, const Box2& b) {
  const Pose2 p = worldToEgo(ego, Pose2{b.x, b.y, b.yaw});
  return {p.x, p.y, p.yaw, b.length, b.width};
}

}  // namespace

cv::Point2d bevPixel(const BevStyle& st, const Vec2& p) {
  return {(st.y_max - p.y()) * st.px_per_m, (st.x_max - p.x()) * st.px_per_m};
}

cv::Mat drawBev(const Scene& scene, const Plan* plan, const BevStyle& st, const BevMarks& marks,
                const Pose2* plan_pose) {
  const int rows = int(std::lround((st.x_max - st.x_min) * st.px_per_m));
  const int cols = int(std::lround((st.y_max - st.y_min) * st.px_per_m));
  Canvas cv_{cv::Mat(rows, cols, CV_8UC3, kBackground), st};
  const Pose2& ego = scene.ego.pose;
  if (st.draw_grid)
    for (int r = 10; r <= 40; r += 10)
      cv::circle(cv_.img, cv_.px({0, 0}), int(r * st.px_per_m) << Canvas::kShift, kGrid, 1,
                 cv::LINE_AA, Canvas::kShift);
  for (const MapElement& e : scene.map)
    cv_.line(toEgo(ego, e.points), mapColour(e.cls), 1, e.closed);
  if (st.draw_route && scene.route && scene.route->points.size() >= 2) {
    const RoutePath& r = *scene.route;
    Polyline ahead;
    for (size_t i = 0; i < r.points.size(); ++i)
      if (r.s[i] >= scene.route_progress - 5 && r.s[i] <= scene.route_progress + st.route_ahead)
        ahead.push_back(worldToEgo(ego, r.points[i]));
    cv_.line(ahead, kRoute, 2);
  }
  for (const StopLine& sl : scene.stop_lines) {
    const cv::Scalar c = sl.state == LightState::red      ? cv::Scalar(40, 40, 255)
                         : sl.state == LightState::yellow ? cv::Scalar(0, 210, 255)
                         : sl.state == LightState::green  ? cv::Scalar(60, 220, 60)
                                                          : cv::Scalar(150, 150, 150);
    cv::circle(cv_.img, cv_.px(worldToEgo(ego, sl.position)), 4 << Canvas::kShift, c, cv::FILLED,
               cv::LINE_AA, Canvas::kShift);
  }
  for (const Agent& a : scene.agents)
    cv_.box(boxToEgo(ego, a.box), a.cls == AgentClass::pedestrian ? kPedestrian : kAgent, 1, true);
  cv_.box(boxToEgo(ego, scene.ego_box), kEgo, 2, true);

  if (plan) {
    // Plan output is in the ego frame at plan time; bring it into the current ego frame.
    const Pose2 at = plan_pose ? *plan_pose : ego;
    auto now = [&](const Polyline& p) {
      Polyline out;
      for (const Vec2& q : p) out.push_back(worldToEgo(ego, egoToWorld(at, q)));
      return out;
    };
    for (const MapElement& e : plan->debug.map)
      cv_.line(now(e.points), kPredicted, 1, e.closed, true);
    for (size_t i = 0; i < plan->debug.agents.size(); ++i) {
      const Box2& b = plan->debug.agents[i].box;
      const Vec2 c = egoToWorld(at, b.centre());
      cv_.box(boxToEgo(ego, {c.x(), c.y(), b.yaw + at.yaw, b.length, b.width}), kPredicted, 1, true,
              true);
      if (i < plan->debug.agent_futures.size())
        for (const Polyline& f : plan->debug.agent_futures[i]) {
          Polyline path{b.centre()};
          path.insert(path.end(), f.begin(), f.end());
          cv_.line(now(path), kFuture, 1, false, true);
        }
    }
    for (size_t k = 0; k < plan->modes.size(); ++k) {
      if (int(k) == plan->chosen) continue;
      Polyline path{Vec2(0, 0)};
      path.insert(path.end(), plan->modes[k].points.begin(), plan->modes[k].points.end());
      cv_.line(now(path), kMode, 1);
    }
    if (plan->chosen >= 0 && size_t(plan->chosen) < plan->modes.size()) {
      Polyline path{Vec2(0, 0)};
      const auto& pts = plan->modes[size_t(plan->chosen)].points;
      path.insert(path.end(), pts.begin(), pts.end());
      cv_.line(now(path), kChosen, 3);
      for (const Vec2& q : now(pts))
        cv::circle(cv_.img, cv_.px(q), 2 << Canvas::kShift, kChosen, cv::FILLED, cv::LINE_AA,
                   Canvas::kShift);
    }
  }

  std::string labels;
  if (marks.collision) labels += "COLLISION ";
  if (marks.off_road) labels += "OFF-ROAD ";
  if (marks.red_light) labels += "RED-LIGHT ";
  if (!labels.empty()) {
    cv::rectangle(cv_.img, {0, 0}, {cols - 1, rows - 1}, cv::Scalar(0, 0, 255), 4);
    cv::putText(cv_.img, labels, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 255), 1,
                cv::LINE_AA);
  }
  if (!marks.text.empty())
    cv::putText(cv_.img, marks.text, {6, rows - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(230, 230, 230), 1, cv::LINE_AA);
  return cv_.img;
}

}  // namespace invd
