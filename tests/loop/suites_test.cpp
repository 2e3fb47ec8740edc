// The committed suites: the closed-loop evaluation suite shares no (scenario, seed) with any
// other suite, and its held-out networks carry no scenario of a training suite.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "sim/loop/config.h"

namespace invd {
namespace {
namespace fs = std::filesystem;

const fs::path kSuites = fs::path(INVD_SOURCE_DIR) / "scenarios/suites";

std::set<std::pair<std::string, int>> pairsOf(const SuiteSpec& suite) {
  std::set<std::pair<std::string, int>> out;
  for (const auto& f : suite.scenario_files) {
    const ScenarioSpec s = loadScenario(f);
    for (int seed : suite.seeds.empty() ? std::vector<int>{s.seed} : suite.seeds)
      out.insert({s.name, seed});
  }
  return out;
}

TEST(Suites, ClosedEvalIsUnseenByEveryOtherSuite) {
  const SuiteSpec eval = loadSuite((kSuites / "closed-eval.yaml").string());
  const auto held_out = pairsOf(eval);
  EXPECT_GE(held_out.size(), 150u);  // enough pairs for a paired interval
  int others = 0;
  for (const auto& entry : fs::directory_iterator(kSuites)) {
    if (entry.path().filename() == "closed-eval.yaml") continue;
    ++others;
    const SuiteSpec other = loadSuite(entry.path().string());
    for (const auto& pair : pairsOf(other))
      EXPECT_EQ(held_out.count(pair), 0u)
          << pair.first << " seed " << pair.second << " is also in " << entry.path();
  }
  EXPECT_GE(others, 3);
}

TEST(Suites, HeldOutNetworksCarryNoTrainingScenario) {
  std::set<std::string> train_maps;
  for (const auto& f : loadSuite((kSuites / "train.yaml").string()).scenario_files)
    train_maps.insert(loadScenario(f).map_path);
  int held_out = 0;
  for (const auto& f : loadSuite((kSuites / "closed-eval.yaml").string()).scenario_files) {
    if (f.find("/eval_only/") == std::string::npos) continue;
    ++held_out;
    EXPECT_EQ(train_maps.count(loadScenario(f).map_path), 0u) << f;
  }
  EXPECT_GE(held_out, 5);
}

}  // namespace
}  // namespace invd
