#include "sim/loop/config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace invd {
namespace {
namespace fs = std::filesystem;

// Writes a scenario next to a copy-free reference to the committed arterial map.
std::string writeScenario(const std::string& name, const std::string& body) {
  const fs::path dir = fs::path(testing::TempDir()) / "invd_config_test";
  fs::create_directories(dir);
  const fs::path p = dir / (name + ".yaml");
  std::ofstream(p) << body;
  return p.string();
}

const std::string kMap = "map: " + std::string(INVD_SOURCE_DIR) + "/maps/arterial.net.xml\n";

std::string errorOf(const std::string& path) {
  try {
    loadScenario(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, LoadsAScenarioWithDefaults) {
  const auto p = writeScenario(
      "ok", "name: ok\n" + kMap + "duration: 12\nego: {route: [eb1, eb2], depart_pos: 5}\n");
  const ScenarioSpec s = loadScenario(p);
  EXPECT_EQ(s.name, "ok");
  EXPECT_DOUBLE_EQ(s.duration, 12);
  EXPECT_EQ(s.ego.route.edges.size(), 2u);
  EXPECT_DOUBLE_EQ(s.traffic.vehicles_per_hour, 0);
  EXPECT_DOUBLE_EQ(s.render.sun_elevation, 45);
}

TEST(Config, UnknownKeyNamesFileLineAndKey) {
  const auto p = writeScenario(
      "unknown", "name: u\n" + kMap + "duration: 12\nego:\n  route: [eb1]\n  speeed: 3\n");
  const std::string e = errorOf(p);
  EXPECT_NE(e.find("unknown.yaml:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("ego.speeed: unknown key"), std::string::npos) << e;
}

TEST(Config, MalformedYamlNegativeDurationMissingMap) {
  EXPECT_NE(errorOf(writeScenario("bad", "name: [unclosed\n")).find("malformed YAML"),
            std::string::npos);
  const std::string neg =
      errorOf(writeScenario("neg", "name: n\n" + kMap + "duration: -3\nego: {route: [eb1]}\n"));
  EXPECT_NE(neg.find("duration: must lie in"), std::string::npos) << neg;
  const std::string map = errorOf(writeScenario("nomap",
                                                "name: n\nmap: nowhere.net.xml\n"
                                                "duration: 3\nego: {route: [eb1]}\n"));
  EXPECT_NE(map.find("map: no such file"), std::string::npos) << map;
  const std::string type =
      errorOf(writeScenario("type", "name: n\n" + kMap + "duration: soon\nego: {route: [eb1]}\n"));
  EXPECT_NE(type.find("duration: has the wrong type"), std::string::npos) << type;
  const std::string ev = errorOf(writeScenario(
      "ev",
      "name: n\n" + kMap + "duration: 3\nego: {route: [eb1]}\nevents: [{at: 1, type: boom}]\n"));
  EXPECT_NE(ev.find("events[0].type"), std::string::npos) << ev;
}

TEST(Config, NumbersMustBeFiniteAndKeysGivenOnce) {
  for (const std::string bad : {".nan", ".inf", "-.inf", "1e300"}) {
    const std::string e = errorOf(
        writeScenario("num", "name: n\n" + kMap + "duration: " + bad + "\nego: {route: [eb1]}\n"));
    EXPECT_NE(e.find("num.yaml:3:"), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("duration: must lie in"), std::string::npos) << bad << ": " << e;
  }
  const std::string at =
      errorOf(writeScenario("at", "name: n\n" + kMap +
                                      "duration: 3\nego: {route: [eb1]}\nevents: [{at: .nan, type: "
                                      "pedestrian_crossing}]\n"));
  EXPECT_NE(at.find("events[0].at: must lie in"), std::string::npos) << at;
  const std::string twice = errorOf(writeScenario(
      "twice", "name: n\n" + kMap + "duration: 5\nego: {route: [eb1]}\nduration: 500000\n"));
  EXPECT_NE(twice.find("twice.yaml:5:"), std::string::npos) << twice;
  EXPECT_NE(twice.find("duration: is given twice"), std::string::npos) << twice;
  const std::string nested = errorOf(writeScenario(
      "nested", "name: n\n" + kMap + "duration: 5\nego: {route: [eb1], route: [eb2]}\n"));
  EXPECT_NE(nested.find("ego.route: is given twice"), std::string::npos) << nested;
}

TEST(Config, NamesArePlainPathComponents) {
  for (const std::string bad : {"../../escape", "a/b", ".hidden", "", "sp ace", "-dash"}) {
    const std::string e = errorOf(writeScenario(
        "named", "name: '" + bad + "'\n" + kMap + "duration: 3\nego: {route: [eb1]}\n"));
    EXPECT_NE(e.find("name: '" + bad + "' must match"), std::string::npos) << bad << ": " << e;
  }
  EXPECT_EQ(errorOf(writeScenario(
                "named", "name: ok.name_2-x\n" + kMap + "duration: 3\nego: {route: [eb1]}\n")),
            "");
  const fs::path dir = fs::path(testing::TempDir()) / "invd_config_test";
  std::ofstream(dir / "suite_bad.yaml") << "name: ../up\nscenarios: ['named.yaml']\n";
  EXPECT_THROW(loadSuite((dir / "suite_bad.yaml").string()), ConfigError);
  std::ofstream(dir / "suite_seeds.yaml")
      << "name: s\nscenarios: ['named.yaml']\nseeds: [1, 2, 1]\n";
  try {
    loadSuite((dir / "suite_seeds.yaml").string());
    FAIL() << "duplicate seeds accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("seed 1 is given twice"), std::string::npos) << e.what();
  }
}

TEST(Config, YamlAsJsonTypesScalarsTheYamlWay) {
  const fs::path p = fs::path(testing::TempDir()) / "invd_config_test/model.yaml";
  std::ofstream(p) << "a: 0x10\nb: ~\nc: null\nd: '12'\ne: 1.5\nf: true\ng: [1, two]\n";
  const auto j = loadYamlAsJson(p.string());
  EXPECT_EQ(j["a"], 16);
  EXPECT_TRUE(j["b"].is_null());
  EXPECT_TRUE(j["c"].is_null());
  EXPECT_EQ(j["d"], "12");
  EXPECT_EQ(j["e"], 1.5);
  EXPECT_EQ(j["f"], true);
  EXPECT_EQ(j["g"][1], "two");
  std::ofstream(p) << "embed_dim: 64\nloss:\n  map_cls: .nan\n";
  try {
    loadYamlAsJson(p.string());
    FAIL() << "NaN accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("model.yaml:3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("loss.map_cls: must be a finite number"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(p) << "embed_dim: 64\nembed_dim: 32\n";
  EXPECT_THROW(loadYamlAsJson(p.string()), ConfigError);
}

TEST(Config, SuitesExpandGlobsInOrder) {
  const std::string suite = std::string(INVD_SOURCE_DIR) + "/scenarios/suites/smoke.yaml";
  const SuiteSpec s = loadSuite(suite);
  EXPECT_EQ(s.name, "smoke");
  EXPECT_EQ(s.scenario_files.size(), 3u);
  EXPECT_TRUE(std::is_sorted(s.scenario_files.begin(), s.scenario_files.end()));
  EXPECT_TRUE(isSuiteFile(suite));
  EXPECT_FALSE(isSuiteFile(s.scenario_files[0]));
}

// A scenario that two entries list is refused with both lines, unless the suite allows it (and
// then it runs once).
TEST(Config, ASuiteListingAScenarioTwiceIsRefused) {
  const fs::path dir = fs::path(testing::TempDir()) / "invd_suite_twice";
  fs::create_directories(dir);
  const std::string smoke = std::string(INVD_SOURCE_DIR) + "/scenarios/smoke";
  const std::string entries =
      "scenarios:\n  - " + smoke + "/*.yaml\n  - " + smoke + "/smoke-arterial-straight.yaml\n";
  std::ofstream(dir / "twice.yaml") << "name: twice\n" << entries;
  try {
    loadSuite((dir / "twice.yaml").string());
    FAIL() << "a scenario listed twice was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("twice.yaml:4"), std::string::npos) << what;
    EXPECT_NE(what.find("smoke-arterial-straight.yaml is listed twice"), std::string::npos) << what;
    EXPECT_NE(what.find("(line 3)"), std::string::npos) << what;
    EXPECT_NE(what.find("(line 4)"), std::string::npos) << what;
  }
  std::ofstream(dir / "allowed.yaml") << "name: allowed\nallow_duplicates: true\n" << entries;
  EXPECT_EQ(loadSuite((dir / "allowed.yaml").string()).scenario_files.size(), 3u);
}

TEST(Config, ALoopConfigReadsBackFromItsYamlExactly) {
  LoopConfig c;
  c.replan_period = 0.7;
  c.on_collision = "continue";
  c.corridor_tolerance = 1.0 / 3.0;  // not a short decimal: the digits must survive
  c.controller.speed_gain = 2.25;
  c.limits.max_decel = 6.5;
  const std::string file = writeScenario("loop_round_trip", toYaml(c));
  const LoopConfig back = loadLoopConfig(file);
  EXPECT_EQ(back.replan_period, c.replan_period);
  EXPECT_EQ(back.on_collision, "continue");
  EXPECT_EQ(back.corridor_tolerance, c.corridor_tolerance);
  EXPECT_EQ(back.controller.speed_gain, 2.25);
  EXPECT_EQ(back.limits.max_decel, 6.5);
  EXPECT_EQ(toYaml(back), toYaml(c));
  EXPECT_NE(toYaml(LoopConfig{}), toYaml(c));
}

// A committed DAgger recipe copied into a scratch tree that holds, at the same relative places,
// a stand-in for every file and folder it names: the weights and datasets it starts from are
// made by tools/train-gt and are not in a fresh clone.
std::string recipeInScratchTree(const std::string& name) {
  const fs::path root = fs::path(testing::TempDir()) / "invd_dagger_recipes";
  const fs::path copy = root / "planner/configs" / name;
  fs::create_directories(copy.parent_path());
  fs::copy_file(std::string(INVD_SOURCE_DIR) + "/planner/configs/" + name, copy,
                fs::copy_options::overwrite_existing);
  std::ifstream in(copy);
  for (std::string line; std::getline(in, line);) {
    const auto colon = line.find(": ");
    if (line.empty() || line[0] == '#' || colon == std::string::npos) continue;
    const std::string key = line.substr(0, colon), value = line.substr(colon + 2);
    const fs::path target = (copy.parent_path() / value).lexically_normal();
    if (key == "expert_data" || key == "validation_data") {
      fs::create_directories(target);
    } else if (key == "model_config" || key == "initial_weights" || key == "collect_suite" ||
               key == "eval_suite") {
      fs::create_directories(target.parent_path());
      std::ofstream(target, std::ios::app).flush();
    }
  }
  return copy.string();
}

TEST(Config, DaggerRecipesSayHowOftenTheRareCasesRepeat) {
  const DaggerConfig plain = loadDaggerConfig(recipeInScratchTree("dagger-gt.yaml"));
  EXPECT_EQ(plain.oversample_turns, 1);
  EXPECT_EQ(plain.oversample_braking, 1);
  const DaggerConfig rare = loadDaggerConfig(recipeInScratchTree("dagger-gt-oversampled.yaml"));
  EXPECT_EQ(rare.oversample_turns, 3);
  EXPECT_EQ(rare.oversample_braking, 4);
  EXPECT_EQ(rare.oversample_stopping, 1);
  const DaggerConfig stops =
      loadDaggerConfig(recipeInScratchTree("dagger-gt-route-frame-stops.yaml"));
  EXPECT_EQ(stops.oversample_stopping, 4);
  EXPECT_EQ(rare.steps, plain.steps);  // otherwise the same recipe
  EXPECT_EQ(rare.lr, plain.lr);
  EXPECT_FALSE(plain.bev_cache);
  const DaggerConfig camera = loadDaggerConfig(recipeInScratchTree("dagger-camera.yaml"));
  EXPECT_TRUE(camera.bev_cache);
  EXPECT_EQ(camera.oversample_stopping, 4);
}

TEST(Config, EveryCommittedScenarioLoads) {
  for (const auto& suite : {"default", "train", "eval"}) {
    const SuiteSpec s =
        loadSuite(std::string(INVD_SOURCE_DIR) + "/scenarios/suites/" + suite + ".yaml");
    for (const auto& f : s.scenario_files) EXPECT_NO_THROW(loadScenario(f)) << f;
  }
}

}  // namespace
}  // namespace invd
