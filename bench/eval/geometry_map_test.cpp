// Tests of the exact ground-truth map rasterised from world geometry.
#include <gtest/gtest.h>

#include "bench/eval/geometry_map.hpp"

namespace mwf::eval {
namespace {

TEST(GeometryMap, BoxRoomWallsAreOccupiedCells) {
  world::Geometry g;
  world::Wall w;
  w.points = {{0.05, 0.05}, {1.05, 0.05}, {1.05, 0.55}, {0.05, 0.55}};  // cell centres at res 0.1
  w.closed = true;
  g.walls.push_back(w);
  const OccupancyGrid m = RasterizeGeometry(g, 0.1, 0.0);
  EXPECT_DOUBLE_EQ(m.origin.x, 0.0);
  EXPECT_DOUBLE_EQ(m.origin.y, 0.0);
  int occupied = 0;
  for (float c : m.cells) occupied += c == 1.0f;
  EXPECT_EQ(occupied, 2 * 11 + 2 * 4);  // 11 cells along x, 6 along y, corners once
  EXPECT_EQ(m.at(0, 0), 1.0f);
  EXPECT_EQ(m.at(10, 5), 1.0f);
  EXPECT_EQ(m.at(5, 2), 0.0f);  // inside the room: free
}

TEST(GeometryMap, SolidsHaveUnknownInsidesAndPostsOccupyTheirCell) {
  world::Geometry g;
  world::Solid s;
  s.points = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  g.solids.push_back(s);
  world::Post p;
  p.center = {2.01, 0.51};
  p.radius_m = 0.015;
  g.posts.push_back(p);
  const OccupancyGrid m = RasterizeGeometry(g, 0.02, 0.1);
  const auto inside = m.WorldToCell({0.5, 0.5});
  ASSERT_TRUE(inside);
  EXPECT_EQ(m.at(inside->x(), inside->y()), OccupancyGrid::kUnknown);
  const auto edge = m.WorldToCell({0.5, 0.001});
  EXPECT_EQ(m.at(edge->x(), edge->y()), 1.0f);
  const auto post = m.WorldToCell({2.01 - 0.015 + 1e-6, 0.51});  // the post's surface
  EXPECT_EQ(m.at(post->x(), post->y()), 1.0f);
  const auto beside = m.WorldToCell({2.07, 0.51});
  EXPECT_EQ(m.at(beside->x(), beside->y()), 0.0f);
}

TEST(GeometryMap, BadInputIsAClearError) {
  EXPECT_THROW(RasterizeGeometry(world::Geometry{}, 0.02), std::invalid_argument);
  world::Geometry g;
  world::Wall w;
  w.points = {{0, 0}, {1, 0}};
  g.walls.push_back(w);
  EXPECT_THROW(RasterizeGeometry(g, 0.0), std::invalid_argument);
}

// A room with a cabinet against its wall: the wall behind the cabinet and the cabinet's back are
// never visible from inside; everything else is kept.
TEST(VisibleSurfaces, DropsSurfacesNoLaserCanSee) {
  world::Geometry g;
  g.walls.push_back({{{0, 0}, {4, 0}, {4, 3}, {0, 3}}, true, "room"});
  g.solids.push_back({"cabinet", {{1, 2.5}, {2, 2.5}, {2, 3}, {1, 3}}});
  const OccupancyGrid exact = RasterizeGeometry(g, 0.05, 0.2);
  const OccupancyGrid vis = VisibleSurfaces(exact, {0.5, 0.5});
  auto occupied = [](const OccupancyGrid& m, const Eigen::Vector2d& p) {
    const auto c = m.WorldToCell(p);
    return c && m.at(c->x(), c->y()) >= 0.65f;
  };
  EXPECT_TRUE(occupied(exact, {1.5, 3.0}));   // wall behind the cabinet: in the exact map...
  EXPECT_FALSE(occupied(vis, {1.5, 3.0}));    // ...but nobody can see it
  EXPECT_TRUE(occupied(vis, {1.5, 2.5}));     // the cabinet's front
  EXPECT_TRUE(occupied(vis, {3.0, 3.0}));     // the rest of that wall
  EXPECT_TRUE(occupied(vis, {0.0, 1.5}));
  EXPECT_THROW(VisibleSurfaces(exact, {1.5, 2.8}), std::invalid_argument);  // seed inside the cabinet
}

}  // namespace
}  // namespace mwf::eval
