#include "planner/invdriver/train/hungarian.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace invd {
namespace {

// n <= m: a[i][j] is the cost of row i, column j (1-based, as in the classic formulation).
// Returns for each row (0-based) its column (0-based).
std::vector<int> solveTall(const std::vector<double>& a, int n, int m) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(size_t(n) + 1, 0), v(size_t(m) + 1, 0);
  std::vector<int> p(size_t(m) + 1, 0), way(size_t(m) + 1, 0);  // p[j]: row matched to column j
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(size_t(m) + 1, inf);
    std::vector<char> used(size_t(m) + 1, 0);
    do {
      used[size_t(j0)] = 1;
      const int i0 = p[size_t(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[size_t(j)]) continue;
        const double cur =
            a[size_t(i0 - 1) * size_t(m) + size_t(j - 1)] - u[size_t(i0)] - v[size_t(j)];
        if (cur < minv[size_t(j)]) {
          minv[size_t(j)] = cur;
          way[size_t(j)] = j0;
        }
        if (minv[size_t(j)] < delta) {
          delta = minv[size_t(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[size_t(j)]) {
          u[size_t(p[size_t(j)])] += delta;
          v[size_t(j)] -= delta;
        } else {
          minv[size_t(j)] -= delta;
        }
      }
      j0 = j1;
    } while (p[size_t(j0)] != 0);
    do {  // augment along the alternating path
      const int j1 = way[size_t(j0)];
      p[size_t(j0)] = p[size_t(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_to_col(size_t(n), -1);
  for (int j = 1; j <= m; ++j)
    if (p[size_t(j)] != 0) row_to_col[size_t(p[size_t(j)] - 1)] = j - 1;
  return row_to_col;
}

}  // namespace

std::vector<int> solveAssignment(const std::vector<double>& cost, int rows, int cols) {
  if (rows < 0 || cols < 0 || cost.size() != size_t(rows) * size_t(cols))
    throw std::invalid_argument("solveAssignment: cost has " + std::to_string(cost.size()) +
                                " entries for " + std::to_string(rows) + " x " +
                                std::to_string(cols));
  for (double c : cost)
    if (!std::isfinite(c)) throw std::invalid_argument("solveAssignment: non-finite cost");
  if (rows == 0 || cols == 0) return std::vector<int>(size_t(rows), -1);
  if (rows <= cols) return solveTall(cost, rows, cols);
  // More rows than columns: solve the transpose, then invert the assignment.
  std::vector<double> t(cost.size());
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      t[size_t(j) * size_t(rows) + size_t(i)] = cost[size_t(i) * size_t(cols) + size_t(j)];
  const std::vector<int> col_to_row = solveTall(t, cols, rows);
  std::vector<int> row_to_col(size_t(rows), -1);
  for (int j = 0; j < cols; ++j) row_to_col[size_t(col_to_row[size_t(j)])] = j;
  return row_to_col;
}

double assignmentCost(const std::vector<double>& cost, int rows, int cols,
                      const std::vector<int>& row_to_col) {
  double total = 0;
  for (int i = 0; i < rows && size_t(i) < row_to_col.size(); ++i)
    if (row_to_col[size_t(i)] >= 0)
      total += cost[size_t(i) * size_t(cols) + size_t(row_to_col[size_t(i)])];
  return total;
}

}  // namespace invd
