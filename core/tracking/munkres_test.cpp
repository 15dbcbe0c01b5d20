#include "core/tracking/munkres.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/types/rng.hpp"

namespace mwf::tracking {
namespace {

// Best partial matching by exhaustive search: most pairs first, then least cost.
struct Best {
  int count = -1;
  double cost = 0.0;
};

void Search(const Eigen::MatrixXd& c, double gate, int row, std::vector<char>& used, int count, double cost,
            Best& best) {
  if (row == c.rows()) {
    if (count > best.count || (count == best.count && cost < best.cost)) best = {count, cost};
    return;
  }
  Search(c, gate, row + 1, used, count, cost, best);  // row left unassigned
  for (int j = 0; j < c.cols(); ++j) {
    if (used[j] || !(c(row, j) <= gate)) continue;
    used[j] = 1;
    Search(c, gate, row + 1, used, count + 1, cost + c(row, j), best);
    used[j] = 0;
  }
}

Best BruteForce(const Eigen::MatrixXd& c, double gate) {
  std::vector<char> used(static_cast<std::size_t>(c.cols()), 0);
  Best best;
  Search(c, gate, 0, used, 0, 0.0, best);
  return best;
}

void ExpectConsistent(const Assignment& a, const Eigen::MatrixXd& c, double gate) {
  ASSERT_EQ(a.row_to_col.size(), static_cast<std::size_t>(c.rows()));
  ASSERT_EQ(a.col_to_row.size(), static_cast<std::size_t>(c.cols()));
  int count = 0;
  double cost = 0.0;
  for (int i = 0; i < c.rows(); ++i) {
    const int j = a.row_to_col[i];
    if (j < 0) continue;
    ASSERT_LT(j, c.cols());
    EXPECT_EQ(a.col_to_row[j], i);
    EXPECT_LE(c(i, j), gate);
    ++count;
    cost += c(i, j);
  }
  for (int j = 0; j < c.cols(); ++j)
    if (a.col_to_row[j] >= 0) {
      EXPECT_EQ(a.row_to_col[a.col_to_row[j]], j);
    }
  EXPECT_EQ(count, a.num_assigned);
  EXPECT_NEAR(cost, a.total_cost, 1e-9);
}

TEST(Munkres, HandMadeSquare) {
  Eigen::MatrixXd c(3, 3);
  c << 4, 1, 3, 2, 0, 5, 3, 2, 2;
  const Assignment a = SolveAssignment(c);
  EXPECT_EQ(a.row_to_col, (std::vector<int>{1, 0, 2}));
  EXPECT_DOUBLE_EQ(a.total_cost, 5.0);
}

TEST(Munkres, TallAndWideAssignSmallerSide) {
  Eigen::MatrixXd wide(2, 4);
  wide << 9, 9, 1, 9, 9, 9, 9, 2;
  EXPECT_EQ(SolveAssignment(wide).row_to_col, (std::vector<int>{2, 3}));
  const Assignment tall = SolveAssignment(wide.transpose());
  EXPECT_EQ(tall.row_to_col, (std::vector<int>{-1, -1, 0, 1}));
  EXPECT_DOUBLE_EQ(tall.total_cost, 3.0);
}

TEST(Munkres, EmptyAndNonFinite) {
  EXPECT_EQ(SolveAssignment(Eigen::MatrixXd(0, 3)).col_to_row, (std::vector<int>{-1, -1, -1}));
  EXPECT_EQ(SolveGatedAssignment(Eigen::MatrixXd(2, 0), 1.0).row_to_col, (std::vector<int>{-1, -1}));
  Eigen::MatrixXd c(1, 1);
  c << std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(SolveAssignment(c), std::invalid_argument);
  EXPECT_EQ(SolveGatedAssignment(c, 1.0).num_assigned, 0);
}

TEST(Munkres, GateForbidsPairs) {
  Eigen::MatrixXd c(2, 2);
  c << 0.1, 0.2, 0.3, 5.0;
  // Unconstrained optimum is the diagonal (5.1); with gate 1 both pairs must use allowed cells.
  const Assignment a = SolveGatedAssignment(c, 1.0);
  EXPECT_EQ(a.row_to_col, (std::vector<int>{1, 0}));
  const Assignment b = SolveGatedAssignment(c, 0.25);
  EXPECT_EQ(b.num_assigned, 1);
  EXPECT_DOUBLE_EQ(b.total_cost, 0.1);
}

TEST(Munkres, MatchesBruteForceOnRandomMatrices) {
  Rng rng(7, "munkres_test");
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 1 + static_cast<int>(rng.Uniform() * 6);
    const int m = 1 + static_cast<int>(rng.Uniform() * 6);
    Eigen::MatrixXd c(n, m);
    const bool integer = trial % 3 == 0;  // many ties
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) c(i, j) = integer ? std::floor(rng.Uniform() * 4) : rng.Uniform(-1.0, 3.0);
    // Ungated: compare with an infinite gate.
    const Best full = BruteForce(c, std::numeric_limits<double>::infinity());
    const Assignment a = SolveAssignment(c);
    ExpectConsistent(a, c, std::numeric_limits<double>::infinity());
    EXPECT_EQ(a.num_assigned, std::min(n, m));
    EXPECT_NEAR(a.total_cost, full.cost, 1e-9) << "trial " << trial;
    // Gated.
    const double gate = integer ? 1.0 : rng.Uniform(-0.5, 2.5);
    const Best best = BruteForce(c, gate);
    const Assignment g = SolveGatedAssignment(c, gate);
    ExpectConsistent(g, c, gate);
    EXPECT_EQ(g.num_assigned, best.count) << "trial " << trial;
    EXPECT_NEAR(g.total_cost, best.cost, 1e-9) << "trial " << trial;
  }
}

}  // namespace
}  // namespace mwf::tracking
