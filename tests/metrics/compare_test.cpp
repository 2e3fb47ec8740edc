#include "sim/metrics/compare.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace invd {
namespace {

RunEntry entry(const std::string& name, long long seed, double ds, int collisions,
               nlohmann::json progress = 0.5) {
  return {name,
          seed,
          {{"driving_score", ds},
           {"collisions", collisions},
           {"progress_ratio", progress},
           {"success", ds > 0.55}},
          ""};
}

const nlohmann::json& figure(const nlohmann::json& c, const std::string& name) {
  for (const auto& f : c["figures"])
    if (f["name"] == name) return f;
  static const nlohmann::json none;
  return none;
}

TEST(Compare, UniformIndexIsDeterministicAndInRange) {
  std::mt19937_64 rng;  // default seed 5489: first output 14514284786278117030
  // 2^64 mod 10 = 6 <= the draw, so it is accepted: 14514284786278117030 mod 10 = 0.
  EXPECT_EQ(uniformIndex(rng, 10), 0u);
  std::mt19937_64 r2(7);
  std::vector<int> counts(3, 0);
  for (int i = 0; i < 30000; ++i) ++counts[uniformIndex(r2, 3)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
  EXPECT_EQ(uniformIndex(r2, 1), 0u);
}

TEST(Compare, BootstrapInterval) {
  const auto [lo, hi] = bootstrapMeanInterval({0.3, 0.3, 0.3}, 2000, 1, 0.95);
  EXPECT_DOUBLE_EQ(lo, 0.3);
  EXPECT_DOUBLE_EQ(hi, 0.3);
  const std::vector<double> d = {-1, 0, 1, 2, 3, 4, 5, 6};  // mean 2.5
  const auto first = bootstrapMeanInterval(d, 2000, 42, 0.95);
  EXPECT_EQ(first, bootstrapMeanInterval(d, 2000, 42, 0.95));
  EXPECT_LT(first.first, 2.5);
  EXPECT_GT(first.second, 2.5);
  EXPECT_GE(first.first, -1.0);
  EXPECT_LE(first.second, 6.0);
  // Standard error ~ 2.29 / sqrt(8) = 0.81: the interval is about +-1.6 wide.
  EXPECT_NEAR(first.second - first.first, 3.2, 0.6);
  EXPECT_TRUE(std::isnan(bootstrapMeanInterval({}, 2000, 1, 0.95).first));
}

TEST(Compare, PairsByNameAndSeed) {
  const std::vector<RunEntry> a = {entry("s1", 0, 0.5, 1), entry("s2", 0, 0.6, 0),
                                   entry("s3", 0, 0.7, 0), entry("only-a", 0, 1, 0)};
  const std::vector<RunEntry> b = {entry("s3", 0, 0.9, 0), entry("s1", 0, 0.6, 0),
                                   entry("s2", 0, 0.6, 1), entry("s1", 1, 0.1, 5)};
  const nlohmann::json c = compareRuns(a, b);
  EXPECT_EQ(c["pairs"], 3);
  EXPECT_EQ(c["unpaired_a"].size(), 1u);
  EXPECT_EQ(c["unpaired_b"][0]["seed"], 1);  // s1 seed 1 is a different scenario
  const nlohmann::json& ds = figure(c, "driving_score");
  EXPECT_NEAR(ds["mean_a"].get<double>(), 0.6, 1e-12);
  EXPECT_NEAR(ds["mean_b"].get<double>(), 0.7, 1e-12);
  EXPECT_NEAR(ds["mean_diff"].get<double>(), 0.1, 1e-12);  // diffs 0.1, 0, 0.2
  EXPECT_EQ(ds["wins"], 2);
  EXPECT_EQ(ds["losses"], 0);
  EXPECT_EQ(ds["ties"], 1);
  EXPECT_LE(ds["ci_low"].get<double>(), 0.1);
  EXPECT_GE(ds["ci_high"].get<double>(), 0.1);
  EXPECT_GE(ds["ci_low"].get<double>(), -1e-12);
  EXPECT_LE(ds["ci_high"].get<double>(), 0.2 + 1e-12);  // 0.9 - 0.7 rounds up
  // Lower is better for collisions: s1 1 -> 0 is B's win, s2 0 -> 1 a loss.
  const nlohmann::json& col = figure(c, "collisions");
  EXPECT_TRUE(col["lower_is_better"].get<bool>());
  EXPECT_EQ(col["wins"], 1);
  EXPECT_EQ(col["losses"], 1);
  EXPECT_EQ(col["ties"], 1);
  // Booleans count as 0/1: success 0,1,1 -> 1,1,1.
  EXPECT_NEAR(figure(c, "success")["mean_diff"].get<double>(), 1.0 / 3, 1e-12);
  EXPECT_TRUE(figure(c, "cls").is_null());  // absent from both sides: no row
}

TEST(Compare, DeterministicAndOrderIndependent) {
  std::vector<RunEntry> a, b;
  for (int i = 0; i < 12; ++i) {
    a.push_back(entry("s" + std::to_string(i), i % 3, 0.05 * i, i % 2));
    b.push_back(entry("s" + std::to_string(i), i % 3, 0.05 * i + 0.01 * (i % 4), i % 3 == 0));
  }
  const std::string once = compareRuns(a, b).dump();
  std::reverse(b.begin(), b.end());
  std::rotate(a.begin(), a.begin() + 5, a.end());
  EXPECT_EQ(compareRuns(a, b).dump(), once);
}

TEST(Compare, NullsLeavePairsOutAndDuplicatesKeepFirst) {
  const std::vector<RunEntry> a = {entry("s1", 0, 0.5, 0, nullptr), entry("s2", 0, 0.5, 0, 0.4),
                                   entry("s2", 0, 0.0, 9)};
  const std::vector<RunEntry> b = {entry("s1", 0, 0.5, 0, 0.9), entry("s2", 0, 0.5, 0, 0.6)};
  const nlohmann::json c = compareRuns(a, b);
  EXPECT_EQ(c["duplicates_a"], 1);
  const nlohmann::json& pr = figure(c, "progress_ratio");
  EXPECT_EQ(pr["n"], 1);
  EXPECT_NEAR(pr["mean_diff"].get<double>(), 0.2, 1e-12);
  EXPECT_EQ(figure(c, "collisions")["ties"], 2);  // the duplicate's 9 collisions are ignored
}

TEST(Compare, MarkdownTable) {
  CompareOptions o;
  o.label_a = "unmasked";
  o.label_b = "masked";
  const nlohmann::json c =
      compareRuns({entry("s1", 0, 0.5, 1), entry("s2", 0, 0.6, 0), entry("s3", 0, 0.7, 0)},
                  {entry("s1", 0, 0.6, 0), entry("s2", 0, 0.6, 1), entry("s3", 0, 0.9, 0)}, o);
  const std::string md = compareMarkdown(c);
  EXPECT_NE(md.find("| figure | unmasked | masked | masked − unmasked | 95 % CI |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| driving_score | 0.600 | 0.700 | +0.100 | ["), std::string::npos) << md;
  EXPECT_NE(md.find("| 2 / 0 / 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| collisions ↓ | 0.333 | 0.333 | +0.000 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace invd
