// Geometric queries on a world: distances to static structure, point-in-solid, inside the world,
// robot footprint clearance. Used by the scenario validator; usable by anyone (e.g. evaluation).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/types/pose2.hpp"
#include "sim/scenario/geometry.hpp"

namespace mwf::world {

// What a query found nearest: kind ("wall", "solid", "post"), its name and the distance (m; 0 or
// negative inside a solid or post).
struct Obstacle {
  std::string kind;
  std::string name;
  double distance_m = 0.0;
};

// Distance from p to segment ab.
double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
// Minimum distance between segments ab and cd (0 when they cross).
double SegmentSegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                              const Eigen::Vector2d& d);
// Even-odd point-in-polygon test (polygon given without a repeated closing point).
bool InsidePolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon);
// Signed area (m^2; positive for counter-clockwise).
double SignedArea(const std::vector<Eigen::Vector2d>& polygon);

// The nearest static obstacle to point p (distance <= 0 when p is inside a solid or post).
// Returns distance_m = +infinity for an empty world.
Obstacle NearestObstacle(const Geometry& g, const Eigen::Vector2d& p);
// The nearest static obstacle to segment ab (distance 0 if ab crosses a wall or enters a solid).
Obstacle NearestObstacleToSegment(const Geometry& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
// The world's interior: inside its outer boundary, the closed wall enclosing the largest area; a
// world without closed walls is bounded by the bounding box of all its geometry.
bool InsideWorld(const Geometry& g, const Eigen::Vector2d& p);
// Corners of a length x width rectangle centred at pose (x along the heading), counter-clockwise.
std::vector<Eigen::Vector2d> FootprintCorners(const Pose2& pose, double length_m, double width_m);
// The first obstacle that a length x width footprint at pose overlaps or that lies inside it
// (distance_m = clearance, <= 0 on contact); distance +infinity when it is free.
Obstacle FootprintCollision(const Geometry& g, const Pose2& pose, double length_m, double width_m);

}  // namespace mwf::world
