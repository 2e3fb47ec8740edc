#include "tools/network_generator.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

#include "sim/loop/config.h"
#include "sim/loop/yaml_reader.h"
#include "sim/traffic/network.h"
#include "sim/traffic/scenario.h"

namespace invd {
namespace fs = std::filesystem;

namespace {

// Uniform draws that are the same on every platform (std distributions are not).
struct Draw {
  std::mt19937_64 rng;
  explicit Draw(uint64_t seed) : rng(seed * 0x9E3779B97F4A7C15ull + 0x5EED) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * (double(rng() >> 11) * 0x1.0p-53);
  }
  int integer(int lo, int hi) { return std::min(hi, lo + int(uniform(0, 1) * (hi - lo + 1))); }
  bool chance(double p) { return uniform(0, 1) < p; }
};

struct NetworkRecipe {
  std::string args;  // netgenerate arguments
  bool sidewalks = false;
};

NetworkRecipe networkRecipe(const std::string& kind, int seed, Draw& d) {
  std::ostringstream a;
  a << "netgenerate --seed " << seed << " --no-turnarounds true";
  if (kind == "grid") {
    a << " --grid --grid.x-number " << d.integer(3, 5) << " --grid.y-number " << d.integer(2, 4)
      << " --grid.length " << int(d.uniform(90, 170));
  } else if (kind == "spider") {
    a << " --spider --spider.arm-number " << d.integer(4, 7) << " --spider.circle-number "
      << d.integer(2, 4) << " --spider.space-radius " << int(d.uniform(60, 120));
  } else {
    a << " --rand --rand.iterations " << d.integer(40, 100) << " --bidi-probability 1";
  }
  const int lanes = d.integer(1, 3);
  static const char* kJunctions[] = {"traffic_light", "priority", "right_before_left"};
  const char* junction = kJunctions[lanes > 1 ? d.integer(0, 1) : d.integer(0, 2)];
  a << " -L " << lanes << " --default.lanewidth " << std::round(d.uniform(3.0, 3.6) * 10) / 10
    << " -S " << int(d.uniform(11, 17)) << " -j " << junction;
  NetworkRecipe r;
  r.sidewalks = d.chance(0.5);
  if (r.sidewalks) a << " --sidewalks.guess --crossings.guess";
  r.args = a.str();
  return r;
}

double routeLength(const RoadNetwork& net, const std::vector<std::string>& route) {
  double len = 0;
  for (const auto& id : route) len += net.edge(id)->length();
  return len;
}

int firstCarLane(const NetEdge& e) {
  for (const auto& l : e.lanes)
    if (l.allows_car) return l.index;
  return -1;
}

// A route of 2-7 edges and 120-350 m (80 m where no longer one is found) whose first edge is long
// enough for scripted actors ahead.
std::vector<std::string> chooseRoute(const RoadNetwork& net, Draw& d) {
  std::vector<const NetEdge*> starts, ends;
  for (const auto& e : net.edges())
    if (e.isNormal() && e.carLaneCount() > 0) {
      ends.push_back(&e);
      if (e.length() >= 40) starts.push_back(&e);
    }
  if (starts.empty()) return {};
  for (int tries = 0; tries < 300; ++tries) {
    const NetEdge* from = starts[size_t(d.integer(0, int(starts.size()) - 1))];
    const NetEdge* to = ends[size_t(d.integer(0, int(ends.size()) - 1))];
    if (from == to) continue;
    const auto route = net.shortestRoute(from->id, to->id);
    if (route.size() < 2 || route.size() > 7) continue;
    const double len = routeLength(net, route);
    if (len >= (tries < 150 ? 120 : 80) && len <= 350) return route;
  }
  return {};
}

std::string yamlList(const std::vector<std::string>& ids) {
  std::string s = "[";
  for (size_t i = 0; i < ids.size(); ++i) s += (i ? ", " : "") + ids[i];
  return s + "]";
}

// The scenario text; `event` picks the scripted case ("" for none).
std::string scenarioYaml(const std::string& name, const std::string& net_file, int seed,
                         const RoadNetwork& net, const std::vector<std::string>& route,
                         bool sidewalks, const std::string& event, Draw& d) {
  const NetEdge& first = *net.edge(route[0]);
  const int lane = firstCarLane(first);
  double time = 15;  // a careful driver at half the limit, with time for junctions and a stop
  for (const auto& id : route) {
    const NetEdge& e = *net.edge(id);
    time += e.length() / (0.5 * e.lanes[size_t(std::max(0, firstCarLane(e)))].speed);
  }
  const double depart_pos = 5, depart_speed = event.empty() ? d.uniform(3, 8) : 8.0;
  std::ostringstream y;
  y << "# generated: invdrive generate (tools/network_generator.h), seed " << seed << "\n"
    << "name: " << name << "\nmap: ../nets/" << net_file
    << "\nduration: " << int(std::clamp(std::ceil(time), 20.0, 60.0)) << "\nseed: " << seed << "\n"
    << "ego:\n  route: " << yamlList(route) << "\n  depart_pos: " << depart_pos
    << "\n  depart_lane: " << lane << "\n  depart_speed: " << std::round(depart_speed) << "\n"
    << "traffic:\n  vehicles_per_hour: " << int(d.uniform(300, 1200))
    << "\n  initial_vehicles: " << d.integer(5, 30)
    << "\n  pedestrians_per_hour: " << (sidewalks ? int(d.uniform(200, 800)) : 0) << "\n";
  if (event == "brake") {
    y << "actors:\n  - {id: lead, type: car, route: " << yamlList(route)
      << ", depart_pos: " << int(depart_pos + d.uniform(25, 40)) << ", depart_lane: " << lane
      << ", depart_speed: 8, max_speed: " << int(d.uniform(9, 12)) << "}\n"
      << "events:\n  - {at: " << int(d.uniform(5, 12))
      << ", type: brake, target: lead, decel: " << std::round(d.uniform(4, 7) * 10) / 10
      << ", hold: " << d.integer(2, 4) << "}\n";
  } else if (event == "cut_in") {
    y << "actors:\n  - {id: cutter, type: car, route: " << yamlList(route)
      << ", depart_pos: " << int(depart_pos + d.uniform(12, 20)) << ", depart_lane: " << lane + 1
      << ", depart_speed: 8, max_speed: 9}\n"
      << "events:\n  - {at: " << int(d.uniform(3, 6)) << ", type: cut_in, target: cutter}\n";
  } else if (event == "pedestrian_crossing") {
    y << "events:\n  - {at: " << int(d.uniform(3, 10))
      << ", type: pedestrian_crossing, crossing: auto}\n";
  }
  y << "render: {sun_elevation: " << int(d.uniform(15, 80))
    << ", sun_azimuth: " << int(d.uniform(0, 360)) << "}\n";
  return y.str();
}

}  // namespace

GeneratorSpec loadGeneratorSpec(const std::string& path) {
  const YAML::Node root = parseYamlFile(path);
  YamlReader r(root, path, "");
  GeneratorSpec s;
  s.name = plainName(r);
  const YAML::Node kinds = r.get("kinds");
  if (!kinds || !kinds.IsSequence() || kinds.size() == 0)
    r.fail(kinds ? kinds : root, "kinds", "must be a list of grid, spider, random");
  for (const auto& k : kinds) {
    const std::string kind = k.as<std::string>();
    if (kind != "grid" && kind != "spider" && kind != "random")
      r.fail(k, "kinds", "unknown kind '" + kind + "' (expected grid, spider or random)");
    s.kinds.push_back(kind);
  }
  const YAML::Node seeds = r.get("seeds");
  if (!seeds || !seeds.IsSequence() || seeds.size() != 2)
    r.fail(seeds ? seeds : root, "seeds", "must be [first, last]");
  try {
    s.first_seed = seeds[0].as<int>();
    s.last_seed = seeds[1].as<int>();
  } catch (const YAML::Exception&) {
    r.fail(seeds, "seeds", "must be two integers");
  }
  if (s.first_seed < 0 || s.last_seed < s.first_seed)
    r.fail(seeds, "seeds", "must be 0 <= first <= last");
  r.finish();
  return s;
}

GeneratedScenario generateScenario(const std::string& kind, int seed, const std::string& dir) {
  Draw d{uint64_t(seed)};
  GeneratedScenario g;
  g.name = "gen-" + kind + "-" + std::to_string(seed);
  const fs::path net_path = fs::path(dir) / "nets" / (g.name + ".net.xml");
  const fs::path yaml_path = fs::path(dir) / "scenarios" / (g.name + ".yaml");
  g.scenario = yaml_path.string();
  fs::create_directories(net_path.parent_path());
  fs::create_directories(yaml_path.parent_path());
  const NetworkRecipe recipe = networkRecipe(kind, seed, d);
  if (!fs::exists(net_path)) {
    const fs::path tmp = net_path.string() + ".tmp.net.xml";
    const std::string cmd = recipe.args + " -o " + tmp.string() + " >/dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("netgenerate failed: " + cmd);
    // netgenerate's header comment holds the date and the output path: without it the same seed
    // gives the same bytes.
    std::string text;
    {
      std::ifstream in(tmp, std::ios::binary);
      text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const size_t start = text.find("<!-- generated on");
    const size_t end = start == std::string::npos ? start : text.find("-->", start);
    if (end != std::string::npos) text.erase(start, end + 3 - start);
    std::ofstream(net_path, std::ios::binary) << text;
    fs::remove(tmp);
  }
  const RoadNetwork net = RoadNetwork::load(net_path.string());
  const auto route = chooseRoute(net, d);
  if (route.empty()) throw std::runtime_error(g.name + ": no route of 80-350 m on the network");
  // The rare case: a braking lead, a cut-in (two lanes or more), a pedestrian on a crossing.
  const double u = d.uniform(0, 1);
  const NetEdge& first = *net.edge(route[0]);
  std::string event;
  if (u < 0.35)
    event = "brake";
  else if (u < 0.55 && first.carLaneCount() >= 2)
    event = "cut_in";
  else if (u < 0.75 && recipe.sidewalks)
    event = "pedestrian_crossing";
  for (const std::string& e : {event, std::string()}) {  // without the event if it does not fit
    Draw text_draw{uint64_t(seed) + 77};
    std::ofstream(yaml_path) << scenarioYaml(g.name, net_path.filename().string(), seed, net, route,
                                             recipe.sidewalks, e, text_draw);
    try {
      ScenarioSpec spec = loadScenario(yaml_path.string());
      resolveAndCheck(spec, net);
      g.event = e;
      return g;
    } catch (const std::exception& ex) {
      if (e.empty()) throw std::runtime_error(g.name + ": " + ex.what());
    }
  }
  return g;
}

std::vector<GeneratedScenario> generateSuite(const GeneratorSpec& spec, const std::string& dir) {
  std::vector<GeneratedScenario> out;
  const int n = spec.last_seed - spec.first_seed + 1;
  for (int seed = spec.first_seed; seed <= spec.last_seed; ++seed) {
    const std::string& kind = spec.kinds[size_t(seed) % spec.kinds.size()];
    try {
      out.push_back(generateScenario(kind, seed, dir));
    } catch (const std::exception& e) {
      spdlog::warn("generate: seed {} skipped: {}", seed, e.what());
    }
    if ((seed - spec.first_seed + 1) % 10 == 0)
      spdlog::info("generate {}: {}/{} seeds", spec.name, seed - spec.first_seed + 1, n);
  }
  std::ofstream(fs::path(dir) / "suite.yaml")
      << "# generated from " << spec.name << " (kinds and seeds " << spec.first_seed << "-"
      << spec.last_seed << "); each scenario runs at its own seed\nname: " << spec.name
      << "\nscenarios: [scenarios/*.yaml]\n";
  return out;
}

int cmdGenerate(const std::string& spec_path, const std::string& out) {
  GeneratorSpec spec;
  try {
    spec = loadGeneratorSpec(spec_path);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  const auto made = generateSuite(spec, out);
  int events = 0;
  for (const auto& g : made) events += !g.event.empty();
  spdlog::info("generate {}: {} scenarios ({} with a scripted case) -> {}/suite.yaml", spec.name,
               made.size(), events, out);
  return made.empty() ? 1 : 0;
}

}  // namespace invd
