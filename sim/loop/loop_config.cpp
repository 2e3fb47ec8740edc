// loadLoopConfig and toYaml (config.h): the closed-loop settings YAML <-> LoopConfig.
#include <cstdio>

#include "sim/loop/config.h"
#include "sim/loop/yaml_reader.h"

namespace invd {
namespace {

std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

LoopConfig loadLoopConfig(const std::string& path) {
  const YAML::Node root = parseYamlFile(path);
  YamlReader r(root, path, "");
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
    YamlReader k(r.get("controller"), path, "controller");
    c.controller.lookahead_min = k.number("lookahead_min", c.controller.lookahead_min, 0.5, 50);
    c.controller.lookahead_time = k.number("lookahead_time", c.controller.lookahead_time, 0, 5);
    c.controller.speed_gain = k.number("speed_gain", c.controller.speed_gain, 0, 20);
    c.controller.position_gain = k.number("position_gain", c.controller.position_gain, 0, 20);
    c.controller.integral_gain = k.number("integral_gain", c.controller.integral_gain, 0, 20);
    k.finish();
  }
  if (r.has("limits")) {
    YamlReader k(r.get("limits"), path, "limits");
    c.limits.max_steer = k.number("max_steer", c.limits.max_steer, 0.05, 1.2);
    c.limits.max_steer_rate = k.number("max_steer_rate", c.limits.max_steer_rate, 0.05, 10);
    c.limits.max_accel = k.number("max_accel", c.limits.max_accel, 0.1, 10);
    c.limits.max_decel = k.number("max_decel", c.limits.max_decel, 0.1, 15);
    k.finish();
  }
  r.finish();
  return c;
}

std::string toYaml(const LoopConfig& c) {
  std::string y;
  auto key = [&y](const std::string& indent, const char* name, const std::string& value) {
    y += indent + name + ": " + value + "\n";
  };
  key("", "replan_period", exact(c.replan_period));
  key("", "timeout_factor", exact(c.timeout_factor));
  key("", "min_timeout", exact(c.min_timeout));
  key("", "on_collision", c.on_collision);
  key("", "route_deviation_time", exact(c.route_deviation_time));
  key("", "corridor_tolerance", exact(c.corridor_tolerance));
  key("", "blocked_time", exact(c.blocked_time));
  key("", "blocked_speed", exact(c.blocked_speed));
  key("", "fault_decel", exact(c.fault_decel));
  y += "controller:\n";
  key("  ", "lookahead_min", exact(c.controller.lookahead_min));
  key("  ", "lookahead_time", exact(c.controller.lookahead_time));
  key("  ", "speed_gain", exact(c.controller.speed_gain));
  key("  ", "position_gain", exact(c.controller.position_gain));
  key("  ", "integral_gain", exact(c.controller.integral_gain));
  y += "limits:\n";
  key("  ", "max_steer", exact(c.limits.max_steer));
  key("  ", "max_steer_rate", exact(c.limits.max_steer_rate));
  key("  ", "max_accel", exact(c.limits.max_accel));
  key("  ", "max_decel", exact(c.limits.max_decel));
  return y;
}

}  // namespace invd
