#include "sim/loop/config.h"

#include <glob.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>
#include <set>

namespace invd {
namespace fs = std::filesystem;
namespace {

// Reads one YAML mapping, remembering which keys were used so unknown ones can be refused.
class Reader {
 public:
  Reader(const YAML::Node& node, std::string file, std::string prefix)
      : node_(node), file_(std::move(file)), prefix_(std::move(prefix)) {
    if (!node.IsMap()) fail(node, prefix_.empty() ? "(top level)" : prefix_, "must be a mapping");
    std::set<std::string> seen;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar())
        fail(kv.first, prefix_.empty() ? "(key)" : prefix_, "keys must be plain names");
      const std::string k = kv.first.Scalar();
      if (!seen.insert(k).second) fail(kv.first, key(k), "is given twice");
    }
  }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& what) const {
    const auto m = at.Mark();
    throw ConfigError(file_ + ":" + std::to_string(m.line + 1) + ":" +
                      std::to_string(m.column + 1) + ": " + key + ": " + what);
  }
  std::string key(const std::string& k) const { return prefix_.empty() ? k : prefix_ + "." + k; }
  bool has(const std::string& k) {
    used_.insert(k);
    return bool(node_[k]);
  }
  YAML::Node get(const std::string& k) {
    used_.insert(k);
    return node_[k];
  }
  template <typename T>
  T value(const std::string& k, const T& fallback, bool required = false) {
    const YAML::Node n = get(k);
    if (!n) {
      if (required) fail(node_, key(k), "is required");
      return fallback;
    }
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(n, key(k), "has the wrong type");
    }
  }
  double number(const std::string& k, double fallback, double lo, double hi,
                bool required = false) {
    const double v = value<double>(k, fallback, required);
    if (!(v >= lo && v <= hi))  // also refuses NaN
      fail(node_[k], key(k),
           "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
               std::to_string(v));
    return v;
  }
  void finish() const {
    for (const auto& kv : node_) {
      const std::string k = kv.first.Scalar();
      if (!used_.count(k)) fail(kv.first, key(k), "unknown key");
    }
  }
  const std::string& file() const { return file_; }

 private:
  YAML::Node node_;
  std::string file_, prefix_;
  std::set<std::string> used_;
};

YAML::Node parseFile(const std::string& path) {
  if (!fs::exists(path)) throw ConfigError(path + ": no such file");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": malformed YAML: " + e.msg);
  }
}

// A scenario's or suite's name: it names files and folders under --out, so it is one plain path
// component, [A-Za-z0-9][A-Za-z0-9._-]*.
std::string name(Reader& r) {
  const std::string n = r.value<std::string>("name", "", true);
  static const std::regex plain("[A-Za-z0-9][A-Za-z0-9._-]*");
  if (!std::regex_match(n, plain))
    r.fail(r.get("name"), "name", "'" + n + "' must match [A-Za-z0-9][A-Za-z0-9._-]*");
  return n;
}

RouteSpec readRoute(Reader& r, const std::string& owner) {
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
  const YAML::Node root = parseFile(path);
  Reader r(root, path, "");
  ScenarioSpec s;
  s.file = path;
  s.name = name(r);
  const std::string map = r.value<std::string>("map", "", true);
  s.map_path = (fs::path(path).parent_path() / map).lexically_normal().string();
  if (!fs::exists(s.map_path)) r.fail(r.get("map"), "map", "no such file: " + s.map_path);
  s.duration = r.number("duration", 0, 0.1, 3600, true);
  s.seed = r.value<int>("seed", 0);
  {
    if (!r.has("ego")) r.fail(root, "ego", "is required");
    Reader e(r.get("ego"), path, "ego");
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
    Reader t(r.get("traffic"), path, "traffic");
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
      Reader a(list[i], path, "actors[" + std::to_string(i) + "]");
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
      Reader e(list[i], path, "events[" + std::to_string(i) + "]");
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
    Reader e(r.get("render"), path, "render");
    s.render.sun_elevation = e.number("sun_elevation", 45, -10, 90);
    s.render.sun_azimuth = e.number("sun_azimuth", 135, -360, 360);
    s.render.fog = e.number("fog", 0, 0, 1);
    s.render.brightness = e.number("brightness", 1, 0, 2);
    e.finish();
  }
  r.finish();
  return s;
}

bool isSuiteFile(const std::string& path) {
  const YAML::Node root = parseFile(path);
  return root.IsMap() && root["scenarios"];
}

SuiteSpec loadSuite(const std::string& path) {
  const YAML::Node root = parseFile(path);
  Reader r(root, path, "");
  SuiteSpec s;
  s.file = path;
  s.name = name(r);
  const auto patterns = r.value<std::vector<std::string>>("scenarios", {}, true);
  s.seeds = r.value<std::vector<int>>("seeds", {});
  for (size_t i = 0; i < s.seeds.size(); ++i)
    if (std::count(s.seeds.begin(), s.seeds.begin() + long(i), s.seeds[i]))
      r.fail(r.get("seeds"), "seeds", "seed " + std::to_string(s.seeds[i]) + " is given twice");
  r.finish();
  const fs::path dir = fs::path(path).parent_path();
  for (const auto& pattern : patterns) {
    const std::string full = (dir / pattern).lexically_normal().string();
    glob_t g{};
    std::vector<std::string> found;
    if (glob(full.c_str(), 0, nullptr, &g) == 0)
      for (size_t i = 0; i < g.gl_pathc; ++i) found.push_back(g.gl_pathv[i]);
    globfree(&g);
    if (found.empty()) r.fail(r.get("scenarios"), "scenarios", "'" + pattern + "' matches no file");
    std::sort(found.begin(), found.end());
    for (auto& f : found)
      if (std::find(s.scenario_files.begin(), s.scenario_files.end(), f) == s.scenario_files.end())
        s.scenario_files.push_back(f);
  }
  return s;
}

namespace {

[[noreturn]] void failAt(const std::string& file, const YAML::Node& at, const std::string& key,
                         const std::string& what) {
  const auto m = at.Mark();
  throw ConfigError(file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) +
                    ": " + key + ": " + what);
}

// YAML -> JSON with yaml-cpp's own scalar typing (YAML 1.2 core schema: true/false, ints incl.
// 0x.., floats incl. .inf/.nan, ~ and null as null; quoted scalars stay strings). Refuses keys
// given twice and numbers that are not finite, naming file:line: key.
nlohmann::json yamlToJson(const YAML::Node& n, const std::string& file, const std::string& key) {
  const std::string here = key.empty() ? "(top level)" : key;
  if (n.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) failAt(file, kv.first, here, "keys must be plain names");
      const std::string k = kv.first.Scalar(), sub = key.empty() ? k : key + "." + k;
      if (j.contains(k)) failAt(file, kv.first, sub, "is given twice");
      j[k] = yamlToJson(kv.second, file, sub);
    }
    return j;
  }
  if (n.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (size_t i = 0; i < n.size(); ++i)
      j.push_back(yamlToJson(n[i], file, here + "[" + std::to_string(i) + "]"));
    return j;
  }
  if (!n.IsScalar()) return nullptr;  // ~, null, empty
  const std::string s = n.Scalar();
  if (n.Tag() == "!") return s;  // quoted
  if (s == "true" || s == "false") return s == "true";
  long long i = 0;
  if (YAML::convert<long long>::decode(n, i)) return i;
  double d = 0;
  if (YAML::convert<double>::decode(n, d)) {
    if (!std::isfinite(d)) failAt(file, n, here, "must be a finite number, got " + s);
    return d;
  }
  return s;
}

}  // namespace

nlohmann::json loadYamlAsJson(const std::string& path) {
  return yamlToJson(parseFile(path), path, "");
}

DaggerConfig loadDaggerConfig(const std::string& path) {
  const YAML::Node root = parseFile(path);
  Reader r(root, path, "");
  DaggerConfig c;
  c.file = path;
  const fs::path dir = fs::path(path).parent_path();
  auto file = [&](const std::string& key, bool required, bool directory) {
    const std::string v = r.value<std::string>(key, "", required);
    if (v.empty()) return v;
    const std::string p = (dir / v).lexically_normal().string();
    if (directory ? !fs::is_directory(p) : !fs::is_regular_file(p))
      r.fail(r.get(key), key, "no such " + std::string(directory ? "folder" : "file") + ": " + p);
    return p;
  };
  c.model_config = file("model_config", true, false);
  c.initial_weights = file("initial_weights", true, false);
  c.expert_data = file("expert_data", false, true);
  c.validation_data = file("validation_data", false, true);
  c.collect_suite = file("collect_suite", true, false);
  c.eval_suite = file("eval_suite", true, false);
  c.teacher = r.value<std::string>("teacher", c.teacher);
  c.beta = r.number("beta", c.beta, 0, 1);
  c.beta_decay = r.number("beta_decay", c.beta_decay, 0, 1);
  c.perturb = r.number("perturb", c.perturb, 0, 1);
  c.steps = int(r.number("steps", c.steps, 1, 1e7));
  c.batch = int(r.number("batch", c.batch, 1, 256));
  c.lr = r.number("lr", c.lr, 1e-7, 1);
  c.warmup = int(r.number("warmup", c.warmup, 0, 1e6));
  c.workers = int(r.number("workers", c.workers, 1, 64));
  c.threads = int(r.number("threads", c.threads, 1, 64));
  r.finish();
  return c;
}

LoopConfig loadLoopConfig(const std::string& path) {
  const YAML::Node root = parseFile(path);
  Reader r(root, path, "");
  LoopConfig c;
  c.replan_period = r.number("replan_period", c.replan_period, 0.1, 5.0);
  c.timeout_factor = r.number("timeout_factor", c.timeout_factor, 1, 1000);
  c.min_timeout = r.number("min_timeout", c.min_timeout, 1, 1e5);
  c.on_collision = r.value<std::string>("on_collision", c.on_collision);
  if (c.on_collision != "end" && c.on_collision != "continue")
    r.fail(r.get("on_collision"), "on_collision", "must be end or continue");
  c.route_deviation_time = r.number("route_deviation_time", c.route_deviation_time, 0.1, 3600);
  c.corridor_tolerance = r.number("corridor_tolerance", c.corridor_tolerance, 0, 10);
  c.blocked_time = r.number("blocked_time", c.blocked_time, 1, 1e5);
  c.blocked_speed = r.number("blocked_speed", c.blocked_speed, 0, 5);
  c.fault_decel = r.number("fault_decel", c.fault_decel, 0.5, 10);
  if (r.has("controller")) {
    Reader k(r.get("controller"), path, "controller");
    c.controller.lookahead_min = k.number("lookahead_min", c.controller.lookahead_min, 0.5, 50);
    c.controller.lookahead_time = k.number("lookahead_time", c.controller.lookahead_time, 0, 5);
    c.controller.speed_gain = k.number("speed_gain", c.controller.speed_gain, 0, 20);
    c.controller.position_gain = k.number("position_gain", c.controller.position_gain, 0, 20);
    c.controller.integral_gain = k.number("integral_gain", c.controller.integral_gain, 0, 20);
    k.finish();
  }
  if (r.has("limits")) {
    Reader k(r.get("limits"), path, "limits");
    c.limits.max_steer = k.number("max_steer", c.limits.max_steer, 0.05, 1.2);
    c.limits.max_steer_rate = k.number("max_steer_rate", c.limits.max_steer_rate, 0.05, 10);
    c.limits.max_accel = k.number("max_accel", c.limits.max_accel, 0.1, 10);
    c.limits.max_decel = k.number("max_decel", c.limits.max_decel, 0.1, 15);
    k.finish();
  }
  r.finish();
  return c;
}

}  // namespace invd
