// Hungarian algorithm in its shortest-augmenting-path form with row/column potentials (Kuhn 1955,
// Munkres 1957; the O(n³) formulation of Edmonds–Karp / Tomizawa). Written for mwf.
#include "core/tracking/munkres.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mwf::tracking {
namespace {

// Solves for a matrix with rows ≤ cols; returns the column of each row.
std::vector<int> SolveWide(const Eigen::MatrixXd& c) {
  const int n = static_cast<int>(c.rows());
  const int m = static_cast<int>(c.cols());
  const double inf = std::numeric_limits<double>::infinity();
  // 1-based arrays; column 0 is the virtual start of each augmenting path.
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> col_row(m + 1, 0), way(m + 1, 0);
  std::vector<double> min_slack(m + 1);
  std::vector<char> used(m + 1);
  for (int i = 1; i <= n; ++i) {
    // Grow a tree of tight edges from row i until it reaches a free column.
    col_row[0] = i;
    int j0 = 0;
    std::fill(min_slack.begin(), min_slack.end(), inf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[j0] = 1;
      const int i0 = col_row[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double slack = c(i0 - 1, j - 1) - u[i0] - v[j];
        if (slack < min_slack[j]) {
          min_slack[j] = slack;
          way[j] = j0;
        }
        if (min_slack[j] < delta) {
          delta = min_slack[j];
          j1 = j;
        }
      }
      // Update potentials so that at least one more edge becomes tight.
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[col_row[j]] += delta;
          v[j] -= delta;
        } else {
          min_slack[j] -= delta;
        }
      }
      j0 = j1;
    } while (col_row[j0] != 0);
    // Flip the augmenting path.
    do {
      const int j1 = way[j0];
      col_row[j0] = col_row[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_col(n, -1);
  for (int j = 1; j <= m; ++j)
    if (col_row[j] != 0) row_col[col_row[j] - 1] = j - 1;
  return row_col;
}

Assignment FromRowToCol(const Eigen::MatrixXd& cost, const std::vector<int>& row_col) {
  Assignment a;
  a.row_to_col = row_col;
  a.col_to_row.assign(static_cast<std::size_t>(cost.cols()), -1);
  for (int i = 0; i < static_cast<int>(row_col.size()); ++i) {
    if (row_col[i] < 0) continue;
    a.col_to_row[row_col[i]] = i;
    a.total_cost += cost(i, row_col[i]);
    ++a.num_assigned;
  }
  return a;
}

}  // namespace

Assignment SolveAssignment(const Eigen::MatrixXd& cost) {
  if (!cost.allFinite()) throw std::invalid_argument("SolveAssignment: cost matrix has non-finite entries");
  if (cost.rows() == 0 || cost.cols() == 0) {
    Assignment a;
    a.row_to_col.assign(static_cast<std::size_t>(cost.rows()), -1);
    a.col_to_row.assign(static_cast<std::size_t>(cost.cols()), -1);
    return a;
  }
  if (cost.rows() <= cost.cols()) return FromRowToCol(cost, SolveWide(cost));
  const Eigen::MatrixXd t = cost.transpose();
  const std::vector<int> col_row = SolveWide(t);
  std::vector<int> row_col(static_cast<std::size_t>(cost.rows()), -1);
  for (int j = 0; j < static_cast<int>(col_row.size()); ++j) row_col[col_row[j]] = j;
  return FromRowToCol(cost, row_col);
}

Assignment SolveGatedAssignment(const Eigen::MatrixXd& cost, double gate) {
  const Eigen::Index n = cost.rows(), m = cost.cols();
  // Allowed costs are shifted to [0, span]; a forbidden pair costs more than any full set of
  // allowed pairs, so the optimum first minimises the number of forbidden pairs, then the cost.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j) {
      const double x = cost(i, j);
      if (std::isfinite(x) && x <= gate) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
  Assignment empty;
  empty.row_to_col.assign(static_cast<std::size_t>(n), -1);
  empty.col_to_row.assign(static_cast<std::size_t>(m), -1);
  if (!(lo <= hi)) return empty;  // nothing assignable
  const double span = hi - lo;
  const double forbidden = (span + 1.0) * static_cast<double>(std::min(n, m) + 1);
  Eigen::MatrixXd shifted(n, m);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j) {
      const double x = cost(i, j);
      shifted(i, j) = (std::isfinite(x) && x <= gate) ? x - lo : forbidden;
    }
  const Assignment full = SolveAssignment(shifted);
  std::vector<int> row_col(static_cast<std::size_t>(n), -1);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int j = full.row_to_col[i];
    if (j >= 0 && shifted(i, j) < forbidden) row_col[i] = j;
  }
  return FromRowToCol(cost, row_col);
}

}  // namespace mwf::tracking
