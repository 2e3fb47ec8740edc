// Optimal assignment (Hungarian / Kuhn-Munkres with potentials, O(n^2 m)) for rectangular cost
// matrices of doubles; used by InVDriver's set losses. No torch.
#pragma once

#include <vector>

namespace invd {

// cost is row-major rows x cols, finite. Assigns min(rows, cols) pairs, each row and column at
// most once, minimising the total cost. Returns for each row its column, or -1 if unassigned.
// Throws std::invalid_argument on a size mismatch or a non-finite cost.
std::vector<int> solveAssignment(const std::vector<double>& cost, int rows, int cols);

// Sum of cost over the assigned pairs of `row_to_col`.
double assignmentCost(const std::vector<double>& cost, int rows, int cols,
                      const std::vector<int>& row_to_col);

}  // namespace invd
