#include "core/slam/graph/range_data.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace mwf::slam::graph {
namespace {

TEST(GraphRangeData, RangeLimitsAndMisses) {
  LaserScan s;
  s.angle_min = 0.0;
  s.angle_increment = M_PI / 2;
  s.angle_max = 3 * M_PI / 2;
  s.range_min = 0.05;
  s.range_max = 40.0;
  s.ranges = {1.0f, 0.07f, 35.0f, std::numeric_limits<float>::quiet_NaN()};
  PreprocessConfig c;
  c.min_range_m = 0.1;
  c.max_range_m = 30.0;
  c.missing_data_ray_length_m = 5.0;
  const RangeData d = ScanToRangeData(s, Pose2{0.5, 0.0, 0.0}, c);
  ASSERT_EQ(d.returns.size(), 1u);  // 0.07 is below min_range, 35 beyond max_range
  EXPECT_NEAR(d.returns[0].x(), 1.5, 1e-9);
  ASSERT_EQ(d.misses.size(), 2u);  // 35 m beam and the NaN beam, both at 5 m
  EXPECT_NEAR(d.misses[0].x(), 0.5 - 5.0, 1e-9);
  EXPECT_NEAR(d.misses[1].y(), -5.0, 1e-9);
  EXPECT_NEAR(d.origin.x(), 0.5, 1e-12);
  c.missing_data_ray_length_m = 0.0;
  EXPECT_TRUE(ScanToRangeData(s, Pose2{}, c).misses.empty());
}

TEST(GraphRangeData, VoxelFilterKeepsFirstPointPerVoxel) {
  const PointCloud in = {{0.01, 0.01}, {0.09, 0.02}, {0.11, 0.0}, {-0.01, 0.0}, {0.05, 0.05}};
  const PointCloud out = VoxelFilter(in, 0.1);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0], in[0]);
  EXPECT_EQ(out[1], in[2]);
  EXPECT_EQ(out[2], in[3]);
  EXPECT_EQ(VoxelFilter(in, 0.0).size(), in.size());
}

TEST(GraphRangeData, AdaptiveVoxelFilterShrinksUntilEnoughPoints) {
  PointCloud line;
  for (int i = 0; i < 100; ++i) line.push_back({0.01 * i + 0.005, 0.0});  // 1 m of points 1 cm apart
  line.push_back({100.0, 0.0});                                            // beyond max range: dropped
  // max_length 0.5 keeps 2 points; at least 20 are wanted, so the voxel shrinks to ≤ 0.05 m.
  const PointCloud out = AdaptiveVoxelFilter(line, 0.5, 20, 10.0);
  EXPECT_GE(out.size(), 20u);
  EXPECT_LE(out.size(), 30u);  // not much smaller than needed (binary search to a 1.1 ratio)
  for (const auto& p : out) EXPECT_LT(p.x(), 10.0);
  // Small clouds pass unfiltered; large voxels suffice when they leave enough.
  EXPECT_EQ(AdaptiveVoxelFilter(line, 0.5, 200, 10.0).size(), 100u);
  EXPECT_EQ(AdaptiveVoxelFilter(line, 0.5, 2, 10.0).size(), 2u);
}

}  // namespace
}  // namespace mwf::slam::graph
