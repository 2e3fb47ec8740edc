#include "sim/traffic/scenario.h"

#include <stdexcept>

namespace invd {
namespace {

[[noreturn]] void fail(const ScenarioSpec& s, const std::string& key, const std::string& what) {
  throw std::runtime_error(s.file + ": " + key + ": " + what);
}

void resolveRoute(const ScenarioSpec& s, const std::string& key, RouteSpec& r,
                  const RoadNetwork& net) {
  if (r.edges.empty()) {
    for (const auto* id : {&r.from, &r.to})
      if (!net.edge(*id)) fail(s, key, "edge '" + *id + "' is not in " + net.path());
    r.edges = net.shortestRoute(r.from, r.to);
    if (r.edges.empty()) fail(s, key, "no route from '" + r.from + "' to '" + r.to + "'");
    return;
  }
  for (size_t i = 0; i < r.edges.size(); ++i) {
    const NetEdge* e = net.edge(r.edges[i]);
    if (!e) fail(s, key, "edge '" + r.edges[i] + "' is not in " + net.path());
    if (!e->isNormal() || e->carLaneCount() == 0)
      fail(s, key, "edge '" + r.edges[i] + "' is not a road cars may use");
    if (i > 0 && !net.connected(r.edges[i - 1], r.edges[i]))
      fail(s, key, "no connection from '" + r.edges[i - 1] + "' to '" + r.edges[i] + "'");
  }
}

// Checks the departure and resolves depart_lane -1 to the rightmost lane that allows cars.
void checkDeparture(const ScenarioSpec& s, const std::string& key, const RouteSpec& r, double pos,
                    int& lane, const RoadNetwork& net) {
  const NetEdge* e = net.edge(r.edges.front());
  if (!(pos >= 0 && pos <= e->length()))
    fail(s, key + ".depart_pos",
         "must lie in [0, " + std::to_string(e->length()) + "] on '" + e->id + "'");
  std::string car_lanes;
  for (const NetLane& l : e->lanes)
    if (l.allows_car) {
      if (lane == -1) lane = l.index;
      car_lanes += (car_lanes.empty() ? "" : ", ") + std::to_string(l.index);
    }
  if (lane < 0 || lane >= int(e->lanes.size()) || !e->lanes[size_t(lane)].allows_car)
    fail(s, key + ".depart_lane",
         "lane " + std::to_string(lane) + " of edge '" + e->id +
             "' does not allow passenger cars; lanes that do: " +
             (car_lanes.empty() ? "none" : car_lanes));
}

}  // namespace

void resolveAndCheck(ScenarioSpec& s, const RoadNetwork& net) {
  resolveRoute(s, "ego.route", s.ego.route, net);
  checkDeparture(s, "ego", s.ego.route, s.ego.depart_pos, s.ego.depart_lane, net);
  const double last_length = net.edge(s.ego.route.edges.back())->length();
  if (s.ego.arrival_pos > last_length)
    fail(s, "ego.arrival_pos",
         "must not exceed the last edge's length " + std::to_string(last_length));
  if (s.ego.route.edges.size() == 1 && s.ego.arrival_pos >= 0 &&
      s.ego.arrival_pos <= s.ego.depart_pos)
    fail(s, "ego.arrival_pos", "must lie beyond depart_pos on a one-edge route");
  for (size_t i = 0; i < s.actors.size(); ++i) {
    auto& a = s.actors[i];
    const std::string key = "actors[" + std::to_string(i) + "]";
    if (a.route.edges.empty() && a.route.from.empty()) a.route = s.ego.route;
    resolveRoute(s, key + ".route", a.route, net);
    checkDeparture(s, key, a.route, a.depart_pos, a.depart_lane, net);
  }
  for (size_t i = 0; i < s.events.size(); ++i) {
    const auto& ev = s.events[i];
    const std::string key = "events[" + std::to_string(i) + "]";
    if (ev.at < 0 || ev.at > s.duration) fail(s, key + ".at", "must lie in [0, duration]");
    if (ev.type == "brake" || ev.type == "cut_in") {
      bool known = ev.type == "brake" && ev.target == "lead";
      for (const auto& a : s.actors) known |= a.id == ev.target;
      if (!known) fail(s, key + ".target", "no actor '" + ev.target + "'");
    } else if (ev.type == "pedestrian_crossing") {
      if (ev.crossing == "auto") {
        bool on_route = false;
        for (const auto& e : net.edges())
          for (const auto& crossed : e.crossing_edges)
            for (const auto& r : s.ego.route.edges)
              on_route |= e.function == "crossing" && crossed == r;
        if (!on_route)
          fail(s, key + ".crossing",
               "auto: no pedestrian crossing crosses an edge of the ego route");
      } else {
        const NetEdge* c = net.edge(ev.crossing);
        if (!c || c->function != "crossing")
          fail(s, key + ".crossing", "'" + ev.crossing + "' is not a crossing of " + net.path());
      }
    }
  }
}

}  // namespace invd
