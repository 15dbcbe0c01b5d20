#include "core/perception/cluster_features.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/perception/test_scans.hpp"

namespace mwf::perception {
namespace {

Cluster FromPoints(const std::vector<Eigen::Vector2d>& pts, int first_beam = 10) {
  Cluster c;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    c.beams.push_back(first_beam + static_cast<int>(i));
    c.points.push_back(pts[i]);
  }
  return c;
}

LaserScan Background() { return testing::MakeScan(100, -0.5, 0.01, 31.0f); }

TEST(ClusterFeaturesTest, ThreeCollinearPointsByHand) {
  const Cluster c = FromPoints({{0, 0}, {1, 0}, {2, 0}});
  const FeatureVector f = ComputeFeatures(c, Background());
  EXPECT_FLOAT_EQ(f[0], 3.f);
  EXPECT_FLOAT_EQ(f[1], 1.f);                 // sqrt((1 + 0 + 1) / 2)
  EXPECT_FLOAT_EQ(f[2], 2.f / 3.f);           // median (1, 0)
  EXPECT_FLOAT_EQ(f[3], 2.f);                 // width
  EXPECT_NEAR(f[4], 0.f, 1e-9);               // linearity
  EXPECT_NEAR(f[5], 0.f, 1e-9);               // circularity = linearity for a degenerate fit
  EXPECT_FLOAT_EQ(f[6], static_cast<float>(kMaxRadius));
  EXPECT_FLOAT_EQ(f[7], 2.f);                 // boundary length
  EXPECT_FLOAT_EQ(f[8], 0.f);                 // equal segments
  EXPECT_FLOAT_EQ(f[9], 0.f);                 // no curvature
  EXPECT_NEAR(f[10], M_PI, 1e-6);             // straight angle
  EXPECT_NEAR(f[11], M_PI, 1e-6);
  EXPECT_NEAR(f[12], 0.f, 1e-6);
  EXPECT_FLOAT_EQ(f[13], 1.f);                // |median|
  EXPECT_FLOAT_EQ(f[14], 1.f / 3.f);
}

TEST(ClusterFeaturesTest, StraightLine) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 11; ++i) pts.emplace_back(1.5, -0.05 + 0.01 * i);
  const FeatureVector f = ComputeFeatures(FromPoints(pts), Background());
  EXPECT_NEAR(f[3], 0.1, 1e-6);   // width exact
  EXPECT_NEAR(f[4], 0.0, 1e-9);   // linearity ≈ 0
  EXPECT_NEAR(f[7], 0.1, 1e-6);
  EXPECT_NEAR(f[8], 0.0, 1e-6);
  EXPECT_NEAR(f[9], 0.0, 1e-6);
  EXPECT_NEAR(f[10], M_PI, 1e-5);
  EXPECT_NEAR(f[11], M_PI, 1e-5);
  EXPECT_NEAR(f[12], 0.0, 1e-4);
  EXPECT_GT(f[6], 50.f);          // radius of a line: at the cap or huge
}

TEST(ClusterFeaturesTest, CircleArcFacingTheLaser) {
  // 9 points on the near side of a circle of radius 0.06 m centred at (2, 0), φ from π+Δ to π−Δ.
  const double r = 0.06, delta = 0.8, cx = 2.0;
  const int n = 9;
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < n; ++i) {
    const double phi = M_PI + delta - 2.0 * delta * i / (n - 1);
    pts.emplace_back(cx + r * std::cos(phi), r * std::sin(phi));
  }
  const FeatureVector f = ComputeFeatures(FromPoints(pts), Background());
  EXPECT_NEAR(f[6], r, 1e-6);                  // radius
  EXPECT_NEAR(f[5], 0.0, 1e-10);               // circularity
  EXPECT_GT(f[4], 1e-5);                        // not linear
  EXPECT_NEAR(f[3], 2.0 * r * std::sin(delta), 1e-6);  // chord
  const double step = 2.0 * delta / (n - 1);
  EXPECT_NEAR(f[7], (n - 1) * 2.0 * r * std::sin(step / 2.0), 1e-6);  // boundary length
  EXPECT_NEAR(f[8], 0.0, 1e-6);
  EXPECT_NEAR(f[9], 1.0 / r, 1e-3);            // Menger curvature of points on a circle
  EXPECT_NEAR(f[10], M_PI + step, 1e-4);       // π + step (convex toward the laser)
  EXPECT_NEAR(f[11], M_PI + delta, 1e-5);      // inscribed angle theorem: constant π + Δ
  EXPECT_NEAR(f[12], 0.0, 1e-4);
}

TEST(ClusterFeaturesTest, OcclusionFlags) {
  LaserScan s = testing::MakeScan(10, 0.0, 0.01, 1.0f);
  s.ranges[2] = 2.0f;                // farther neighbour before the cluster: not occluded
  s.ranges[6] = 0.5f;                // nearer neighbour after: occluded
  Cluster c;
  for (int b = 3; b <= 5; ++b) {
    c.beams.push_back(b);
    c.points.push_back(s.Point(static_cast<std::size_t>(b)));
  }
  FeatureVector f = ComputeFeatures(c, s);
  EXPECT_EQ(f[15], 1.f);
  EXPECT_EQ(f[16], 0.f);
  s.ranges[6] = std::numeric_limits<float>::quiet_NaN();  // no-return neighbour counts as occluded
  s.ranges[2] = 0.9f;
  f = ComputeFeatures(c, s);
  EXPECT_EQ(f[15], 1.f);
  EXPECT_EQ(f[16], 1.f);
  s.ranges[6] = 3.0f;
  EXPECT_EQ(ComputeFeatures(c, s)[15], 0.f);
  // A cluster at the scan's first beam: nothing before it → occluded.
  Cluster edge;
  for (int b = 0; b < 2; ++b) {
    edge.beams.push_back(b);
    edge.points.push_back(s.Point(static_cast<std::size_t>(b)));
  }
  EXPECT_EQ(ComputeFeatures(edge, s)[16], 1.f);
}

TEST(ClusterFeaturesTest, DegenerateClustersAreFinite) {
  const LaserScan s = Background();
  for (const auto& pts : std::vector<std::vector<Eigen::Vector2d>>{
           {}, {{1, 1}}, {{1, 1}, {1, 1}}, {{1, 1}, {1, 1}, {1, 1}}, {{1, 0}, {1, 0}, {1.1, 0}, {1.1, 0}}}) {
    const FeatureVector f = ComputeFeatures(FromPoints(pts), s);
    for (int k = 0; k < kNumFeatures; ++k) EXPECT_TRUE(std::isfinite(f[static_cast<std::size_t>(k)])) << k;
  }
  EXPECT_EQ(FeatureNames().size(), static_cast<std::size_t>(kNumFeatures));
}

}  // namespace
}  // namespace mwf::perception
