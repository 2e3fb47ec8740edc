// loadScenario (config.h): a scenario YAML -> ScenarioSpec.
#include <algorithm>
#include <filesystem>

#include "sim/loop/config.h"
#include "sim/loop/yaml_reader.h"

namespace invd {
namespace fs = std::filesystem;
namespace {

RouteSpec readRoute(YamlReader& r, const std::string& owner) {
  RouteSpec route;
  if (r.has("route")) {
    route.edges = r.value<std::vector<std::string>>("route", {});
    if (route.edges.empty()) r.fail(r.get("route"), r.key("route"), "must list edges");
  }
  route.from = r.value<std::string>("from", "");
  route.to = r.value<std::string>("to", "");
  if (!route.edges.empty() && !route.from.empty())
    r.fail(r.get("from"), r.key("from"), "give either route or from/to, not both");
  if (route.from.empty() != route.to.empty())
    r.fail(r.get(route.from.empty() ? "to" : "from"), r.key("from"), "needs both from and to");
  (void)owner;
  return route;
}

}  // namespace

ScenarioSpec loadScenario(const std::string& path) {
  const YAML::Node root = parseYamlFile(path);
  YamlReader r(root, path, "");
  ScenarioSpec s;
  s.file = path;
  s.name = plainName(r);
  const std::string map = r.value<std::string>("map", "", true);
  s.map_path = (fs::path(path).parent_path() / map).lexically_normal().string();
  if (!fs::exists(s.map_path)) r.fail(r.get("map"), "map", "no such file: " + s.map_path);
  s.duration = r.number("duration", 0, 0.1, 3600, true);
  s.seed = r.value<int>("seed", 0);
  {
    if (!r.has("ego")) r.fail(root, "ego", "is required");
    YamlReader e(r.get("ego"), path, "ego");
    s.ego.route = readRoute(e, "ego");
    if (s.ego.route.edges.empty() && s.ego.route.from.empty())
      e.fail(r.get("ego"), "ego.route", "is required (or from/to)");
    s.ego.depart_pos = e.number("depart_pos", 0, 0, 1e6);
    s.ego.depart_lane = e.value<int>("depart_lane", -1);
    s.ego.depart_speed = e.number("depart_speed", 0, 0, 70);
    s.ego.arrival_pos = e.number("arrival_pos", -1, -1, 1e6);
    e.finish();
  }
  if (r.has("traffic")) {
    YamlReader t(r.get("traffic"), path, "traffic");
    s.traffic.vehicles_per_hour = t.number("vehicles_per_hour", 0, 0, 20000);
    s.traffic.initial_vehicles = int(t.number("initial_vehicles", 0, 0, 2000));
    s.traffic.pedestrians_per_hour = t.number("pedestrians_per_hour", 0, 0, 20000);
    s.traffic.spawn_radius = t.number("spawn_radius", 300, 10, 1e5);
    t.finish();
  }
  if (r.has("actors")) {
    const YAML::Node list = r.get("actors");
    if (!list.IsSequence()) r.fail(list, "actors", "must be a list");
    for (size_t i = 0; i < list.size(); ++i) {
      YamlReader a(list[i], path, "actors[" + std::to_string(i) + "]");
      ActorSpec actor;
      actor.id = a.value<std::string>("id", "", true);
      if (actor.id == "ego") a.fail(list[i], a.key("id"), "'ego' is reserved");
      for (const auto& other : s.actors)
        if (other.id == actor.id) a.fail(list[i], a.key("id"), "duplicate id '" + actor.id + "'");
      actor.type = a.value<std::string>("type", "car");
      const std::vector<std::string> types{"car", "truck", "bus", "bicycle", "motorcycle"};
      if (std::find(types.begin(), types.end(), actor.type) == types.end())
        a.fail(a.get("type"), a.key("type"), "must be car, truck, bus, bicycle or motorcycle");
      actor.route = readRoute(a, actor.id);
      actor.depart_pos = a.number("depart_pos", 0, 0, 1e6);
      actor.depart_lane = a.value<int>("depart_lane", -1);
      actor.depart_speed = a.number("depart_speed", 0, 0, 70);
      actor.max_speed = a.number("max_speed", -1, -1, 70);
      a.finish();
      s.actors.push_back(actor);
    }
  }
  if (r.has("events")) {
    const YAML::Node list = r.get("events");
    if (!list.IsSequence()) r.fail(list, "events", "must be a list");
    for (size_t i = 0; i < list.size(); ++i) {
      YamlReader e(list[i], path, "events[" + std::to_string(i) + "]");
      EventSpec ev;
      ev.at = e.number("at", 0, 0, 3600, true);
      ev.type = e.value<std::string>("type", "", true);
      if (ev.type == "brake" || ev.type == "cut_in") {
        ev.target = e.value<std::string>("target", "", true);
        if (ev.type == "brake") {
          ev.decel = e.number("decel", 6.0, 0.5, 12.0);
          ev.hold = e.number("hold", -1, -1, 3600);
        }
      } else if (ev.type == "pedestrian_crossing") {
        ev.crossing = e.value<std::string>("crossing", "auto");
        ev.speed = e.number("speed", 1.4, 0.2, 4.0);
      } else {
        e.fail(e.get("type"), e.key("type"), "must be brake, cut_in or pedestrian_crossing");
      }
      e.finish();
      s.events.push_back(ev);
    }
  }
  if (r.has("render")) {
    YamlReader e(r.get("render"), path, "render");
    s.render.sun_elevation = e.number("sun_elevation", 45, -10, 90);
    s.render.sun_azimuth = e.number("sun_azimuth", 135, -360, 360);
    s.render.fog = e.number("fog", 0, 0, 1);
    s.render.brightness = e.number("brightness", 1, 0, 2);
    e.finish();
  }
  r.finish();
  return s;
}

}  // namespace invd
