// A SUMO .net.xml read into plain structs: edges, lanes, connections, junctions, crossings.
// Lets scenarios be validated, routes be laid out and map elements be extracted without SUMO.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "sim/world/types.h"

namespace invd {

struct NetLane {
  std::string id;
  int index = 0;
  double width = 3.2;
  double speed = 13.89;
  double length = 0;
  bool allows_car = true;
  bool allows_pedestrian = false;
  Polyline shape;
};

struct NetEdge {
  std::string id;
  std::string function;                     // "" normal, "internal", "crossing", "walkingarea"
  std::string from, to;                     // junction ids (normal edges)
  std::vector<std::string> crossing_edges;  // crossings: the road edges they cross
  std::vector<NetLane> lanes;               // by index, 0 = rightmost
  bool isNormal() const { return function.empty(); }
  int carLaneCount() const;
  double length() const { return lanes.empty() ? 0.0 : lanes[0].length; }
};

struct NetConnection {
  std::string from, to;  // edge ids
  int from_lane = 0, to_lane = 0;
  std::string via;  // internal lane id, or ""
  std::string tl;   // traffic light id, or ""
  int link_index = -1;
  char dir = 's';  // s, t, l, r, L, R
};

struct NetJunction {
  std::string id, type;
  Polyline shape;
};

class RoadNetwork {
 public:
  // Throws std::runtime_error naming the file on unreadable or malformed XML.
  static RoadNetwork load(const std::string& path);

  const std::string& path() const { return path_; }
  const NetEdge* edge(const std::string& id) const;
  const NetLane* lane(const std::string& id) const;
  const std::vector<NetEdge>& edges() const { return edges_; }
  const std::vector<NetJunction>& junctions() const { return junctions_; }
  // Connections leaving an edge (normal or internal), in file order.
  const std::vector<NetConnection>& connectionsFrom(const std::string& edge_id) const;
  bool connected(const std::string& from_edge, const std::string& to_edge) const;
  // Shortest car route by length between two normal edges; empty if unreachable.
  std::vector<std::string> shortestRoute(const std::string& from, const std::string& to) const;
  // The edge whose from/to junctions are swapped, if any.
  const NetEdge* opposite(const NetEdge& e) const;

 private:
  std::string path_;
  std::vector<NetEdge> edges_;
  std::map<std::string, size_t> edge_index_;
  std::map<std::string, std::pair<size_t, size_t>> lane_index_;
  std::map<std::string, std::vector<NetConnection>> connections_;
  std::vector<NetJunction> junctions_;
  std::map<std::pair<std::string, std::string>, size_t> by_ends_;  // (from, to) junctions
};

Polyline parseShape(const std::string& text);
// Outline of a lane as a closed polygon (left border forward, right border back).
Polyline laneOutline(const NetLane& lane);

}  // namespace invd
