#include "sim/traffic/network.h"

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <queue>
#include <sstream>
#include <stdexcept>

#include "sim/world/polyline.h"

namespace invd {
namespace pt = boost::property_tree;

int NetEdge::carLaneCount() const {
  int n = 0;
  for (const auto& l : lanes) n += l.allows_car;
  return n;
}

Polyline parseShape(const std::string& text) {
  Polyline out;
  std::istringstream in(text);
  std::string pair;
  while (in >> pair) {
    const auto comma = pair.find(',');
    if (comma == std::string::npos) continue;
    out.emplace_back(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
  }
  return out;
}

Polyline laneOutline(const NetLane& lane) {
  Polyline left = offset(lane.shape, 0.5 * lane.width);
  const Polyline right = offset(lane.shape, -0.5 * lane.width);
  left.insert(left.end(), right.rbegin(), right.rend());
  return left;
}

static std::vector<std::string> splitWords(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

static bool hasWord(const std::vector<std::string>& words, const std::string& w) {
  for (const auto& x : words)
    if (x == w) return true;
  return false;
}

// SUMO permissions: `allow` lists classes; otherwise everything not in `disallow`.
static bool permits(const pt::ptree& attrs, const std::string& vclass) {
  if (auto allow = attrs.get_optional<std::string>("allow")) {
    const auto w = splitWords(*allow);
    return hasWord(w, vclass) || hasWord(w, "all");
  }
  if (auto disallow = attrs.get_optional<std::string>("disallow")) {
    const auto w = splitWords(*disallow);
    return !hasWord(w, vclass) && !hasWord(w, "all");
  }
  return true;
}

RoadNetwork RoadNetwork::load(const std::string& path) {
  pt::ptree tree;
  try {
    pt::read_xml(path, tree);
  } catch (const pt::xml_parser_error& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.line()) + ": " + e.message());
  }
  auto net = tree.get_child_optional("net");
  if (!net) throw std::runtime_error(path + ": not a SUMO network (no <net> element)");
  RoadNetwork rn;
  rn.path_ = path;
  for (const auto& [tag, node] : *net) {
    if (tag == "<xmlattr>") continue;
    const pt::ptree empty;
    const auto& a = node.get_child("<xmlattr>", empty);
    if (tag == "edge") {
      NetEdge e;
      e.id = a.get<std::string>("id");
      e.function = a.get<std::string>("function", "");
      e.from = a.get<std::string>("from", "");
      e.to = a.get<std::string>("to", "");
      e.crossing_edges = splitWords(a.get<std::string>("crossingEdges", ""));
      for (const auto& [ltag, lnode] : node) {
        if (ltag != "lane") continue;
        const auto& la = lnode.get_child("<xmlattr>");
        NetLane l;
        l.id = la.get<std::string>("id");
        l.index = la.get<int>("index", int(e.lanes.size()));
        l.width = la.get<double>("width", 3.2);
        l.speed = la.get<double>("speed", 13.89);
        l.length = la.get<double>("length", 0.0);
        l.allows_car = permits(la, "passenger");
        l.allows_pedestrian = permits(la, "pedestrian");
        l.shape = parseShape(la.get<std::string>("shape", ""));
        e.lanes.push_back(std::move(l));
      }
      rn.edge_index_[e.id] = rn.edges_.size();
      if (e.isNormal() && e.carLaneCount() > 0) rn.by_ends_[{e.from, e.to}] = rn.edges_.size();
      for (size_t i = 0; i < e.lanes.size(); ++i)
        rn.lane_index_[e.lanes[i].id] = {rn.edges_.size(), i};
      rn.edges_.push_back(std::move(e));
    } else if (tag == "connection") {
      NetConnection c;
      c.from = a.get<std::string>("from");
      c.to = a.get<std::string>("to");
      c.from_lane = a.get<int>("fromLane", 0);
      c.to_lane = a.get<int>("toLane", 0);
      c.via = a.get<std::string>("via", "");
      c.tl = a.get<std::string>("tl", "");
      c.link_index = a.get<int>("linkIndex", -1);
      c.dir = a.get<std::string>("dir", "s")[0];
      rn.connections_[c.from].push_back(c);
    } else if (tag == "junction") {
      NetJunction j;
      j.id = a.get<std::string>("id");
      j.type = a.get<std::string>("type", "");
      j.shape = parseShape(a.get<std::string>("shape", ""));
      rn.junctions_.push_back(std::move(j));
    }
  }
  if (rn.edges_.empty()) throw std::runtime_error(path + ": the network has no edges");
  return rn;
}

const NetEdge* RoadNetwork::edge(const std::string& id) const {
  auto it = edge_index_.find(id);
  return it == edge_index_.end() ? nullptr : &edges_[it->second];
}

const NetLane* RoadNetwork::lane(const std::string& id) const {
  auto it = lane_index_.find(id);
  return it == lane_index_.end() ? nullptr : &edges_[it->second.first].lanes[it->second.second];
}

const std::vector<NetConnection>& RoadNetwork::connectionsFrom(const std::string& edge_id) const {
  static const std::vector<NetConnection> none;
  auto it = connections_.find(edge_id);
  return it == connections_.end() ? none : it->second;
}

bool RoadNetwork::connected(const std::string& from_edge, const std::string& to_edge) const {
  const NetEdge* f = edge(from_edge);
  for (const auto& c : connectionsFrom(from_edge))
    if (c.to == to_edge && f && c.from_lane < int(f->lanes.size()) &&
        f->lanes[c.from_lane].allows_car)
      return true;
  return false;
}

std::vector<std::string> RoadNetwork::shortestRoute(const std::string& from,
                                                    const std::string& to) const {
  if (!edge(from) || !edge(to)) return {};
  std::map<std::string, double> dist{{from, 0.0}};
  std::map<std::string, std::string> prev;
  using Item = std::pair<double, std::string>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  queue.push({0.0, from});
  while (!queue.empty()) {
    auto [d, id] = queue.top();
    queue.pop();
    if (d > dist[id]) continue;
    if (id == to) break;
    for (const auto& c : connectionsFrom(id)) {
      if (!connected(id, c.to)) continue;
      const double nd = d + edge(c.to)->length();
      auto it = dist.find(c.to);
      if (it == dist.end() || nd < it->second) {
        dist[c.to] = nd;
        prev[c.to] = id;
        queue.push({nd, c.to});
      }
    }
  }
  if (!dist.count(to)) return {};
  std::vector<std::string> route{to};
  while (route.back() != from) route.push_back(prev.at(route.back()));
  return {route.rbegin(), route.rend()};
}

const NetEdge* RoadNetwork::opposite(const NetEdge& e) const {
  if (!e.isNormal()) return nullptr;
  auto it = by_ends_.find({e.to, e.from});
  return it == by_ends_.end() ? nullptr : &edges_[it->second];
}

}  // namespace invd
