#include "sim/scenario/geometry_loader.hpp"

#include <gtest/gtest.h>

#include "sim/scenario/test_util.hpp"

namespace mwf::world {
namespace {
using testing_util::ErrorOf;

Geometry Parse(const std::string& text) { return ParseGeometry(config::LoadString(text, "w.yaml")); }
std::string Err(const std::string& text) {
  return ErrorOf([&] { Parse(text); });
}

const char* kRoom = "walls:\n  - closed: true\n    points: [[0, 0], [10, 0], [10, 8], [0, 8], [0, 0]]\n";

TEST(GeometryLoader, ReadsEveryKind) {
  const Geometry g = Parse(std::string(kRoom) +
                           "solids:\n"
                           "  - name: cw\n    polygon: [[1, 1], [1, 2], [2, 2], [2, 1], [1, 1]]\n"  // clockwise
                           "  - name: box\n    box: {center: [5, 5], size_m: [2, 1]}\n"
                           "posts:\n  - {name: p, center: [8, 1], radius_m: 0.1}\n"
                           "chairs:\n  - {name: c, center: [3, 6], size_m: 0.4, leg_radius_m: 0.01, leg_inset_m: 0.02}\n"
                           "tables:\n  - {name: t, center: [7, 6], size_m: [1.2, 0.6], leg_radius_m: 0.03,"
                           " leg_inset_m: 0.05, legs_per_side: 3, heading_rad: 0}\n");
  EXPECT_EQ(g.name, "w");
  ASSERT_EQ(g.walls.size(), 1u);
  EXPECT_TRUE(g.walls[0].closed);
  EXPECT_EQ(g.walls[0].points.size(), 4u);  // closing repeat dropped
  EXPECT_EQ(g.walls[0].name, "walls[0]");
  ASSERT_EQ(g.solids.size(), 2u);
  EXPECT_EQ(g.solids[0].points.size(), 4u);
  EXPECT_EQ(g.solids[0].points[0], Eigen::Vector2d(2, 1));  // re-wound counter-clockwise
  EXPECT_EQ(g.solids[0].points[1], Eigen::Vector2d(2, 2));
  EXPECT_EQ(g.solids[1].points[0], Eigen::Vector2d(4, 4.5));
  EXPECT_EQ(g.solids[1].points[2], Eigen::Vector2d(6, 5.5));
  ASSERT_EQ(g.posts.size(), 1u + 4u + 6u);
  EXPECT_EQ(g.posts[1].name, "c/leg0");
  EXPECT_NEAR(g.posts[1].center.x(), 3 - 0.18, 1e-12);  // 0.4/2 - inset 0.02
  EXPECT_NEAR(g.posts[1].center.y(), 6 - 0.18, 1e-12);
  EXPECT_DOUBLE_EQ(g.posts[1].radius_m, 0.01);
  EXPECT_EQ(g.posts[10].name, "t/leg5");
  EXPECT_NEAR(g.posts[6].center.x(), 7.0, 1e-12);  // middle leg of the first long side
  EXPECT_NEAR(g.posts[6].center.y(), 6 - 0.25, 1e-12);
  EXPECT_NEAR(g.posts[10].center.x(), 7 + 0.55, 1e-12);
  EXPECT_NEAR(g.posts[10].center.y(), 6 + 0.25, 1e-12);
}

TEST(GeometryLoader, RotatedChairLegs) {
  const Geometry g = Parse(std::string(kRoom) + "chairs:\n  - {center: [5, 4], heading_rad: 1.5707963267948966}\n");
  ASSERT_EQ(g.posts.size(), 4u);
  EXPECT_EQ(g.posts[0].name, "chairs[0]/leg0");
  // Local (-0.207, -0.207) rotated by 90 degrees is (0.207, -0.207).
  EXPECT_NEAR(g.posts[0].center.x(), 5 + 0.207, 1e-12);
  EXPECT_NEAR(g.posts[0].center.y(), 4 - 0.207, 1e-12);
  EXPECT_DOUBLE_EQ(g.posts[0].radius_m, 0.013);
}

TEST(GeometryLoader, SyntaxErrorNamesLine) {
  const std::string e = Err("walls:\n  - closed: true\n    points: [[0, 0], [1, 0]\n");
  EXPECT_HAS(e, "w.yaml:");
  EXPECT_HAS(e, "YAML syntax error");
}

TEST(GeometryLoader, WrongTypeNamesKeyAndLine) {
  const std::string e = Err(std::string(kRoom) + "posts:\n  - {center: [1, 1], radius_m: thin}\n");
  EXPECT_HAS(e, "w.yaml:5:32");
  EXPECT_HAS(e, "key 'posts[0].radius_m': expected a number, got 'thin'");
}

TEST(GeometryLoader, BadPointNamesKey) {
  EXPECT_HAS(Err(std::string(kRoom) + "posts:\n  - {center: [1, 1, 2]}\n"),
             "w.yaml:5:14: key 'posts[0].center': expected a point [x, y] in metres, got a list of 3");
  EXPECT_HAS(Err(std::string(kRoom) + "posts:\n  - {center: [1, x]}\n"), "key 'posts[0].center[1]': expected a number, got 'x'");
}

TEST(GeometryLoader, UnknownAndDuplicateKeys) {
  EXPECT_HAS(Err(std::string(kRoom) + "posts:\n  - {center: [1, 1], radius: 0.1}\n"),
             "w.yaml:5:22: key 'posts[0].radius': unknown key; known keys here: center, name, radius_m");
  EXPECT_HAS(Err(std::string(kRoom) + "furniture: []\n"), "w.yaml:4:1: key 'furniture': unknown key");
  EXPECT_HAS(Err(std::string(kRoom) + "posts:\n  - center: [1, 1]\n    center: [2, 2]\n"),
             "w.yaml:6:5: duplicate key 'center'");
}

TEST(GeometryLoader, MissingRequiredKey) {
  EXPECT_HAS(Err(std::string(kRoom) + "posts:\n  - {radius_m: 0.1}\n"), "w.yaml:5:5: key 'posts[0].center': missing required key");
  EXPECT_HAS(Err(std::string(kRoom) + "tables:\n  - {center: [5, 5]}\n"), "key 'tables[0].size_m': missing required key");
}

TEST(GeometryLoader, NegativeAndZeroSizes) {
  EXPECT_HAS(Err(std::string(kRoom) + "solids:\n  - box: {center: [5, 5], size_m: [-1, 1]}\n"),
             "w.yaml:5:35: key 'solids[0].box.size_m': expected positive sizes [length, width] up to 1e5 m");
  EXPECT_HAS(Err(std::string(kRoom) + "posts:\n  - {center: [1, 1], radius_m: 0}\n"),
             "w.yaml:5:32: key 'posts[0].radius_m': expected a positive number up to 1e5 (metres), got '0'");
  EXPECT_HAS(Err(std::string(kRoom) + "chairs:\n  - {center: [5, 5], size_m: -0.4}\n"),
             "key 'chairs[0].size_m': expected positive sizes");
  EXPECT_HAS(Err(std::string(kRoom) + "chairs:\n  - {center: [5, 5], size_m: [0.4]}\n"),
             "w.yaml:5:30: key 'chairs[0].size_m': expected sizes [length, width] in metres or one number for a square, got a list");
  EXPECT_HAS(Err(std::string(kRoom) + "chairs:\n  - {center: [5, 5], leg_radius_m: -0.01}\n"),
             "key 'chairs[0].leg_radius_m': expected a positive number");
  EXPECT_HAS(Err(std::string(kRoom) + "chairs:\n  - {center: [5, 5], size_m: 0.02}\n"),
             "key 'chairs[0].size_m': expected a size larger than twice the leg inset");
  EXPECT_HAS(Err(std::string(kRoom) + "tables:\n  - {center: [5, 5], size_m: [1, 1], legs_per_side: 1}\n"),
             "key 'tables[0].legs_per_side': expected a whole number from 2 to 10");
}

// Far-away geometry (the fuzzer's open wall at x = 1e9 beside a 4 m room) is rejected where it is
// read, naming file:line:col and the coordinate's key, not after a whole run by the ground-truth raster.
TEST(GeometryLoader, CoordinatesAndSizesAreBounded) {
  const std::string room = "walls:\n  - closed: true\n    points: [[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]]\n";
  EXPECT_HAS(Err(room + "  - name: far_away\n    points: [[1e9, 0], [1e9, 1]]\n"),
             "w.yaml:5:15: key 'walls[1].points[0][0]': expected a coordinate in [-1e5, 1e5] m, got '1e9'");
  EXPECT_HAS(Err(room + "  - points: [[1, 1], [1, -100000.5]]\n"),
             "key 'walls[1].points[1][1]': expected a coordinate in [-1e5, 1e5] m, got '-100000.5'");
  EXPECT_HAS(Err(room + "solids:\n  - box: {center: [1e12, 1], size_m: 1}\n"),
             "key 'solids[0].box.center[0]': expected a coordinate in [-1e5, 1e5] m");
  EXPECT_HAS(Err("posts:\n  - {center: [0, 0], radius_m: 1e9}\n"),
             "key 'posts[0].radius_m': expected a positive number up to 1e5 (metres), got '1e9'");
  EXPECT_HAS(Err(room + "tables:\n  - {center: [2, 2], size_m: [1e300, 1]}\n"),
             "key 'tables[0].size_m': expected positive sizes [length, width] up to 1e5 m");
  // The bound itself is accepted.
  EXPECT_EQ(Err("walls:\n  - points: [[-1e5, 0], [1e5, 0]]\n"), "");
}

TEST(GeometryLoader, PolygonNeedsThreePoints) {
  EXPECT_HAS(Err(std::string(kRoom) + "solids:\n  - polygon: [[1, 1], [2, 1], [1, 1]]\n"),
             "w.yaml:5:14: key 'solids[0].polygon': polygon needs at least 3 distinct points (then the first repeated to close it), got 2");
  EXPECT_HAS(Err("walls:\n  - closed: true\n    points: [[0, 0], [1, 0], [0, 0]]\n"),
             "w.yaml:3:13: key 'walls[0].points': closed wall needs at least 3 distinct points");
  EXPECT_HAS(Err("walls:\n  - points: [[0, 0]]\n"), "key 'walls[0].points': an open wall needs at least 2 points");
}

TEST(GeometryLoader, UnclosedPolygonAndRing) {
  EXPECT_HAS(Err(std::string(kRoom) + "solids:\n  - polygon: [[1, 1], [2, 1], [2, 2]]\n"),
             "w.yaml:5:14: key 'solids[0].polygon': unclosed polygon: the last point [2, 2] must repeat the first point [1, 1]");
  EXPECT_HAS(Err("walls:\n  - closed: true\n    points: [[0, 0], [4, 0], [4, 3], [0, 3]]\n"),
             "w.yaml:3:13: key 'walls[0].points': unclosed closed wall: the last point [0, 3] must repeat the first point [0, 0]");
  EXPECT_HAS(Err("walls:\n  - points: [[0, 0], [4, 0], [4, 3], [0, 0]]\n"),
             "w.yaml:2:13: key 'walls[0].points': an open wall ends where it starts; write 'closed: true' for a ring");
}

TEST(GeometryLoader, SelfConsistency) {
  EXPECT_HAS(Err(std::string(kRoom) + "solids:\n  - polygon: [[1, 1], [3, 2], [3, 1], [1, 2.5], [1, 1]]\n"),
             "key 'solids[0].polygon': polygon crosses itself: edge 0 meets edge 2");
  EXPECT_HAS(Err(std::string(kRoom) + "solids:\n  - polygon: [[1, 1], [2, 1], [3, 1], [1, 1]]\n"),
             "polygon has zero area");
  EXPECT_HAS(Err("walls:\n  - points: [[0, 0], [4, 0], [4, 0], [4, 3]]\n"),
             "key 'walls[0].points': points 1 and 2 coincide at [4, 0] (zero-length segment)");
  EXPECT_HAS(Err(std::string(kRoom) + "solids:\n  - box: {center: [5, 5], size_m: 1}\n    polygon: [[1, 1], [2, 1], [2, 2], [1, 1]]\n"),
             "a solid needs exactly one of 'polygon' or 'box'");
  EXPECT_HAS(Err(std::string(kRoom) + "posts:\n  - {center: [5, 5], radius_m: 0.1}\n  - {name: q, center: [5.15, 5], radius_m: 0.1}\n"),
             "w.yaml:6:5: key 'posts[1]': q overlaps posts[0]");
  EXPECT_HAS(Err(std::string(kRoom) + "solids:\n  - {name: cab, box: {center: [5, 5], size_m: 1}}\nchairs:\n  - {name: c, center: [5.6, 5]}\n"),
             "w.yaml:7:5: key 'chairs[0]': c/leg0 at [5.393, 4.793] overlaps solid 'cab'");
  EXPECT_HAS(Err(std::string(kRoom) + "posts:\n  - {center: [0.01, 5], radius_m: 0.05}\n"), "overlaps wall 'walls[0]'");
  EXPECT_HAS(Err(std::string(kRoom) + "posts:\n  - {name: out, center: [12, 5]}\n"),
             "w.yaml:5:5: key 'posts[0]': out at [12, 5] lies outside the world's outer wall");
  EXPECT_HAS(Err(std::string(kRoom) + "solids:\n  - {name: a, box: {center: [5, 5], size_m: 1}}\n  - {name: a, box: {center: [2, 2], size_m: 1}}\n"),
             "w.yaml:6:5: key 'solids[1]': name 'a' is already used by solids[0]");
  EXPECT_HAS(Err("name: empty\n"), "w.yaml: a world needs at least one of");
}

TEST(GeometryLoader, MissingFile) {
  EXPECT_HAS(ErrorOf([] { LoadGeometry("/nonexistent/world.yaml"); }), "/nonexistent/world.yaml: cannot open file");
}

}  // namespace
}  // namespace mwf::world
