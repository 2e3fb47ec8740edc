#include "sim/metrics/hierarchical_bootstrap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace invd {
namespace {

// A model's runs: per pair p the pair's difficulty + the model's effect + the training seed's
// offset + run noise.
SeedRuns runs(const std::vector<double>& difficulty, double effect, double seed_offset,
              std::uint64_t noise_seed, double noise = 0.05) {
  std::mt19937_64 rng(noise_seed);
  std::normal_distribution<double> n(0.0, noise);
  SeedRuns s;
  for (double d : difficulty) {
    s.num.push_back(d + effect + seed_offset + n(rng));
    s.den.push_back(1.0);
  }
  return s;
}

std::vector<double> difficulties(int n) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 0.8);
  std::vector<double> d;
  for (int i = 0; i < n; ++i) d.push_back(u(rng));
  return d;
}

TEST(HierarchicalBootstrap, ZeroDifferenceCoversZero) {
  const auto d = difficulties(40);
  const std::vector<SeedRuns> a{runs(d, 0, -0.02, 1), runs(d, 0, 0.02, 2)};
  const std::vector<SeedRuns> b{runs(d, 0, -0.02, 3), runs(d, 0, 0.02, 4)};
  const auto r = hierarchicalBootstrapDiff(a, b);
  EXPECT_EQ(r.pairs, 40);
  EXPECT_EQ(r.seeds_a, 2);
  EXPECT_LT(r.ci_low, 0.0);
  EXPECT_GT(r.ci_high, 0.0);
  EXPECT_LE(r.ci_low, r.diff);
  EXPECT_GE(r.ci_high, r.diff);
}

TEST(HierarchicalBootstrap, LargeDifferenceExcludesZeroWithTheRightSign) {
  const auto d = difficulties(40);
  const std::vector<SeedRuns> a{runs(d, 0, -0.02, 1), runs(d, 0, 0.02, 2)};
  const std::vector<SeedRuns> b{runs(d, 0.3, -0.02, 3), runs(d, 0.3, 0.02, 4)};
  const auto r = hierarchicalBootstrapDiff(a, b);
  EXPECT_NEAR(r.diff, 0.3, 0.03);
  EXPECT_GT(r.ci_low, 0.2);
  EXPECT_LT(r.ci_high, 0.4);
  const auto back = hierarchicalBootstrapDiff(b, a);  // A - B
  EXPECT_LT(back.ci_high, -0.2);
}

TEST(HierarchicalBootstrap, TrainingSeedSpreadWidensTheInterval) {
  const auto d = difficulties(40);
  const std::vector<SeedRuns> a{runs(d, 0, 0, 1)};
  // B's three training seeds land 0.15 apart; one seed alone hides that spread.
  const std::vector<SeedRuns> spread{runs(d, 0.1, -0.15, 5), runs(d, 0.1, 0, 6),
                                     runs(d, 0.1, 0.15, 7)};
  const std::vector<SeedRuns> single{runs(d, 0.1, 0, 6)};
  const std::vector<SeedRuns> alike{runs(d, 0.1, 0, 5), runs(d, 0.1, 0, 6), runs(d, 0.1, 0, 7)};
  const auto wide = hierarchicalBootstrapDiff(a, spread);
  const auto narrow = hierarchicalBootstrapDiff(a, single);
  const auto same = hierarchicalBootstrapDiff(a, alike);
  const double w_wide = wide.ci_high - wide.ci_low, w_narrow = narrow.ci_high - narrow.ci_low;
  EXPECT_GT(w_wide, 2.0 * w_narrow);
  // Seeds that agree do not widen it: the width comes from the spread, not the seed count.
  EXPECT_LT(same.ci_high - same.ci_low, 1.5 * w_narrow);
  // Seeds 0.15 apart give an interval of about +-0.15 around the effect.
  EXPECT_GT(w_wide, 0.12);
}

TEST(HierarchicalBootstrap, DeterministicForASeedAndPooledRatio) {
  const auto d = difficulties(20);
  const std::vector<SeedRuns> a{runs(d, 0, 0, 1), runs(d, 0, 0.1, 2)};
  const std::vector<SeedRuns> b{runs(d, 0.1, 0, 3), runs(d, 0.1, 0.1, 4)};
  const auto r1 = hierarchicalBootstrapDiff(a, b), r2 = hierarchicalBootstrapDiff(a, b);
  EXPECT_EQ(r1.ci_low, r2.ci_low);
  EXPECT_EQ(r1.ci_high, r2.ci_high);
  HierarchicalOptions other;
  other.seed = 99;
  EXPECT_NE(hierarchicalBootstrapDiff(a, b, other).ci_low, r1.ci_low);
  // A ratio: 3 collisions over 2 km and 1 over 2 km pool to 1 per km, not the mean of ratios.
  SeedRuns x{{3, 1}, {2, 2}}, y{{0, std::nan("")}, {1, 1}};
  const auto ratio = hierarchicalBootstrapDiff({x}, {y});
  EXPECT_DOUBLE_EQ(ratio.estimate_a, 1.0);
  EXPECT_DOUBLE_EQ(ratio.estimate_b, 0.0);  // the missing value is left out
  EXPECT_THROW(hierarchicalBootstrapDiff({x}, {SeedRuns{{1}, {1}}}), std::invalid_argument);
  // An RMS from squares: jerks of 3 and 5 over one step each pool to sqrt(34 / 2), not 4.
  HierarchicalOptions rms;
  rms.root = true;
  const auto root =
      hierarchicalBootstrapDiff({SeedRuns{{9, 25}, {1, 1}}}, {SeedRuns{{16, 16}, {1, 1}}}, rms);
  EXPECT_DOUBLE_EQ(root.estimate_a, std::sqrt(17.0));
  EXPECT_DOUBLE_EQ(root.estimate_b, 4.0);
  EXPECT_LE(root.ci_low, root.diff);
  EXPECT_GE(root.ci_high, root.diff);
}

TEST(HierarchicalBootstrap, AlignRunsPairsByNameAndSeed) {
  auto entry = [](const std::string& n, long long s, double ds, double col, double m) {
    return RunEntry{n, s, {{"driving_score", ds}, {"collisions", col}, {"distance_m", m}}, ""};
  };
  const std::vector<std::vector<RunEntry>> a{{entry("x", 0, 0.5, 1, 500), entry("y", 0, 1, 0, 500)},
                                             {entry("x", 0, 0.7, 0, 1000)}};
  const std::vector<std::vector<RunEntry>> b{
      {entry("y", 0, 0.2, 0, 100), entry("x", 0, 0.1, 2, 500)}};
  const auto ds = alignRuns(a, b, "driving_score");
  ASSERT_EQ(ds.pairs.size(), 1u);  // only x seed 0 is in every run set
  EXPECT_EQ(ds.pairs[0].first, "x");
  ASSERT_EQ(ds.a.size(), 2u);
  EXPECT_DOUBLE_EQ(ds.a[1].num[0], 0.7);
  EXPECT_DOUBLE_EQ(ds.b[0].num[0], 0.1);
  const auto km = alignRuns(a, b, "collisions_per_km");
  EXPECT_DOUBLE_EQ(km.a[0].num[0], 1.0);
  EXPECT_DOUBLE_EQ(km.a[0].den[0], 0.5);
  EXPECT_DOUBLE_EQ(hierarchicalBootstrapDiff(km.a, km.b).estimate_b, 4.0);
  EXPECT_THROW(alignRuns(a, b, "no_such_figure"), std::invalid_argument);
}

}  // namespace
}  // namespace invd
