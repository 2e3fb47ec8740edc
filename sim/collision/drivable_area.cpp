#include "sim/collision/drivable_area.h"

#include <algorithm>
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <cmath>
#include <limits>
#include <utility>

namespace invd {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

using BgPoint = bg::model::d2::point_xy<double>;
using BgBox = bg::model::box<BgPoint>;
using BgPolygon = bg::model::polygon<BgPoint>;
using Entry = std::pair<BgBox, unsigned>;  // polygon bounding box, index into polygons

struct DrivableAreaIndex::Impl {
  std::vector<BgPolygon> polygons;  // lanes first (same indices as DrivableArea::lanes)
  size_t lanes = 0;
  std::vector<Polyline> centres;  // per lane, may be empty
  bgi::rtree<Entry, bgi::rstar<16>> tree;

  // 0 inside polygon i, else the distance to its boundary.
  double distance(const BgPoint& p, unsigned i) const { return bg::distance(p, polygons[i]); }
};

namespace {

BgPolygon toPolygon(const Polyline& line) {
  BgPolygon poly;
  for (const Vec2& v : line) bg::append(poly.outer(), BgPoint(v.x(), v.y()));
  bg::correct(poly);  // closes the ring and fixes the orientation
  return poly;
}

BgBox around(const Vec2& p, double r) {
  return BgBox(BgPoint(p.x() - r, p.y() - r), BgPoint(p.x() + r, p.y() + r));
}

}  // namespace

DrivableAreaIndex::DrivableAreaIndex(const DrivableArea& area) : impl_(new Impl) {
  impl_->lanes = area.lanes.size();
  impl_->centres = area.lane_centres;
  impl_->centres.resize(area.lanes.size());
  impl_->polygons.reserve(area.lanes.size() + area.junctions.size());
  std::vector<Entry> entries;
  auto add = [&](const Polyline& line) {
    const unsigned index = static_cast<unsigned>(impl_->polygons.size());
    impl_->polygons.push_back(line.size() >= 3 ? toPolygon(line) : BgPolygon());
    if (line.size() >= 3)
      entries.emplace_back(bg::return_envelope<BgBox>(impl_->polygons.back()), index);
  };
  for (const Polyline& l : area.lanes) add(l);
  for (const Polyline& j : area.junctions) add(j);
  impl_->tree = bgi::rtree<Entry, bgi::rstar<16>>(entries.begin(), entries.end());  // packed
}

DrivableAreaIndex::~DrivableAreaIndex() = default;
DrivableAreaIndex::DrivableAreaIndex(DrivableAreaIndex&&) noexcept = default;
DrivableAreaIndex& DrivableAreaIndex::operator=(DrivableAreaIndex&&) noexcept = default;

size_t DrivableAreaIndex::polygonCount() const { return impl_->tree.size(); }

double DrivableAreaIndex::distanceOutside(const Vec2& p) const {
  const BgPoint q(p.x(), p.y());
  double best = std::numeric_limits<double>::infinity();
  // Boxes in increasing distance; a box's distance bounds its polygon's from below.
  for (auto it = impl_->tree.qbegin(bgi::nearest(q, static_cast<unsigned>(impl_->tree.size())));
       it != impl_->tree.qend(); ++it) {
    if (bg::distance(q, it->first) >= best) break;
    best = std::min(best, impl_->distance(q, it->second));
    if (best <= 0) return 0;
  }
  return best;
}

bool DrivableAreaIndex::nearDrivable(const Vec2& p, double tolerance) const {
  const BgPoint q(p.x(), p.y());
  for (auto it = impl_->tree.qbegin(bgi::intersects(around(p, tolerance)));
       it != impl_->tree.qend(); ++it)
    if (impl_->distance(q, it->second) <= tolerance) return true;
  return false;
}

bool DrivableAreaIndex::cornersOffRoad(const Box2& box, double tolerance) const {
  for (const Vec2& c : box.corners())
    if (!nearDrivable(c, tolerance)) return true;
  return false;
}

std::vector<int> DrivableAreaIndex::lanesNear(const Vec2& p, double tolerance) const {
  const BgPoint q(p.x(), p.y());
  std::vector<int> out;
  for (auto it = impl_->tree.qbegin(bgi::intersects(around(p, tolerance)));
       it != impl_->tree.qend(); ++it)
    if (it->second < impl_->lanes && impl_->distance(q, it->second) <= tolerance)
      out.push_back(static_cast<int>(it->second));
  std::sort(out.begin(), out.end());
  return out;
}

bool DrivableAreaIndex::inJunction(const Vec2& p) const {
  const BgPoint q(p.x(), p.y());
  for (auto it = impl_->tree.qbegin(bgi::intersects(around(p, 0.0))); it != impl_->tree.qend();
       ++it)
    if (it->second >= impl_->lanes && impl_->distance(q, it->second) <= 0) return true;
  return false;
}

double DrivableAreaIndex::laneDirection(int lane, const Vec2& p) const {
  if (lane < 0 || size_t(lane) >= impl_->lanes) return std::numeric_limits<double>::quiet_NaN();
  const Polyline& c = impl_->centres[size_t(lane)];
  if (c.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double best = std::numeric_limits<double>::infinity();
  Vec2 dir(1, 0);
  for (size_t i = 0; i + 1 < c.size(); ++i) {
    const Vec2 d = c[i + 1] - c[i];
    const double len2 = d.squaredNorm();
    if (len2 < 1e-12) continue;
    const double u = std::clamp((p - c[i]).dot(d) / len2, 0.0, 1.0);
    const double dist = (c[i] + u * d - p).squaredNorm();
    if (dist < best) best = dist, dir = d;
  }
  return std::atan2(dir.y(), dir.x());
}

int DrivableAreaIndex::laneContainingBox(const Box2& box, double tolerance) const {
  const std::vector<Vec2> corners = box.corners();
  std::vector<BgPoint> pts;
  BgBox env;
  bg::assign_inverse(env);
  for (const Vec2& c : corners) {
    pts.emplace_back(c.x(), c.y());
    bg::expand(env, pts.back());
  }
  // A lane holding every corner has a bounding box that, grown by the tolerance, covers env.
  double lo[2] = {bg::get<bg::min_corner, 0>(env) + tolerance,
                  bg::get<bg::min_corner, 1>(env) + tolerance};
  double hi[2] = {bg::get<bg::max_corner, 0>(env) - tolerance,
                  bg::get<bg::max_corner, 1>(env) - tolerance};
  for (int k = 0; k < 2; ++k)
    if (lo[k] > hi[k]) lo[k] = hi[k] = 0.5 * (lo[k] + hi[k]);
  const BgBox shrunk(BgPoint(lo[0], lo[1]), BgPoint(hi[0], hi[1]));
  int found = -1;
  for (auto it = impl_->tree.qbegin(bgi::covers(shrunk)); it != impl_->tree.qend(); ++it) {
    const unsigned i = it->second;
    if (i >= impl_->lanes) continue;
    if (found >= 0 && static_cast<int>(i) > found) continue;  // report the lowest index
    bool all = true;
    for (const BgPoint& q : pts)
      if (impl_->distance(q, i) > tolerance) {
        all = false;
        break;
      }
    if (all) found = static_cast<int>(i);
  }
  return found;
}

}  // namespace invd
