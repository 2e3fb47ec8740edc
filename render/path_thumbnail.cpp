#include "render/path_thumbnail.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace invd {

namespace {

constexpr int kShift = 4;  // sub-pixel bits of the drawing calls

struct View {
  double x0 = 0, y1 = 0, k = 1;  // left, top (world) and px per m
  cv::Point px(const Vec2& p) const {
    const double s = k * (1 << kShift);
    return {int(std::lround((p.x() - x0) * s)), int(std::lround((y1 - p.y()) * s))};
  }
};

std::vector<cv::Point> toPixels(const View& v, const Polyline& line) {
  std::vector<cv::Point> out;
  out.reserve(line.size());
  for (const Vec2& p : line) out.push_back(v.px(p));
  return out;
}

bool overlaps(const Polyline& line, double x0, double x1, double y0, double y1) {
  if (line.empty()) return false;
  double ax = 1e300, bx = -1e300, ay = 1e300, by = -1e300;
  for (const Vec2& p : line) {
    ax = std::min(ax, p.x());
    bx = std::max(bx, p.x());
    ay = std::min(ay, p.y());
    by = std::max(by, p.y());
  }
  return bx >= x0 && ax <= x1 && by >= y0 && ay <= y1;
}

}  // namespace

cv::Scalar markerColour(const std::string& type) {
  if (type == "collision") return {40, 40, 235};         // red
  if (type == "off_road") return {0, 165, 255};          // orange
  if (type == "red_light") return {200, 60, 220};        // magenta
  if (type == "wrong_way") return {0, 230, 230};         // yellow
  if (type == "route_deviation") return {160, 192, 32};  // teal
  return {200, 200, 200};
}

cv::Mat drawPathThumbnail(const DrivableArea& area, const std::vector<MapElement>& elements,
                          const std::vector<Vec2>& path, const std::vector<PathMarker>& markers,
                          const std::vector<Vec2>& route, const ThumbnailStyle& style) {
  double ax = 1e300, bx = -1e300, ay = 1e300, by = -1e300;
  auto extend = [&](const Vec2& p) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return;
    ax = std::min(ax, p.x());
    bx = std::max(bx, p.x());
    ay = std::min(ay, p.y());
    by = std::max(by, p.y());
  };
  for (const Vec2& p : path) extend(p);
  for (const Vec2& p : route) extend(p);
  for (const PathMarker& m : markers) extend(m.at);
  if (ax > bx) ax = bx = ay = by = 0;  // nothing to show: the origin
  const double span = std::max(style.min_span_m, std::max(bx - ax, by - ay) + 2 * style.margin_m);
  const double cx = 0.5 * (ax + bx), cy = 0.5 * (ay + by);
  View v{cx - span / 2, cy + span / 2, style.size / span};
  const double x0 = cx - span / 2, x1 = cx + span / 2, y0 = cy - span / 2, y1 = cy + span / 2;

  cv::Mat img(style.size, style.size, CV_8UC3, cv::Scalar(38, 38, 38));
  auto fill = [&](const std::vector<Polyline>& polys, const cv::Scalar& colour) {
    for (const Polyline& poly : polys)
      if (poly.size() >= 3 && overlaps(poly, x0, x1, y0, y1)) {
        const std::vector<std::vector<cv::Point>> pts{toPixels(v, poly)};
        cv::fillPoly(img, pts, colour, cv::LINE_AA, kShift);
      }
  };
  fill(area.lanes, {88, 88, 88});
  fill(area.junctions, {88, 88, 88});
  for (const MapElement& e : elements) {
    if (!overlaps(e.points, x0, x1, y0, y1) || e.points.size() < 2) continue;
    const std::vector<std::vector<cv::Point>> pts{toPixels(v, e.points)};
    if (e.cls == MapClass::ped_crossing)
      cv::polylines(img, pts, true, {200, 200, 200}, 1, cv::LINE_AA, kShift);
    else if (e.cls == MapClass::boundary)
      cv::polylines(img, pts, e.closed, {170, 170, 170}, 1, cv::LINE_AA, kShift);
    else
      cv::polylines(img, pts, e.closed, {120, 160, 160}, 1, cv::LINE_AA, kShift);
  }
  if (route.size() >= 2) {
    const std::vector<std::vector<cv::Point>> pts{toPixels(v, route)};
    cv::polylines(img, pts, false, {220, 140, 160}, 1, cv::LINE_AA, kShift);
  }
  if (!path.empty()) {
    const std::vector<std::vector<cv::Point>> pts{toPixels(v, path)};
    cv::polylines(img, pts, false, {255, 170, 30}, 2, cv::LINE_AA, kShift);
    cv::circle(img, v.px(path.front()), 5 << kShift, {80, 200, 80}, cv::FILLED, cv::LINE_AA,
               kShift);
    cv::circle(img, v.px(path.back()), 4 << kShift, {255, 255, 255}, cv::FILLED, cv::LINE_AA,
               kShift);
  }
  for (const PathMarker& m : markers) {
    const cv::Point c = v.px(m.at);
    const cv::Scalar colour = markerColour(m.type);
    cv::circle(img, c, 7 << kShift, {20, 20, 20}, 3, cv::LINE_AA, kShift);
    cv::circle(img, c, 7 << kShift, colour, 2, cv::LINE_AA, kShift);
    if (m.type == "collision") {
      const int d = 4 << kShift;
      cv::line(img, c + cv::Point(-d, -d), c + cv::Point(d, d), colour, 2, cv::LINE_AA, kShift);
      cv::line(img, c + cv::Point(-d, d), c + cv::Point(d, -d), colour, 2, cv::LINE_AA, kShift);
    }
  }
  // Scale bar: 10 m in the bottom-left corner.
  const int bar = int(std::lround(10 * v.k));
  cv::line(img, {8, style.size - 10}, {8 + bar, style.size - 10}, {230, 230, 230}, 2);
  cv::putText(img, "10 m", {12 + bar, style.size - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
              {230, 230, 230}, 1, cv::LINE_AA);
  return img;
}

std::string encodePng(const cv::Mat& image) {
  std::vector<uchar> buf;
  if (!cv::imencode(".png", image, buf)) throw std::runtime_error("PNG encoding failed");
  return std::string(buf.begin(), buf.end());
}

}  // namespace invd
