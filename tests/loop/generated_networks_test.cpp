// InvDrive on networks that are not in the repository: netgenerate grids, spiders and random
// networks made at test time, with routes chosen by the network's own shortest paths.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "planner/planner_factory.h"
#include "sim/loop/scenario_runner.h"
#include "sim/metrics/scenario_metrics.h"

namespace invd {
namespace {
namespace fs = std::filesystem;

// The longest shortest route among a sample of edge pairs.
std::pair<std::string, std::string> farApart(const RoadNetwork& net) {
  std::vector<std::string> ids;
  for (const auto& e : net.edges())
    if (e.isNormal() && e.carLaneCount() > 0 && e.length() > 30) ids.push_back(e.id);
  std::pair<std::string, std::string> best;
  size_t best_len = 0;
  for (size_t i = 0; i < ids.size(); i += std::max<size_t>(1, ids.size() / 12))
    for (size_t j = 0; j < ids.size(); j += std::max<size_t>(1, ids.size() / 12)) {
      const auto r = net.shortestRoute(ids[i], ids[j]);
      if (r.size() > best_len && r.size() <= 6) {
        best_len = r.size();
        best = {ids[i], ids[j]};
      }
    }
  return best;
}

fs::path workDir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("invd_gen_" + name);
  fs::create_directories(dir);
  return dir;
}

const std::string kNetgenerate = "netgenerate --seed 3 --no-turnarounds true ";

// Builds the network with `tool` (netgenerate / netconvert arguments), then drives on it.
void runOn(const std::string& name, const std::string& tool) {
  const fs::path dir = workDir(name);
  const fs::path net_path = dir / (name + ".net.xml");
  const std::string cmd = tool + " " + net_path.string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const RoadNetwork net = RoadNetwork::load(net_path.string());
  const auto [from, to] = farApart(net);
  ASSERT_FALSE(from.empty()) << "no route on " << name;
  const fs::path yaml = dir / "scenario.yaml";
  std::ofstream(yaml) << "name: gen-" << name << "\nmap: " << net_path.filename().string()
                      << "\nduration: 40\nego: {from: " << from << ", to: " << to
                      << ", depart_pos: 5, depart_speed: 5}\n"
                      << "traffic: {vehicles_per_hour: 600, initial_vehicles: 15}\n";
  ScenarioSpec spec = loadScenario(yaml.string());
  resolveAndCheck(spec, net);
  const ExtractedMap map = extractMap(net);
  EXPECT_FALSE(map.elements.empty());
  const LoopConfig loop;
  for (const std::string planner : {"sumo-expert", "idm"}) {
    auto p = makePlanner(planner);
    const ScenarioRun run = runScenario({spec, net, map, 0, loop, false}, *p);
    ASSERT_EQ(run.status, "ok") << name << " " << planner << ": " << run.error;
    const ScenarioMetrics m = computeMetrics(run.record);
    EXPECT_GT(m.progress_m, 20.0) << name << " " << planner;
    EXPECT_EQ(m.off_road, 0) << name << " " << planner;
  }
}

TEST(GeneratedNetworks, Grid) {
  runOn("grid", kNetgenerate + "--grid --grid.number 3 --grid.length 150 -L 2 -o");
}
TEST(GeneratedNetworks, Spider) {
  runOn("spider", kNetgenerate +
                      "--spider --spider.arm-number 5 --spider.circle-number 3 "
                      "--spider.space-radius 80 -o");
}
TEST(GeneratedNetworks, Random) {
  runOn("random", kNetgenerate + "--rand --rand.iterations 60 -o");
}

// An OpenStreetMap extract (written here: a residential cross and a primary road) imported
// with netconvert's OSM reader, as a user would import a real one.
TEST(GeneratedNetworks, OpenStreetMapImport) {
  const fs::path osm = workDir("osm") / "town.osm";
  std::ofstream out(osm);
  out << "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6'>\n";
  const double lat0 = 48.0, lon0 = 11.0, step = 0.0015;  // ~110-170 m between nodes
  int id = 1;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      out << "<node id='" << id++ << "' lat='" << lat0 + r * step << "' lon='" << lon0 + c * step
          << "' version='1'/>\n";
  auto way = [&out](int wid, std::vector<int> nodes, const char* highway) {
    out << "<way id='" << wid << "' version='1'>";
    for (int n : nodes) out << "<nd ref='" << n << "'/>";
    out << "<tag k='highway' v='" << highway << "'/></way>\n";
  };
  way(100, {1, 2, 3}, "residential");
  way(101, {4, 5, 6}, "primary");
  way(102, {7, 8, 9}, "residential");
  way(103, {1, 4, 7}, "residential");
  way(104, {2, 5, 8}, "secondary");
  way(105, {3, 6, 9}, "residential");
  out << "</osm>\n";
  out.close();
  runOn("osm", std::string(INVD_SOURCE_DIR) + "/maps/import_osm.sh " + osm.string());
}

}  // namespace
}  // namespace invd
