#include "sim/traffic/route_path.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/world/polyline.h"

namespace invd {
namespace {

double turnSign(char dir) {
  if (dir == 'l' || dir == 'L' || dir == 't') return 1.0;
  if (dir == 'r' || dir == 'R') return -1.0;
  return 0.0;
}

class PathBuilder {
 public:
  void add(const Vec2& p, double speed, double turn) {
    if (!out_.points.empty() && (p - out_.points.back()).norm() < 0.05) return;
    out_.points.push_back(p);
    out_.speed_limit.push_back(speed);
    out_.turn_sign.push_back(turn);
  }
  double s() const { return length(out_.points); }
  RoutePath finish(const std::vector<std::string>& edges) {
    out_.edges = edges;
    out_.s = arcLengths(out_.points);
    return out_;
  }

 private:
  RoutePath out_;
};

// Car lanes of `e` that have a connection to `next`.
std::vector<int> lanesTowards(const RoadNetwork& net, const NetEdge& e, const std::string& next) {
  std::vector<int> out;
  for (const auto& c : net.connectionsFrom(e.id))
    if (c.to == next && c.from_lane < int(e.lanes.size()) && e.lanes[c.from_lane].allows_car &&
        std::find(out.begin(), out.end(), c.from_lane) == out.end())
      out.push_back(c.from_lane);
  return out;
}

int nearestLane(const std::vector<int>& lanes, int current) {
  int best = lanes.front();
  for (int l : lanes)
    if (std::abs(l - current) < std::abs(best - current)) best = l;
  return best;
}

// Appends a lane's shape; if `to_lane` differs, blends sideways over the last stretch.
void addEdgeLanes(PathBuilder& b, const NetEdge& e, int from_lane, int to_lane) {
  const NetLane& a = e.lanes[from_lane];
  const NetLane& z = e.lanes[to_lane];
  if (from_lane == to_lane) {
    for (const auto& p : a.shape) b.add(p, a.speed, 0.0);
    return;
  }
  const auto sa = arcLengths(a.shape), sz = arcLengths(z.shape);
  const double len = sa.back();
  const double end = std::max(0.0, len - 5.0);
  const double start = std::max(0.0, end - 60.0);
  const int n = std::max(2, int(std::ceil(len / 2.0)) + 1);
  for (int i = 0; i < n; ++i) {
    const double u = len * i / (n - 1);
    double w = end > start ? std::clamp((u - start) / (end - start), 0.0, 1.0) : 1.0;
    w = w * w * (3 - 2 * w);  // smoothstep
    const Vec2 pa = pointAt(a.shape, sa, u);
    const Vec2 pz = pointAt(z.shape, sz, u / len * sz.back());
    b.add((1 - w) * pa + w * pz, std::min(a.speed, z.speed), 0.0);
  }
}

}  // namespace

LaidOutRoute layOutRoute(const RoadNetwork& net, const std::vector<std::string>& edges,
                         int depart_lane) {
  if (edges.empty()) throw std::runtime_error("empty route");
  LaidOutRoute out;
  PathBuilder b;
  int lane = depart_lane;
  for (size_t i = 0; i < edges.size(); ++i) {
    const NetEdge* e = net.edge(edges[i]);
    if (!e) throw std::runtime_error("edge '" + edges[i] + "' is not in the network");
    if (lane < 0 || lane >= int(e->lanes.size()) || !e->lanes[lane].allows_car) lane = 0;
    while (lane < int(e->lanes.size()) && !e->lanes[lane].allows_car) ++lane;
    if (i + 1 == edges.size()) {
      addEdgeLanes(b, *e, lane, lane);
      break;
    }
    const auto towards = lanesTowards(net, *e, edges[i + 1]);
    if (towards.empty())
      throw std::runtime_error("no connection from edge '" + edges[i] + "' to '" + edges[i + 1] +
                               "'");
    const int exit_lane = nearestLane(towards, lane);
    addEdgeLanes(b, *e, lane, exit_lane);
    // Pick the connection from exit_lane, preferring a target lane usable further on.
    const NetConnection* conn = nullptr;
    std::vector<int> next_towards;
    if (i + 2 < edges.size())
      next_towards = lanesTowards(net, *net.edge(edges[i + 1]), edges[i + 2]);
    for (const auto& c : net.connectionsFrom(e->id)) {
      if (c.to != edges[i + 1] || c.from_lane != exit_lane) continue;
      const bool good =
          std::find(next_towards.begin(), next_towards.end(), c.to_lane) != next_towards.end();
      if (!conn || good) conn = &c;
      if (good) break;
    }
    if (!conn->tl.empty()) out.signals.push_back({b.s(), conn->tl, conn->link_index});
    const double junction_start = b.s();
    // Follow the chain of internal lanes through the junction.
    std::string via = conn->via;
    while (!via.empty()) {
      const NetLane* vl = net.lane(via);
      if (!vl) break;
      for (const auto& p : vl->shape) b.add(p, vl->speed, turnSign(conn->dir));
      const std::string via_edge = via.substr(0, via.rfind('_'));
      std::string next_via;
      for (const auto& c : net.connectionsFrom(via_edge))
        if (c.to == edges[i + 1]) next_via = c.via;
      via = next_via;
    }
    out.junction_spans.push_back({junction_start, b.s()});
    lane = conn->to_lane;
  }
  out.path = b.finish(edges);
  return out;
}

void trimPath(RoutePath& path, double s_end) {
  if (s_end >= path.length() || path.points.size() < 2) return;
  const Vec2 end = pointAt(path.points, path.s, s_end);
  size_t keep = 1;
  while (keep < path.s.size() && path.s[keep] < s_end) ++keep;
  path.points.resize(keep);
  path.s.resize(keep);
  path.speed_limit.resize(keep);
  path.turn_sign.resize(keep);
  path.points.push_back(end);
  path.s.push_back(s_end);
  path.speed_limit.push_back(path.speed_limit.back());
  path.turn_sign.push_back(0.0);
}

Command commandAt(const RoutePath& path, double s, double lookahead) {
  for (size_t i = 0; i + 1 < path.points.size(); ++i) {
    if (path.s[i + 1] < s) continue;
    if (path.s[i] > s + lookahead) break;
    if (path.turn_sign[i] > 0) return Command::left;
    if (path.turn_sign[i] < 0) return Command::right;
  }
  return Command::straight;
}

Vec2 targetPointAt(const RoutePath& path, double s, double ahead) {
  if (path.points.empty()) throw std::runtime_error("targetPointAt: empty route path");
  return pointAt(path.points, path.s, std::clamp(s + ahead, 0.0, path.length()));
}

}  // namespace invd
