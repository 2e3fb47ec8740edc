// Generated scenarios: deterministic per seed, loadable as a run would load them, bad specs
// refused with the key, and the training and closed-eval generator seeds disjoint.
#include "tools/network_generator.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "sim/loop/config.h"
#include "sim/traffic/network.h"
#include "sim/traffic/scenario.h"

namespace invd {
namespace {
namespace fs = std::filesystem;

const std::string kSource = INVD_SOURCE_DIR;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

TEST(NetworkGenerator, ASeedGivesTheSameScenarioAndItLoads) {
  const fs::path a = fs::path(testing::TempDir()) / "invd_gen_a";
  const fs::path b = fs::path(testing::TempDir()) / "invd_gen_b";
  fs::remove_all(a);
  fs::remove_all(b);
  for (const std::string kind : {"grid", "spider", "random"}) {
    const GeneratedScenario ga = generateScenario(kind, 17, a.string());
    const GeneratedScenario gb = generateScenario(kind, 17, b.string());
    EXPECT_EQ(ga.name, "gen-" + kind + "-17");
    EXPECT_EQ(slurp(ga.scenario), slurp(gb.scenario)) << kind;
    EXPECT_EQ(slurp(a / "nets" / (ga.name + ".net.xml")),
              slurp(b / "nets" / (gb.name + ".net.xml")));
    ScenarioSpec spec = loadScenario(ga.scenario);
    const RoadNetwork net = RoadNetwork::load(spec.map_path);
    EXPECT_NO_THROW(resolveAndCheck(spec, net)) << ga.scenario;
    EXPECT_GE(spec.ego.route.edges.size(), 2u);
  }
  // Another seed, another network.
  const GeneratedScenario other = generateScenario("grid", 18, a.string());
  EXPECT_NE(slurp(a / "nets/gen-grid-17.net.xml"), slurp(a / "nets" / (other.name + ".net.xml")));
}

TEST(NetworkGenerator, BadSpecsNameTheKey) {
  const fs::path dir = fs::path(testing::TempDir()) / "invd_gen_spec";
  fs::create_directories(dir);
  auto refused = [&](const std::string& text, const std::string& key) {
    std::ofstream(dir / "bad.yaml") << text;
    try {
      loadGeneratorSpec((dir / "bad.yaml").string());
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  refused("name: x\nkinds: [grid, maze]\nseeds: [0, 3]\n", "kinds");
  refused("name: x\nkinds: [grid]\nseeds: [5, 3]\n", "seeds");
  refused("name: x\nkinds: [grid]\nseeds: [1, 3]\nlanes: 2\n", "lanes");
}

TEST(NetworkGenerator, TrainingAndClosedEvalSeedsAreDisjoint) {
  const GeneratorSpec train = loadGeneratorSpec(kSource + "/scenarios/generated/train.yaml");
  const GeneratorSpec eval = loadGeneratorSpec(kSource + "/scenarios/generated/closed-eval.yaml");
  EXPECT_TRUE(train.last_seed < eval.first_seed || eval.last_seed < train.first_seed);
  // The camera perception's evaluation networks are neither trained on nor closed-eval's.
  const GeneratorSpec perception =
      loadGeneratorSpec(kSource + "/scenarios/generated/perception-eval.yaml");
  for (const GeneratorSpec* other : {&train, &eval})
    EXPECT_TRUE(perception.last_seed < other->first_seed ||
                other->last_seed < perception.first_seed);
  // Every committed generated scenario comes from the closed-eval range, and closed-eval runs them.
  int committed = 0;
  for (const auto& f : fs::directory_iterator(kSource + "/scenarios/generated_eval/scenarios")) {
    const std::string stem = f.path().stem().string();  // gen-KIND-SEED
    ASSERT_EQ(stem.rfind("gen-", 0), 0u) << stem;
    const int seed = std::stoi(stem.substr(stem.rfind('-') + 1));
    EXPECT_GE(seed, eval.first_seed) << stem;
    EXPECT_LE(seed, eval.last_seed) << stem;
    ++committed;
  }
  EXPECT_GT(committed, 0);
  const SuiteSpec closed = loadSuite(kSource + "/scenarios/suites/closed-eval.yaml");
  int in_suite = 0;
  for (const auto& s : closed.scenario_files)
    in_suite += s.find("generated_eval") != std::string::npos;
  EXPECT_EQ(in_suite, committed);
}

}  // namespace
}  // namespace invd
