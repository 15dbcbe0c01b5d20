#include "core/slam/graph/pose_graph_optimizer.hpp"

#include <gtest/gtest.h>

#include "core/types/rng.hpp"

namespace mwf::slam::graph {
namespace {

// A 4 × 4 m square loop of 20 poses (5 per side, turning left at the corners).
std::vector<Pose2> SquareLoop() {
  std::vector<Pose2> p;
  Pose2 cur;
  for (int side = 0; side < 4; ++side) {
    for (int i = 0; i < 5; ++i) {
      p.push_back(cur);
      cur = cur * Pose2{i == 4 ? 0.0 : 1.0, 0.0, i == 4 ? M_PI / 2 : 0.0};
    }
  }
  return p;
}

double MaxError(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::hypot(a[i].x - b[i].x, a[i].y - b[i].y));
  return m;
}

struct LoopProblem {
  std::vector<Pose2> truth, initial;
  std::vector<PoseConstraint> constraints;
};

LoopProblem MakeLoop(bool robust) {
  LoopProblem lp;
  lp.truth = SquareLoop();
  Rng rng(5, "pose-graph-loop");
  lp.initial.push_back(lp.truth[0]);
  for (std::size_t i = 0; i + 1 < lp.truth.size(); ++i) {
    Pose2 z = Between(lp.truth[i], lp.truth[i + 1]);
    z.x += rng.Normal(0, 0.01);
    z.theta += 0.03 + rng.Normal(0, 0.005);  // drifting heading
    lp.constraints.push_back({static_cast<int>(i), static_cast<int>(i + 1), z, 20.0, 50.0, false});
    lp.initial.push_back(lp.initial.back() * z);
  }
  // Two true closures back to the start, one wrong closure across the square.
  for (const int j : {19, 18}) lp.constraints.push_back({0, j, Between(lp.truth[0], lp.truth[j]), 20.0, 50.0, robust});
  lp.constraints.push_back({5, 15, Pose2{0.2, 0.0, 0.0}, 20.0, 50.0, robust});
  return lp;
}

TEST(GraphPoseGraphOptimizer, ExactConstraintsAreAFixedPoint) {
  std::vector<Pose2> truth = SquareLoop(), poses = truth;
  std::vector<PoseConstraint> c;
  for (int i = 0; i + 1 < 20; ++i) c.push_back({i, i + 1, Between(truth[i], truth[i + 1]), 1.0, 1.0, false});
  const OptimizerSummary s = OptimizePoses(poses, c, 0, 20, 1.0);
  EXPECT_LT(s.final_cost, 1e-12);
  EXPECT_LT(MaxError(poses, truth), 1e-9);
}

TEST(GraphPoseGraphOptimizer, HuberLossSurvivesOneWrongClosure) {
  LoopProblem robust = MakeLoop(true);
  const double before = MaxError(robust.initial, robust.truth);
  std::vector<Pose2> poses = robust.initial;
  OptimizePoses(poses, robust.constraints, 0, 100, 1.0);
  const double after = MaxError(poses, robust.truth);
  EXPECT_GT(before, 1.0);
  EXPECT_LT(after, 0.15) << "before " << before;
  // The same graph with a plain squared loss is torn by the wrong closure.
  LoopProblem plain = MakeLoop(false);
  std::vector<Pose2> plain_poses = plain.initial;
  OptimizePoses(plain_poses, plain.constraints, 0, 100, 1.0);
  EXPECT_GT(MaxError(plain_poses, plain.truth), 2 * after);
  EXPECT_EQ(poses[0].x, robust.initial[0].x);  // the fixed pose stays put
}

TEST(GraphPoseGraphOptimizer, RejectsConstraintOnMissingPose) {
  std::vector<Pose2> poses(2);
  EXPECT_THROW(OptimizePoses(poses, {{0, 5, Pose2{}, 1, 1, false}}, 0, 10, 1.0), std::out_of_range);
}

}  // namespace
}  // namespace mwf::slam::graph
