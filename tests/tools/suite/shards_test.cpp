// Shards: the slices of a suite cover every (scenario, seed) once and are balanced by expected
// duration; merge refuses missing, duplicated and foreign shards.
#include "tools/suite/shards.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "sim/loop/config.h"

namespace invd {
namespace {
namespace fs = std::filesystem;

// The closed-eval suite's jobs with their scenario durations.
std::vector<SuiteJob> closedEvalJobs() {
  const SuiteSpec suite =
      loadSuite(std::string(INVD_SOURCE_DIR) + "/scenarios/suites/closed-eval.yaml");
  std::vector<SuiteJob> jobs;
  for (const auto& f : suite.scenario_files) {
    const ScenarioSpec s = loadScenario(f);
    for (int seed : suite.seeds) jobs.push_back({f, s.name, seed, s.duration});
  }
  return jobs;
}

TEST(Shards, EveryRunInExactlyOneBalancedSlice) {
  const auto jobs = closedEvalJobs();
  ASSERT_GT(jobs.size(), 100u);
  const double longest =
      std::max_element(jobs.begin(), jobs.end(), [](const SuiteJob& a, const SuiteJob& b) {
        return a.duration < b.duration;
      })->duration;
  for (int n : {1, 2, 3, 7}) {
    SCOPED_TRACE("N = " + std::to_string(n));
    std::vector<int> seen(jobs.size(), 0);
    std::vector<double> load;
    for (int i = 0; i < n; ++i) {
      const auto mine = shardJobs(jobs, {i, n});
      EXPECT_TRUE(std::is_sorted(mine.begin(), mine.end()));  // suite order within a slice
      EXPECT_EQ(mine, shardJobs(jobs, {i, n}));               // deterministic
      double sum = 0;
      for (size_t j : mine) {
        ++seen[j];
        sum += jobs[j].duration;
      }
      load.push_back(sum);
    }
    for (int count : seen) EXPECT_EQ(count, 1);
    const auto [lo, hi] = std::minmax_element(load.begin(), load.end());
    EXPECT_LE(*hi - *lo, longest + 1e-9);
  }
}

TEST(Shards, ParseRefusesBadSpecs) {
  EXPECT_EQ(parseShard("2/7").index, 2);
  EXPECT_EQ(parseShard("2/7").count, 7);
  for (const char* bad : {"7/7", "-1/3", "1/0", "a/b", "1", "1/2/3", ""})
    EXPECT_THROW(parseShard(bad), ConfigError) << bad;
}

// A shard folder written by hand: shard.json for the whole suite, results.json with `runs`.
void writeShard(const fs::path& dir, const std::vector<SuiteJob>& all, const ShardSpec& s,
                const std::vector<size_t>& runs, const std::string& weights_sha) {
  fs::create_directories(dir);
  const nlohmann::json prov{{"planner", "invdriver"},
                            {"weights_sha256", weights_sha},
                            {"loop_config_sha256", nullptr},
                            {"version", "v1"}};
  std::ofstream(dir / "shard.json") << shardManifest("tiny", s, all, prov).dump();
  nlohmann::json scenarios = nlohmann::json::array();
  for (size_t i : runs)
    scenarios.push_back({{"name", all[i].name}, {"seed", all[i].seed}, {"status", "ok"}});
  std::ofstream(dir / "results.json") << nlohmann::json{
      {"suite", "tiny"},
      {"planner", "invdriver"},
      {"scenarios", scenarios}}.dump();
}

std::string mergeError(const std::vector<std::string>& dirs) {
  try {
    mergeShards(dirs, "results.json", "scenarios");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Shards, MergeFindsMissingDuplicatedAndForeignShards) {
  const fs::path root = fs::path(testing::TempDir()) / "invd_shards_merge";
  fs::remove_all(root);
  const std::vector<SuiteJob> all{
      {"a.yaml", "a", 0, 10}, {"b.yaml", "b", 0, 20}, {"c.yaml", "c", 1, 30}};
  std::vector<std::string> dirs;
  for (int i = 0; i < 2; ++i) {
    const fs::path d = root / ("s" + std::to_string(i));
    writeShard(d, all, {i, 2}, shardJobs(all, {i, 2}), "w1");
    dirs.push_back(d.string());
  }
  const MergedShards ok = mergeShards(dirs, "results.json", "scenarios");
  ASSERT_EQ(ok.runs.size(), 3u);
  EXPECT_EQ(ok.runs[0]["name"], "a");  // suite order, whatever the shard order
  EXPECT_EQ(ok.runs[2]["name"], "c");
  EXPECT_NE(mergeError({dirs[0]}).find("missing run(s): "), std::string::npos);
  const std::string dup = mergeError({dirs[0], dirs[1], dirs[1]});
  EXPECT_NE(dup.find("duplicated"), std::string::npos) << dup;
  const fs::path other = root / "other";
  writeShard(other, all, {1, 2}, shardJobs(all, {1, 2}), "w2");
  const std::string foreign = mergeError({dirs[0], other.string()});
  EXPECT_NE(foreign.find("weights_sha256 differs"), std::string::npos) << foreign;
  const fs::path suite = root / "suite";
  writeShard(suite, {all[0], all[1]}, {1, 2}, {1}, "w1");
  EXPECT_NE(mergeError({dirs[0], suite.string()}).find("another suite"), std::string::npos);
}

}  // namespace
}  // namespace invd
