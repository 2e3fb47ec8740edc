// The assignment solver against brute force on random rectangular matrices up to 6 x 8.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <set>

#include "planner/invdriver/train/hungarian.h"

namespace invd {
namespace {

// Minimum over all injective maps from the smaller side into the larger one.
double bruteForce(const std::vector<double>& cost, int rows, int cols) {
  const bool tall = rows <= cols;
  const int n = tall ? rows : cols, m = tall ? cols : rows;
  auto at = [&](int small, int large) {
    return tall ? cost[size_t(small) * size_t(cols) + size_t(large)]
                : cost[size_t(large) * size_t(cols) + size_t(small)];
  };
  std::vector<int> perm(static_cast<size_t>(m));
  std::iota(perm.begin(), perm.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {  // the first n entries of each permutation of m (repeats are harmless)
    double s = 0;
    for (int i = 0; i < n; ++i) s += at(i, perm[size_t(i)]);
    best = std::min(best, s);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(Hungarian, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(-5, 10);
  std::uniform_int_distribution<int> coarse(0, 3);  // ties
  int checked = 0;
  for (int rows = 1; rows <= 6; ++rows) {
    for (int cols = 1; cols <= 8; ++cols) {
      for (int trial = 0; trial < 6; ++trial) {
        std::vector<double> cost(size_t(rows) * size_t(cols));
        for (auto& c : cost) c = trial % 2 ? value(rng) : double(coarse(rng));
        const auto a = solveAssignment(cost, rows, cols);
        ASSERT_EQ(a.size(), size_t(rows));
        std::set<int> used;
        int assigned = 0;
        for (int c : a) {
          if (c < 0) continue;
          ASSERT_LT(c, cols);
          EXPECT_TRUE(used.insert(c).second) << "column used twice";
          ++assigned;
        }
        EXPECT_EQ(assigned, std::min(rows, cols));
        EXPECT_NEAR(assignmentCost(cost, rows, cols, a), bruteForce(cost, rows, cols), 1e-9)
            << rows << " x " << cols << " trial " << trial;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 6 * 8 * 6);
}

TEST(Hungarian, TallMatrixLeavesRowsUnassigned) {
  // 3 rows, 1 column: the cheapest row wins.
  const auto a = solveAssignment({5, 1, 3}, 3, 1);
  EXPECT_EQ(a, (std::vector<int>{-1, 0, -1}));
}

TEST(Hungarian, EmptyAndInvalid) {
  EXPECT_EQ(solveAssignment({}, 0, 4).size(), 0u);
  EXPECT_EQ(solveAssignment({}, 3, 0), (std::vector<int>{-1, -1, -1}));
  EXPECT_THROW(solveAssignment({1, 2}, 2, 2), std::invalid_argument);
  EXPECT_THROW(solveAssignment({1, std::numeric_limits<double>::infinity()}, 1, 2),
               std::invalid_argument);
}

TEST(Hungarian, LargeMatrixIsFast) {
  // The map matching size: 100 predictions x 30 ground truths.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> value(0, 1);
  std::vector<double> cost(100 * 30);
  for (auto& c : cost) c = value(rng);
  const auto a = solveAssignment(cost, 100, 30);
  EXPECT_EQ(std::count_if(a.begin(), a.end(), [](int c) { return c >= 0; }), 30);
}

}  // namespace
}  // namespace invd
