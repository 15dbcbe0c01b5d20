// Test helper: a polygonal room, exact laser scans of it (ray–segment intersection) and a noisy
// odometry path, for the RBPF tests and benchmarks. Not used by the filter itself.
#pragma once

#include <cmath>
#include <vector>

#include "core/slam/grid/tiled_grid.hpp"
#include "core/slam/rbpf/scan_matcher.hpp"
#include "core/slam/testing/segment_world.hpp"

namespace mwf::slam::rbpf::testing {

using slam::testing::CastRay;
using slam::testing::Segment;
using slam::testing::SimulateScan;

// An L-shaped 10 m × 8 m room with a pillar and a box, so no pose is ambiguous.
inline std::vector<Segment> AsymmetricRoom() {
  const std::vector<Eigen::Vector2d> outline = {{0, 0}, {10, 0}, {10, 5}, {6, 5}, {6, 8}, {0, 8}};
  std::vector<Segment> s;
  for (std::size_t i = 0; i < outline.size(); ++i) s.push_back({outline[i], outline[(i + 1) % outline.size()]});
  const std::vector<Eigen::Vector2d> pillar = {{3, 3}, {3.6, 3}, {3.6, 3.4}, {3, 3.4}};
  const std::vector<Eigen::Vector2d> box = {{7.5, 1.2}, {8.7, 1.2}, {8.7, 2.0}, {7.5, 2.0}};
  for (const auto* poly : {&pillar, &box})
    for (std::size_t i = 0; i < poly->size(); ++i) s.push_back({(*poly)[i], (*poly)[(i + 1) % poly->size()]});
  s.push_back({{1.0, 6.0}, {2.5, 7.0}});  // a slanted shelf
  return s;
}

// Every valid beam of `s` as matcher input (end points and unit directions in the laser frame).
inline MatchBeams BeamsOf(const LaserScan& s) {
  MatchBeams b;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.IsValid(i)) continue;
    const Eigen::Vector2d d(std::cos(s.Angle(i)), std::sin(s.Angle(i)));
    b.points.push_back(d * s.ranges[i]);
    b.dirs.push_back(d);
  }
  return b;
}

// Inserts every valid beam of `s`, taken at laser pose `laser`, as a hit.
inline void InsertScan(grid::LogOddsGrid& map, const LaserScan& s, const Pose2& laser) {
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.IsValid(i)) map.InsertBeam(laser.Translation(), laser.Transform(s.Point(i)), true);
}

// A map of the room from three 1081-beam scans and the beams of a fourth scan taken at `truth`: the
// matcher's test and benchmark case.
struct RoomMatchCase {
  grid::LogOddsGrid map;
  MatchBeams beams;
  Pose2 truth{4.0, 3.8, 0.4};
};
inline RoomMatchCase MakeRoomMatchCase(double resolution_m = 0.02) {
  grid::GridConfig g;
  g.resolution_m = resolution_m;
  RoomMatchCase c{grid::LogOddsGrid(g), {}};
  const auto room = AsymmetricRoom();
  for (const Pose2& p : {Pose2{2.0, 2.0, 0.3}, Pose2{5.0, 2.5, 1.8}, Pose2{3.0, 6.0, -0.7}})
    InsertScan(c.map, SimulateScan(room, p, 1081, 1.5 * M_PI, 30.0), p);
  c.beams = BeamsOf(SimulateScan(room, c.truth, 1081, 1.5 * M_PI, 30.0));
  return c;
}

}  // namespace mwf::slam::rbpf::testing
