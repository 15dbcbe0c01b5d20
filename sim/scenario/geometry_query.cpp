#include "sim/scenario/geometry_query.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mwf::world {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool SegmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const double d1 = Cross(b - a, c - a), d2 = Cross(b - a, d - a);
  const double d3 = Cross(d - c, a - c), d4 = Cross(d - c, b - c);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// Calls f(a, b) for every segment of a wall.
template <class F>
void ForWallSegments(const Wall& w, F&& f) {
  const std::size_t n = w.points.size();
  for (std::size_t i = 0; i + 1 < n; ++i) f(w.points[i], w.points[i + 1]);
  if (w.closed && n > 2) f(w.points[n - 1], w.points[0]);
}
template <class F>
void ForPolygonEdges(const std::vector<Eigen::Vector2d>& poly, F&& f) {
  for (std::size_t i = 0; i < poly.size(); ++i) f(poly[i], poly[(i + 1) % poly.size()]);
}

double PolygonSegmentDistance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  if (InsidePolygon(a, poly) || InsidePolygon(b, poly)) return 0.0;
  double d = kInf;
  ForPolygonEdges(poly, [&](const Eigen::Vector2d& c, const Eigen::Vector2d& e) {
    d = std::min(d, SegmentSegmentDistance(a, b, c, e));
  });
  return d;
}

void Keep(Obstacle& best, const char* kind, const std::string& name, double d) {
  if (d < best.distance_m) best = {kind, name, d};
}
std::string WallName(const Wall& w, std::size_t i) {
  return w.name.empty() ? "walls[" + std::to_string(i) + "]" : w.name;
}
}  // namespace

double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double SegmentSegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                              const Eigen::Vector2d& d) {
  if (SegmentsCross(a, b, c, d)) return 0.0;
  return std::min({PointSegmentDistance(a, c, d), PointSegmentDistance(b, c, d), PointSegmentDistance(c, a, b),
                   PointSegmentDistance(d, a, b)});
}

bool InsidePolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& poly) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

double SignedArea(const std::vector<Eigen::Vector2d>& poly) {
  double a = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) a += Cross(poly[i], poly[(i + 1) % poly.size()]);
  return 0.5 * a;
}

Obstacle NearestObstacle(const Geometry& g, const Eigen::Vector2d& p) {
  Obstacle best{"", "", kInf};
  for (std::size_t i = 0; i < g.walls.size(); ++i)
    ForWallSegments(g.walls[i], [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      Keep(best, "wall", WallName(g.walls[i], i), PointSegmentDistance(p, a, b));
    });
  for (const Solid& s : g.solids) {
    double d = kInf;
    ForPolygonEdges(s.points, [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      d = std::min(d, PointSegmentDistance(p, a, b));
    });
    Keep(best, "solid", s.name, InsidePolygon(p, s.points) ? -d : d);
  }
  for (const Post& q : g.posts) Keep(best, "post", q.name, (p - q.center).norm() - q.radius_m);
  return best;
}

Obstacle NearestObstacleToSegment(const Geometry& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Obstacle best{"", "", kInf};
  for (std::size_t i = 0; i < g.walls.size(); ++i)
    ForWallSegments(g.walls[i], [&](const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
      Keep(best, "wall", WallName(g.walls[i], i), SegmentSegmentDistance(a, b, c, d));
    });
  for (const Solid& s : g.solids) Keep(best, "solid", s.name, PolygonSegmentDistance(s.points, a, b));
  for (const Post& q : g.posts) Keep(best, "post", q.name, PointSegmentDistance(q.center, a, b) - q.radius_m);
  return best;
}

bool InsideWorld(const Geometry& g, const Eigen::Vector2d& p) {
  const Wall* outer = nullptr;
  double best_area = 0.0;
  for (const Wall& w : g.walls) {
    if (!w.closed || w.points.size() < 3) continue;
    const double a = std::abs(SignedArea(w.points));
    if (a > best_area) best_area = a, outer = &w;
  }
  if (outer) return InsidePolygon(p, outer->points);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(kInf), hi = Eigen::Vector2d::Constant(-kInf);
  const auto grow = [&](const Eigen::Vector2d& q, double r) {
    const Eigen::Vector2d d = Eigen::Vector2d::Constant(r);
    lo = lo.cwiseMin(q - d);
    hi = hi.cwiseMax(q + d);
  };
  for (const Wall& w : g.walls)
    for (const auto& q : w.points) grow(q, 0.0);
  for (const Solid& s : g.solids)
    for (const auto& q : s.points) grow(q, 0.0);
  for (const Post& q : g.posts) grow(q.center, q.radius_m);
  return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y();
}

std::vector<Eigen::Vector2d> FootprintCorners(const Pose2& pose, double length_m, double width_m) {
  const double hx = length_m / 2.0, hy = width_m / 2.0;
  return {pose.Transform({-hx, -hy}), pose.Transform({hx, -hy}), pose.Transform({hx, hy}), pose.Transform({-hx, hy})};
}

Obstacle FootprintCollision(const Geometry& g, const Pose2& pose, double length_m, double width_m) {
  const std::vector<Eigen::Vector2d> rect = FootprintCorners(pose, length_m, width_m);
  Obstacle best{"", "", kInf};
  for (std::size_t i = 0; i < g.walls.size(); ++i)
    ForWallSegments(g.walls[i], [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      Keep(best, "wall", WallName(g.walls[i], i), PolygonSegmentDistance(rect, a, b));
    });
  for (const Solid& s : g.solids) {
    double d = kInf;
    ForPolygonEdges(s.points, [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      d = std::min(d, PolygonSegmentDistance(rect, a, b));
    });
    if (InsidePolygon(rect[0], s.points)) d = 0.0;  // footprint wholly inside the solid
    Keep(best, "solid", s.name, d);
  }
  for (const Post& q : g.posts) {
    double d = InsidePolygon(q.center, rect) ? 0.0 : kInf;
    ForPolygonEdges(rect, [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      d = std::min(d, PointSegmentDistance(q.center, a, b));
    });
    Keep(best, "post", q.name, d - q.radius_m);
  }
  return best;
}

}  // namespace mwf::world
