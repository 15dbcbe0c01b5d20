// Tests of ATE / RPE against hand computations (same definitions as shared/tools/ate.py).
#include <gtest/gtest.h>

#include <cmath>

#include "bench/eval/trajectory_error.hpp"

namespace mwf::eval {
namespace {

std::vector<StampedPose> Wiggly(int n) {
  std::vector<StampedPose> out;
  for (int i = 0; i < n; ++i) {
    const double t = 0.1 * i;
    out.push_back({t, Pose2{0.3 * i, std::sin(0.2 * i), WrapAngle(0.05 * i)}});
  }
  return out;
}

TEST(TrajectoryError, RigidlyMovedCopyHasZeroError) {
  const auto ref = Wiggly(80);
  std::vector<StampedPose> est;
  const Pose2 t{3.0, -2.0, 2.5};
  for (const auto& p : ref) est.push_back({p.stamp_s, t * p.pose});
  const TrajectoryError e = ComputeTrajectoryError(ref, est);
  EXPECT_EQ(e.matched, 80u);
  EXPECT_FALSE(e.by_index);
  EXPECT_NEAR(e.ate_rmse_m, 0.0, 1e-9);
  EXPECT_NEAR(e.ate_max_m, 0.0, 1e-9);
  EXPECT_NEAR(e.rot_rmse_deg, 0.0, 1e-7);
  EXPECT_GT(e.rpe_pairs, 10u);
  EXPECT_NEAR(e.rpe_trans_mean_m, 0.0, 1e-9);
  EXPECT_NEAR(e.rpe_rot_mean_deg, 0.0, 1e-7);
  const Pose2 inv = t.Inverse();
  EXPECT_NEAR(e.alignment.x, inv.x, 1e-9);
  EXPECT_NEAR(e.alignment.theta, inv.theta, 1e-9);
}

TEST(TrajectoryError, ScaledSquareMatchesHandComputation) {
  // Corners of a square scaled by 1.1: by symmetry the best rigid fit is the identity, every
  // position error is 0.1·√2, headings equal.
  const std::vector<StampedPose> ref = {{0, {1, 1, 0}}, {1, {-1, 1, 0}}, {2, {-1, -1, 0}}, {3, {1, -1, 0}}};
  std::vector<StampedPose> est;
  for (const auto& p : ref) est.push_back({p.stamp_s, Pose2{1.1 * p.pose.x, 1.1 * p.pose.y, 0.1}});
  TrajectoryErrorConfig c;
  c.rpe_delta_m = 0.0;
  const TrajectoryError e = ComputeTrajectoryError(ref, est, c);
  EXPECT_NEAR(e.alignment.theta, 0.0, 1e-12);
  EXPECT_NEAR(e.ate_rmse_m, 0.1 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(e.ate_median_m, 0.1 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(e.rot_mean_abs_deg, 0.1 * 180.0 / M_PI, 1e-9);
  EXPECT_EQ(e.rpe_pairs, 0u);
}

TEST(TrajectoryError, UnalignedErrorsAndRpeByHand) {
  // A straight line with x stretched by 1.1 and one sideways error of 0.3 at the middle pose.
  std::vector<StampedPose> ref, est;
  for (int i = 0; i < 5; ++i) {
    ref.push_back({0.5 * i, Pose2{0.5 * i, 0.0, 0.0}});
    est.push_back({0.5 * i, Pose2{0.55 * i, i == 2 ? 0.3 : 0.0, 0.0}});
  }
  TrajectoryErrorConfig c;
  c.align = false;
  c.rpe_delta_m = 1.0;
  const TrajectoryError e = ComputeTrajectoryError(ref, est, c);
  // Position errors 0, 0.05, hypot(0.1, 0.3), 0.15, 0.2.
  const double d2 = std::hypot(0.1, 0.3);
  const std::vector<double> err = {0.0, 0.05, d2, 0.15, 0.2};
  double ss = 0, s = 0;
  for (double v : err) ss += v * v, s += v;
  EXPECT_NEAR(e.ate_rmse_m, std::sqrt(ss / 5), 1e-12);
  EXPECT_NEAR(e.ate_mean_m, s / 5, 1e-12);
  EXPECT_NEAR(e.ate_median_m, 0.15, 1e-12);
  EXPECT_NEAR(e.ate_max_m, d2, 1e-12);
  // RPE pairs (0,2), (1,3), (2,4): errors hypot(0.1, 0.3), 0.1, hypot(0.1, 0.3).
  ASSERT_EQ(e.rpe_pairs, 3u);
  const double m = (2 * d2 + 0.1) / 3;
  EXPECT_NEAR(e.rpe_trans_mean_m, m, 1e-12);
  EXPECT_NEAR(e.rpe_trans_std_m, std::sqrt((2 * (d2 - m) * (d2 - m) + (0.1 - m) * (0.1 - m)) / 3), 1e-12);
}

TEST(TrajectoryError, AssociationByNearestStampWithinTolerance) {
  const auto ref = Wiggly(10);
  std::vector<StampedPose> est;
  for (const auto& p : ref) est.push_back({p.stamp_s + 0.0004, p.pose});
  est.push_back({5.0, Pose2{}});  // no reference pose near: dropped
  const auto pairs = AssociatePoses(ref, est, {});
  ASSERT_EQ(pairs.size(), 10u);
  for (std::size_t i = 0; i < pairs.size(); ++i) EXPECT_EQ(pairs[i], std::make_pair(i, i));
  for (auto& p : est) p.stamp_s += 0.002;
  EXPECT_THROW(ComputeTrajectoryError(ref, est), std::invalid_argument);
  // Repeated stamps switch auto association to index order, which needs equal lengths.
  std::vector<StampedPose> rep = ref;
  rep[3].stamp_s = rep[2].stamp_s;
  EXPECT_TRUE(ComputeTrajectoryError(rep, ref).by_index);
  EXPECT_THROW(ComputeTrajectoryError(rep, est), std::invalid_argument);
}

// Unstamped poses paired by index (the SLAM tests' and benchmarks' ATE): the scaled square's value,
// equal to ComputeTrajectoryError's by index; unequal lengths and a single pose are errors.
TEST(TrajectoryError, AlignedAteRmseOfUnstampedPoses) {
  const std::vector<Pose2> ref = {{1, 1, 0}, {-1, 1, 0}, {-1, -1, 0}, {1, -1, 0}};
  std::vector<Pose2> est;
  const Pose2 t{3.0, -2.0, 2.5};
  for (const Pose2& p : ref) est.push_back(t * Pose2{1.1 * p.x, 1.1 * p.y, 0.1});
  EXPECT_NEAR(AlignedAteRmse(ref, est), 0.1 * std::sqrt(2.0), 1e-12);
  std::vector<StampedPose> r, e;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    r.push_back({0.0, ref[i]});
    e.push_back({0.0, est[i]});
  }
  EXPECT_EQ(AlignedAteRmse(ref, est), ComputeTrajectoryError(r, e).ate_rmse_m);
  EXPECT_THROW(AlignedAteRmse(ref, {est.begin(), est.end() - 1}), std::invalid_argument);
  EXPECT_THROW(AlignedAteRmse({ref[0]}, {est[0]}), std::invalid_argument);
}

}  // namespace
}  // namespace mwf::eval
