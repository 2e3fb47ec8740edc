#include "sim/traffic/map_extraction.h"

#include <algorithm>
#include <set>

#include "sim/world/polyline.h"

namespace invd {
namespace {

std::vector<const NetLane*> carLanes(const NetEdge& e) {
  std::vector<const NetLane*> out;
  for (const auto& l : e.lanes)
    if (l.allows_car && l.shape.size() >= 2) out.push_back(&l);
  std::sort(out.begin(), out.end(), [](auto a, auto b) { return a->index < b->index; });
  return out;
}

Polyline midline(const Polyline& a, const Polyline& b) {
  const size_t n = std::max<size_t>(2, std::max(a.size(), b.size()) * 2);
  const Polyline ra = resample(a, n), rb = resample(b, n);
  Polyline out(n);
  for (size_t i = 0; i < n; ++i) out[i] = 0.5 * (ra[i] + rb[i]);
  return out;
}

Polyline crossingPolygon(const NetLane& l) {
  if (l.shape.size() < 2) return {};
  const Vec2 a = l.shape.front(), b = l.shape.back();
  const Vec2 d = (b - a).normalized();
  const Vec2 n(-d.y(), d.x());
  const double h = 0.5 * l.width;
  return {a + h * n, b + h * n, b - h * n, a - h * n};
}

}  // namespace

ExtractedMap extractMap(const RoadNetwork& net) {
  ExtractedMap m;
  auto addElement = [&m](MapClass cls, Polyline pts, bool closed) {
    if (pts.size() < 2) return;
    m.elements.push_back({cls, std::move(pts), closed});
  };
  for (const auto& e : net.edges()) {
    if (e.function == "crossing") {
      for (const auto& l : e.lanes) addElement(MapClass::ped_crossing, crossingPolygon(l), true);
      continue;
    }
    const auto lanes = carLanes(e);
    if (lanes.empty()) continue;
    for (const NetLane* l : lanes) {
      m.drivable.lanes.push_back(laneOutline(*l));
      m.drivable.lane_centres.push_back(l->shape);
      m.drivable.lane_ids.push_back(l->id);
    }
    if (!e.isNormal()) continue;
    for (size_t i = 0; i + 1 < lanes.size(); ++i)
      addElement(MapClass::divider, midline(lanes[i]->shape, lanes[i + 1]->shape), false);
    const NetLane& right = *lanes.front();
    const NetLane& left = *lanes.back();
    addElement(MapClass::boundary, offset(right.shape, -0.5 * right.width), false);
    const NetEdge* opp = net.opposite(e);
    if (!opp) {
      addElement(MapClass::boundary, offset(left.shape, 0.5 * left.width), false);
    } else if (e.id < opp->id) {  // the shared centre line, emitted once per road
      addElement(MapClass::divider, offset(left.shape, 0.5 * left.width), false);
    }
  }
  for (const auto& j : net.junctions())
    if (j.shape.size() >= 3 && j.type != "internal" && j.type != "dead_end")
      m.drivable.junctions.push_back(j.shape);
  for (const auto& el : m.elements) {
    Vec2 lo = el.points[0], hi = el.points[0];
    for (const auto& p : el.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    m.bounds.push_back({lo, hi});
  }
  return m;
}

std::vector<int> routeCorridor(const RoadNetwork& net, const DrivableArea& area,
                               const std::vector<std::string>& route_edges) {
  std::set<std::string> edges(route_edges.begin(), route_edges.end());
  for (size_t i = 0; i + 1 < route_edges.size(); ++i)
    for (const auto& c : net.connectionsFrom(route_edges[i])) {
      if (c.to != route_edges[i + 1]) continue;
      // Follow the chain of internal lanes through the junction.
      for (std::string via = c.via; !via.empty();) {
        const std::string via_edge = via.substr(0, via.rfind('_'));
        if (!edges.insert(via_edge).second) break;
        std::string next;
        for (const auto& cc : net.connectionsFrom(via_edge))
          if (cc.to == route_edges[i + 1]) next = cc.via;
        via = next;
      }
    }
  std::vector<int> out;
  for (size_t i = 0; i < area.lane_ids.size(); ++i) {
    const std::string& id = area.lane_ids[i];
    if (edges.count(id.substr(0, id.rfind('_')))) out.push_back(int(i));
  }
  return out;
}

std::vector<MapElement> ExtractedMap::near(const Vec2& centre, double radius) const {
  std::vector<MapElement> out;
  for (size_t i = 0; i < elements.size(); ++i) {
    const auto& [lo, hi] = bounds[i];
    const Vec2 closest = centre.cwiseMax(lo).cwiseMin(hi);
    if ((closest - centre).norm() <= radius) out.push_back(elements[i]);
  }
  return out;
}

}  // namespace invd
