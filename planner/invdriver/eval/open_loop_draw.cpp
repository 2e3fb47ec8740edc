#include "planner/invdriver/eval/open_loop_draw.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace invd {
namespace {

std::vector<Vec2> withOrigin(const std::vector<Vec2>& pts) {
  std::vector<Vec2> v{Vec2(0, 0)};
  v.insert(v.end(), pts.begin(), pts.end());
  return v;
}

}  // namespace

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

}  // namespace invd
