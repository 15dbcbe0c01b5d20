// Static geometry of a simulated world (metres, world frame). Produced by the world loader
// (geometry_loader.hpp, from worlds/*.yaml), consumed by the simulator (sim/) and by evaluation
// (exact ground-truth maps) and rendering in bench/.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace mwf::world {

// Largest coordinate magnitude (|x|, |y|) and size (a length, width or radius) the loaders accept,
// in metres (worlds/README.md). Far beyond any indoor world, small enough that grids, renderings and
// the simulator's float physics over the world's extent stay representable.
inline constexpr double kMaxCoordinateM = 1e5;

// A wall: line segments joining consecutive points, seen from both sides; closed joins last to first.
struct Wall {
  std::vector<Eigen::Vector2d> points;
  bool closed = false;
  std::string name;  // for messages and labels; the loader names unnamed walls "walls[i]"
};

// A solid obstacle reaching the laser's height (cabinet, pillar, platform edge): a simple closed
// polygon, counter-clockwise, at least 3 points, the first point not repeated at the end.
struct Solid {
  std::string name;
  std::vector<Eigen::Vector2d> points;
};

// A thin vertical post (a chair or table leg) of radius radius_m: at laser height it is all of the
// furniture the scanner sees, and exactly the clutter that fools a leg detector.
struct Post {
  std::string name;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius_m = 0.015;
};

struct Geometry {
  std::string name;
  std::string file;  // where it was loaded from (for messages)
  std::vector<Wall> walls;
  std::vector<Solid> solids;
  std::vector<Post> posts;
};

}  // namespace mwf::world
