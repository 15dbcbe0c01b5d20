#include "sim/scenario/geometry_query.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mwf::world {
namespace {

Geometry Box() {
  Geometry g;
  g.walls.push_back({{{0, 0}, {10, 0}, {10, 5}, {0, 5}}, true, "outer"});
  g.solids.push_back({"cab", {{2, 2}, {3, 2}, {3, 3}, {2, 3}}});
  g.posts.push_back({"leg", {7, 2}, 0.1});
  return g;
}

TEST(GeometryQuery, Distances) {
  EXPECT_DOUBLE_EQ(PointSegmentDistance({1, 1}, {0, 0}, {2, 0}), 1.0);
  EXPECT_DOUBLE_EQ(PointSegmentDistance({3, 1}, {0, 0}, {2, 0}), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(SegmentSegmentDistance({0, 0}, {2, 2}, {0, 2}, {2, 0}), 0.0);
  EXPECT_DOUBLE_EQ(SegmentSegmentDistance({0, 0}, {1, 0}, {0, 1}, {1, 1}), 1.0);
  EXPECT_DOUBLE_EQ(SignedArea({{0, 0}, {2, 0}, {2, 1}, {0, 1}}), 2.0);
}

TEST(GeometryQuery, NearestObstacle) {
  const Geometry g = Box();
  Obstacle o = NearestObstacle(g, {2.5, 2.5});
  EXPECT_EQ(o.kind, "solid");
  EXPECT_DOUBLE_EQ(o.distance_m, -0.5);
  o = NearestObstacle(g, {7, 2.5});
  EXPECT_EQ(o.name, "leg");
  EXPECT_NEAR(o.distance_m, 0.4, 1e-12);
  o = NearestObstacle(g, {5, 4.8});
  EXPECT_EQ(o.name, "outer");
  EXPECT_NEAR(o.distance_m, 0.2, 1e-12);
  o = NearestObstacleToSegment(g, {1, 2.5}, {4, 2.5});
  EXPECT_EQ(o.name, "cab");
  EXPECT_EQ(o.distance_m, 0.0);
}

TEST(GeometryQuery, InsideWorld) {
  const Geometry g = Box();
  EXPECT_TRUE(InsideWorld(g, {5, 1}));
  EXPECT_FALSE(InsideWorld(g, {11, 1}));
  Geometry open;
  open.walls.push_back({{{0, 0}, {4, 0}}, false, "w"});
  open.posts.push_back({"p", {2, 3}, 0.5});
  EXPECT_TRUE(InsideWorld(open, {1, 3.4}));
  EXPECT_FALSE(InsideWorld(open, {1, 3.6}));
}

TEST(GeometryQuery, FootprintCollision) {
  const Geometry g = Box();
  // 0.552 x 0.520 footprint at (7, 2.5) facing east: its south edge is at 2.24, the leg reaches 2.1.
  Obstacle o = FootprintCollision(g, {7, 2.5, 0}, 0.552, 0.520);
  EXPECT_EQ(o.name, "leg");
  EXPECT_NEAR(o.distance_m, 0.14, 1e-12);
  // Turned by 90 degrees the footprint reaches 0.276 south, down to 2.224.
  o = FootprintCollision(g, {7, 2.5, M_PI / 2}, 0.552, 0.520);
  EXPECT_NEAR(o.distance_m, 0.124, 1e-12);
  o = FootprintCollision(g, {7, 2.3, 0}, 0.552, 0.520);  // leg inside the footprint
  EXPECT_LE(o.distance_m, 0.0);
  o = FootprintCollision(g, {2.5, 3.1, 0}, 0.552, 0.520);
  EXPECT_EQ(o.name, "cab");
  EXPECT_EQ(o.distance_m, 0.0);
  o = FootprintCollision(g, {0.2, 2.5, 0}, 0.552, 0.520);
  EXPECT_EQ(o.name, "outer");
  EXPECT_EQ(o.distance_m, 0.0);
}

}  // namespace
}  // namespace mwf::world
