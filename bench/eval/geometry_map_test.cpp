// Tests of the exact ground-truth map rasterised from world geometry.
#include <gtest/gtest.h>

#include <limits>
#include <string>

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

std::string RasterError(const world::Geometry& g, double resolution_m) {
  try {
    RasterizeGeometry(g, resolution_m);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// The fuzzer's world: a 4 m room plus an open wall far away. The cell count is checked in double
// before any int conversion, and the message names the world's file, its extent and the resolution.
TEST(GeometryMap, FarApartGeometryIsAClearErrorNotAnOverflow) {
  world::Geometry g;
  g.name = "room";
  g.file = "worlds/room.yaml";
  world::Wall room;
  room.points = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  room.closed = true;
  g.walls.push_back(room);
  world::Wall far;
  for (const double x : {1e6, 1e9, 1e30, 1e300}) {
    far.points = {{x, 0}, {x, 1}};
    g.walls.resize(1);
    g.walls.push_back(far);
    const std::string msg = RasterError(g, 0.02);
    EXPECT_NE(msg.find("worlds/room.yaml: the ground-truth map of world 'room' would have"), std::string::npos) << msg;
    EXPECT_NE(msg.find("at 0.02 m (at most 4e+08)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("spans [0, "), std::string::npos) << msg;
  }
  g.walls.resize(1);
  const RasterExtent e = GeometryRasterExtent(g, 0.02);
  EXPECT_NEAR(e.width, 5.0 / 0.02 + 1, 1);  // 4 m + 2 x 0.5 m margin
  EXPECT_EQ(RasterizeGeometry(g, 0.02).width, e.width);
  EXPECT_NE(RasterError(g, std::numeric_limits<double>::infinity()).find("positive finite"), std::string::npos);
  EXPECT_NE(RasterError(g, 1e-300).find("would have"), std::string::npos);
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
