// Lays an edge route out as one lane-level path: lane shapes joined through the junctions'
// internal lanes, with lane changes blended in where the next connection needs another lane.
#pragma once

#include <string>
#include <vector>

#include "sim/traffic/network.h"

namespace invd {

// A signalised link on the path: its stop line sits at arc length `s`.
struct PathSignal {
  double s = 0;
  std::string tls;
  int link_index = -1;
};

struct LaidOutRoute {
  RoutePath path;
  std::vector<PathSignal> signals;
  std::vector<std::pair<double, double>> junction_spans;  // [s0, s1] of each junction passage
};

// Throws std::runtime_error when consecutive edges are not connected for cars.
LaidOutRoute layOutRoute(const RoadNetwork& net, const std::vector<std::string>& edges,
                         int depart_lane);

// Cuts the path at arc length s_end (no-op beyond its end).
void trimPath(RoutePath& path, double s_end);

// The driving command at arc length s: the turn of the next junction passage that starts within
// `lookahead` metres (left / right), else straight. The closed loop and the dataset share it.
Command commandAt(const RoutePath& path, double s, double lookahead);

// How far ahead along the route the navigation target point lies (TransFuser-style guidance).
constexpr double kTargetDistance = 30.0;

// The navigation target point (world frame): the path point `ahead` metres past arc length s,
// or the path's end when that lies beyond it.
Vec2 targetPointAt(const RoutePath& path, double s, double ahead = kTargetDistance);

}  // namespace invd
