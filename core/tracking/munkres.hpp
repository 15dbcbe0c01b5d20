// Optimal assignment (Kuhn 1955 "The Hungarian method"; Munkres 1957) for rectangular cost matrices,
// used for the global-nearest-neighbour data association of the paper's Section II-A.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mwf::tracking {

// Result of an assignment: row_to_col[i] is the column given to row i or -1; col_to_row likewise.
struct Assignment {
  std::vector<int> row_to_col;
  std::vector<int> col_to_row;
  double total_cost = 0.0;  // sum of the costs of the assigned pairs
  int num_assigned = 0;
};

// Minimum-cost assignment of min(rows, cols) pairs on a rectangular matrix of finite costs
// (every row is assigned when rows ≤ cols, every column otherwise). O(n²·m) shortest augmenting
// paths with dual potentials. Non-finite entries throw std::invalid_argument.
Assignment SolveAssignment(const Eigen::MatrixXd& cost);

// Gated assignment: pairs whose cost is above `gate` (or NaN) are never assigned. Among all
// matchings of allowed pairs it returns one with the largest number of pairs and, among those, the
// smallest total cost (GNN with a gate). Rows/columns that cannot be matched get -1.
Assignment SolveGatedAssignment(const Eigen::MatrixXd& cost, double gate);

}  // namespace mwf::tracking
