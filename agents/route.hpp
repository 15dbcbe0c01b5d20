// Routes for scripted walkers and for the robot's scripted drive: waypoints with speeds and pauses,
// and the smooth path through them (straight segments joined by circular arcs).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mwf::agents {

// One waypoint of a route. speed_mps applies on the way TO this waypoint (0 = the route's default
// speed); pause_s is how long to stand still on reaching it.
struct Waypoint {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // m, world frame
  double speed_mps = 0.0;
  double pause_s = 0.0;
};

// A smooth path through a polyline: every interior corner is replaced by a circular arc of radius
// up to turn_radius_m (shrunk so that an arc never uses more than half of an adjacent segment).
// Parameterised by arc length s in [0, Length()].
class Path {
 public:
  Path() = default;
  // Builds the path through `points` (consecutive duplicates are dropped; a single point gives a
  // zero-length path). turn_radius_m <= 0 keeps sharp corners.
  Path(const std::vector<Eigen::Vector2d>& points, double turn_radius_m);

  double Length() const { return length_m_; }
  // Point at arc length s (clamped to [0, Length()]).
  Eigen::Vector2d PointAt(double s_m) const;
  // Unit tangent direction (heading, rad) at arc length s.
  double HeadingAt(double s_m) const;
  // Signed curvature (1/m, left turn positive) at arc length s; 0 on straight pieces.
  double CurvatureAt(double s_m) const;
  // Arc length of the path point closest to vertex i of the input polyline (after duplicate
  // removal): the corner's arc midpoint for interior vertices.
  double VertexArcLength(std::size_t i) const;
  std::size_t VertexCount() const { return vertex_s_.size(); }
  // Smallest arc length s >= from_s_m at which a curved piece of radius r starts; returns false
  // if none. Used for slowing down before turns.
  bool NextArc(double from_s_m, double& arc_start_s_m, double& radius_m) const;
  // Every curved piece, in order of arc length.
  struct Arc {
    double start_s_m = 0.0, length_m = 0.0, radius_m = 0.0;
  };
  const std::vector<Arc>& Arcs() const { return arcs_; }

 private:
  struct Piece {
    double s0 = 0.0, length = 0.0;
    Eigen::Vector2d start = Eigen::Vector2d::Zero();
    double heading0 = 0.0;   // heading at the piece start
    double curvature = 0.0;  // 0 = straight
  };
  const Piece& PieceAt(double s_m) const;
  std::vector<Piece> pieces_;
  std::vector<double> vertex_s_;
  std::vector<Arc> arcs_;
  double length_m_ = 0.0;
};

}  // namespace mwf::agents
