// Tests of ADNN: registration recovers known rigid transforms, exact distances of shifted copies,
// the reverse direction's ghost detection.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "bench/eval/adnn.hpp"
#include "bench/eval/geometry_map.hpp"

namespace mwf::eval {
namespace {

// An asymmetric room (an L with a post and a cabinet) so that registration has one right answer.
world::Geometry LRoom(const Pose2& t = {}) {
  world::Geometry g;
  world::Wall w;
  for (const Eigen::Vector2d& p : std::vector<Eigen::Vector2d>{{0, 0}, {8, 0}, {8, 3}, {3, 3}, {3, 6}, {0, 6}})
    w.points.push_back(t.Transform(p));
  w.closed = true;
  g.walls.push_back(w);
  world::Solid s;
  for (const Eigen::Vector2d& p : std::vector<Eigen::Vector2d>{{5, 1}, {6, 1}, {6, 1.5}, {5, 1.5}}) s.points.push_back(t.Transform(p));
  g.solids.push_back(s);
  world::Post post;
  post.center = t.Transform(Eigen::Vector2d(1.0, 4.5));
  post.radius_m = 0.1;
  g.posts.push_back(post);
  return g;
}

Points Apply(const Pose2& t, const Points& pts) {
  Points out;
  for (const auto& p : pts) out.push_back(t.Transform(p));
  return out;
}

void ExpectPoseNear(const Pose2& a, const Pose2& b, double tol_m, double tol_rad) {
  EXPECT_NEAR(a.x, b.x, tol_m);
  EXPECT_NEAR(a.y, b.y, tol_m);
  EXPECT_NEAR(WrapAngle(a.theta - b.theta), 0.0, tol_rad);
}

class RecoverTransform : public ::testing::TestWithParam<Pose2> {};

TEST_P(RecoverTransform, PcaPlusIcpRecoversRigidTransformOfPoints) {
  const Points gt = OccupiedPoints(RasterizeGeometry(LRoom(), 0.05));
  const Pose2 a = GetParam();  // the estimate is the ground truth moved by a
  const Points est = Apply(a, gt);
  const AdnnResult r = ComputeAdnn(gt, est);
  ExpectPoseNear(r.est_to_gt, a.Inverse(), 1e-6, 1e-6);
  EXPECT_NEAR(r.gt_to_est_m, 0.0, 1e-6);
  EXPECT_NEAR(r.est_to_gt_m, 0.0, 1e-6);
}

TEST_P(RecoverTransform, RegistrationOfRasterisedMapsIsWithinACell) {
  // The estimate is the same world rasterised after moving it: a different cell sampling.
  const Pose2 a = GetParam();
  const OccupancyGrid gt = RasterizeGeometry(LRoom(), 0.02);
  const OccupancyGrid est = RasterizeGeometry(LRoom(a), 0.02);
  const AdnnResult r = ComputeAdnn(gt, est);
  ExpectPoseNear(r.est_to_gt, a.Inverse(), 0.02, 0.003);
  EXPECT_LT(r.gt_to_est_m, 0.01);
  EXPECT_LT(r.est_to_gt_m, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Transforms, RecoverTransform,
                         ::testing::Values(Pose2{1.5, -0.7, 0.3}, Pose2{-2.0, 4.0, -1.2}, Pose2{0.4, 0.2, 3.12},
                                           Pose2{3.0, -1.0, -3.1}, Pose2{0.0, 0.0, M_PI}));

TEST(Adnn, ExtraStartRescuesASymmetricRoom) {
  // A square room with a single post: PCA axes are arbitrary; a start near the truth finds it.
  world::Geometry g;
  world::Wall w;
  w.points = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  w.closed = true;
  g.walls.push_back(w);
  world::Post p;
  p.center = {1.0, 3.0};
  p.radius_m = 0.2;
  g.posts.push_back(p);
  const Points gt = OccupiedPoints(RasterizeGeometry(g, 0.05));
  const Pose2 a{2.0, 1.0, 1.2};
  const Points est = Apply(a, gt);
  AdnnConfig c;
  c.extra_starts = {Pose2{-1.0, -1.0, -1.1}};
  const AdnnResult r = ComputeAdnn(gt, est, c);
  ExpectPoseNear(r.est_to_gt, a.Inverse(), 1e-6, 1e-6);
  EXPECT_NEAR(r.gt_to_est_m, 0.0, 1e-6);
}

TEST(Adnn, MapAgainstItselfIsZero) {
  const OccupancyGrid g = RasterizeGeometry(LRoom(), 0.02);
  const AdnnResult r = ComputeAdnn(g, g);
  EXPECT_EQ(r.gt_to_est_m, 0.0);
  EXPECT_EQ(r.est_to_gt_m, 0.0);
  EXPECT_EQ(r.gt_points, r.est_points);
  EXPECT_GT(r.gt_points, 1000u);
}

// Vertical walls ≥ 0.4 m apart (unevenly, so no half turn maps them onto themselves); a copy
// shifted by k cells in x puts every point's nearest neighbour exactly k cells away.
TEST(Adnn, ShiftedCopyWithoutRegistrationEqualsTheShift) {
  const double res = 0.02;
  OccupancyGrid gt(res, Pose2{0, 0, 0}, 300, 100);
  for (int iy = 0; iy < 100; ++iy)
    for (int ix : {20, 60, 130, 150, 250}) gt.at(ix, iy) = 1.0f;
  for (int k : {1, 3, 7}) {
    OccupancyGrid est = gt;
    std::fill(est.cells.begin(), est.cells.end(), 0.0f);
    for (int iy = 0; iy < 100; ++iy)
      for (int ix = 0; ix + k < 300; ++ix) est.at(ix + k, iy) = gt.at(ix, iy);
    AdnnConfig c;
    c.register_maps = false;
    const AdnnResult r = ComputeAdnn(gt, est, c);
    EXPECT_NEAR(r.gt_to_est_m, k * res, 1e-12) << k;
    EXPECT_NEAR(r.est_to_gt_m, k * res, 1e-12) << k;
    // With registration the shift is found and removed.
    const AdnnResult reg = ComputeAdnn(gt, est);
    EXPECT_NEAR(reg.gt_to_est_m, 0.0, 1e-9) << k;
    EXPECT_NEAR(reg.est_to_gt.x, -k * res, 1e-9) << k;
  }
}

TEST(Adnn, ReverseDirectionCatchesGhostPoints) {
  Points gt, est;
  for (int i = 0; i < 50; ++i) gt.push_back({0.0, 0.02 * i});
  est = gt;
  for (int i = 0; i < 10; ++i) est.push_back({0.5, 0.1 + 0.02 * i});  // a "person" left in the map
  AdnnConfig c;
  c.register_maps = false;
  const AdnnResult r = ComputeAdnn(gt, est, c);
  EXPECT_EQ(r.gt_to_est_m, 0.0);
  EXPECT_NEAR(r.est_to_gt_m, 10 * 0.5 / 60.0, 1e-12);
  EXPECT_EQ(r.est_points, 60u);
}

TEST(Adnn, PcaCandidatesDifferByHalfTurnAndMatchCentroids) {
  const Points gt = OccupiedPoints(RasterizeGeometry(LRoom(), 0.05));
  const Points est = Apply(Pose2{1, 2, 0.5}, gt);
  const auto c = PcaCandidates(gt, est);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(std::abs(WrapAngle(c[0].theta - c[1].theta)), M_PI, 1e-12);
  EXPECT_NEAR(std::min(std::abs(WrapAngle(c[0].theta + 0.5)), std::abs(WrapAngle(c[1].theta + 0.5))), 0.0, 1e-9);
}

TEST(Adnn, OccupiedThresholdIsAParameter) {
  OccupancyGrid g(0.1, Pose2{0, 0, 0}, 3, 1);
  g.at(0, 0) = 0.65f;
  g.at(1, 0) = 0.6f;
  g.at(2, 0) = -1.0f;
  EXPECT_EQ(OccupiedPoints(g).size(), 1u);
  EXPECT_EQ(OccupiedPoints(g, 0.5).size(), 2u);
  EXPECT_NEAR(OccupiedPoints(g)[0].x(), 0.05, 1e-12);
}

TEST(Adnn, EmptyMapsAreAClearError) {
  OccupancyGrid empty(0.1, Pose2{}, 3, 3);
  const OccupancyGrid g = RasterizeGeometry(LRoom(), 0.05);
  EXPECT_THROW(ComputeAdnn(empty, g), std::invalid_argument);
  EXPECT_THROW(ComputeAdnn(g, empty), std::invalid_argument);
}

TEST(Adnn, JsonHasCentimetres) {
  AdnnResult r;
  r.gt_to_est_m = 0.0612;
  r.est_to_gt_m = 0.8;
  r.icp_residual_m = std::numeric_limits<double>::quiet_NaN();  // ICP found no pairs
  const nlohmann::ordered_json j = AdnnToJson(r);
  EXPECT_EQ(j.at("adnn_cm"), 6.12) << j;
  EXPECT_EQ(j.at("adnn_reverse_cm"), 80.0) << j;
  EXPECT_EQ(j.at("icp_residual_cm"), -1.0) << j;
  EXPECT_EQ(j.begin().key(), "adnn_cm");  // the keys in the order of the header's list
  EXPECT_EQ(j.at("est_to_gt").at("theta"), 0.0) << j;
}

}  // namespace
}  // namespace mwf::eval
