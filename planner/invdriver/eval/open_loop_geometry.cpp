#include "planner/invdriver/eval/open_loop_geometry.h"

#include <algorithm>
#include <boost/geometry/algorithms/intersects.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <cmath>

#include "sim/world/polyline.h"

namespace invd {
namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint, /*ClockWise=*/false, /*Closed=*/true>;

constexpr double kMinSegment = 0.1;  // m: shorter segments have no heading

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// The signed heading changes between consecutive segments of at least kMinSegment.
std::vector<double> turnAngles(const std::vector<Vec2>& pts) {
  std::vector<double> turns;
  bool have = false;
  double last = 0;
  for (size_t i = 1; i < pts.size(); ++i) {
    const Vec2 d = pts[i] - pts[i - 1];
    if (d.norm() < kMinSegment) continue;
    const double h = std::atan2(d.y(), d.x());
    if (have) turns.push_back(wrap(h - last));
    last = h;
    have = true;
  }
  return turns;
}

BgPolygon polygonOf(const Box2& b) {
  BgPolygon poly;
  const auto corners = b.corners();  // counter-clockwise
  for (const auto& c : corners) bg::append(poly.outer(), BgPoint(c.x(), c.y()));
  bg::append(poly.outer(), BgPoint(corners.front().x(), corners.front().y()));
  return poly;
}

}  // namespace

Polyline resampleForChamfer(const Polyline& line, bool closed, int n) {
  if (line.empty()) return {};
  Polyline l = line;
  if (closed && l.size() > 2) l.push_back(l.front());
  if (l.size() < 2 || length(l) < 1e-9) return Polyline(size_t(n), line.front());
  return resample(l, size_t(std::max(2, n)));
}

double chamferDistance(const Polyline& a, bool a_closed, const Polyline& b, bool b_closed, int n) {
  const Polyline pa = resampleForChamfer(a, a_closed, n), pb = resampleForChamfer(b, b_closed, n);
  if (pa.empty() || pb.empty()) return 1e9;
  auto directed = [](const Polyline& x, const Polyline& y) {
    double acc = 0;
    for (const auto& p : x) {
      double best = 1e300;
      for (const auto& q : y) best = std::min(best, (p - q).squaredNorm());
      acc += std::sqrt(best);
    }
    return acc / double(x.size());
  };
  return 0.5 * (directed(pa, pb) + directed(pb, pa));
}

bool boxesIntersect(const Box2& a, const Box2& b) {
  return bg::intersects(polygonOf(a), polygonOf(b));
}

std::vector<Box2> egoBoxesAlong(const std::vector<Vec2>& pts, const EgoGeometry& ego) {
  std::vector<Box2> out;
  Vec2 prev(0, 0);
  double yaw = 0;
  for (const auto& p : pts) {
    const Vec2 d = p - prev;
    if (d.norm() > kMinSegment) yaw = std::atan2(d.y(), d.x());
    prev = p;
    const Vec2 c = p + ego.rear_axle_to_centre * Vec2(std::cos(yaw), std::sin(yaw));
    out.push_back({c.x(), c.y(), yaw, ego.length, ego.width});
  }
  return out;
}

std::pair<double, double> headingChanges(const std::vector<Vec2>& pts) {
  double sum = 0;
  const std::vector<double> turns = turnAngles(pts);
  for (double t : turns) sum += std::abs(t);
  return {sum, double(turns.size())};
}

Roughness& Roughness::operator+=(const Roughness& o) {
  jerk_sq_sum += o.jerk_sq_sum;
  jerk_n += o.jerk_n;
  flips += o.flips;
  pairs += o.pairs;
  return *this;
}

Roughness trajectoryRoughness(const std::vector<Vec2>& pts, double dt) {
  Roughness r;
  for (size_t i = 3; i < pts.size(); ++i) {
    const Vec2 third = pts[i] - 3.0 * pts[i - 1] + 3.0 * pts[i - 2] - pts[i - 3];
    r.jerk_sq_sum += (third / (dt * dt * dt)).squaredNorm();
    r.jerk_n += 1;
  }
  const std::vector<double> turns = turnAngles(pts);
  constexpr double kMinTurn = 1e-3;  // rad: below this a segment pair counts as straight
  for (size_t i = 1; i < turns.size(); ++i) {
    if (std::abs(turns[i]) < kMinTurn || std::abs(turns[i - 1]) < kMinTurn) continue;
    r.pairs += 1;
    if ((turns[i] > 0) != (turns[i - 1] > 0)) r.flips += 1;
  }
  return r;
}

}  // namespace invd
