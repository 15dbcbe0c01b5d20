#include "agents/route.hpp"

#include <algorithm>
#include <cmath>

#include "core/types/pose2.hpp"

namespace mwf::agents {

Path::Path(const std::vector<Eigen::Vector2d>& input, double turn_radius_m) {
  std::vector<Eigen::Vector2d> pts;
  for (const auto& p : input)
    if (pts.empty() || (p - pts.back()).norm() > 1e-9) pts.push_back(p);
  if (pts.empty()) pts.push_back(Eigen::Vector2d::Zero());
  const std::size_t n = pts.size();
  vertex_s_.assign(n, 0.0);
  if (n == 1) {
    pieces_.push_back({0.0, 0.0, pts[0], 0.0, 0.0});
    return;
  }
  std::vector<double> len(n - 1), head(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d d = pts[i + 1] - pts[i];
    len[i] = d.norm();
    head[i] = std::atan2(d.y(), d.x());
  }
  // Tangent length cut from each side of every interior corner.
  std::vector<double> cut(n, 0.0), radius(n, 0.0), turn(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    turn[i] = WrapAngle(head[i] - head[i - 1]);
    const double half = std::abs(turn[i]) / 2.0;
    if (half < 1e-9) continue;
    const double max_cut = std::min(len[i - 1], len[i]) / 2.0;
    double t = turn_radius_m > 0.0 ? turn_radius_m * std::tan(half) : 0.0;
    if (!(t <= max_cut)) t = max_cut;  // also catches a U-turn (tan -> inf)
    cut[i] = t;
    radius[i] = t / std::tan(half);
  }
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d dir(std::cos(head[i]), std::sin(head[i]));
    const Eigen::Vector2d a = pts[i] + dir * cut[i];
    const double straight = std::max(0.0, len[i] - cut[i] - cut[i + 1]);
    pieces_.push_back({s, straight, a, head[i], 0.0});
    s += straight;
    if (i + 1 < n - 1) {
      const double arc = radius[i + 1] * std::abs(turn[i + 1]);
      const double k = radius[i + 1] > 0.0 ? (turn[i + 1] > 0 ? 1.0 : -1.0) / radius[i + 1] : 0.0;
      const Eigen::Vector2d b = pts[i + 1] - dir * cut[i + 1];
      vertex_s_[i + 1] = s + arc / 2.0;
      if (arc > 0.0) {
        pieces_.push_back({s, arc, b, head[i], k});
        arcs_.push_back({s, arc, radius[i + 1]});
        s += arc;
      } else {
        pieces_.push_back({s, 0.0, b, head[i + 1], 0.0});  // sharp corner: heading jumps here
      }
    }
  }
  length_m_ = s;
  vertex_s_[n - 1] = s;
}

const Path::Piece& Path::PieceAt(double s_m) const {
  // Last piece whose start is <= s (zero-length pieces at the same s resolve to the later one).
  std::size_t lo = 0;
  for (std::size_t i = 0; i < pieces_.size(); ++i)
    if (pieces_[i].s0 <= s_m) lo = i;
  return pieces_[lo];
}

Eigen::Vector2d Path::PointAt(double s_m) const {
  const double s = std::clamp(s_m, 0.0, length_m_);
  const Piece& p = PieceAt(s);
  const double u = std::min(s - p.s0, p.length);
  if (p.curvature == 0.0) return p.start + u * Eigen::Vector2d(std::cos(p.heading0), std::sin(p.heading0));
  const double h = p.heading0 + p.curvature * u;
  return p.start + Eigen::Vector2d(std::sin(h) - std::sin(p.heading0), std::cos(p.heading0) - std::cos(h)) / p.curvature;
}

double Path::HeadingAt(double s_m) const {
  const double s = std::clamp(s_m, 0.0, length_m_);
  const Piece& p = PieceAt(s);
  return WrapAngle(p.heading0 + p.curvature * std::min(s - p.s0, p.length));
}

double Path::CurvatureAt(double s_m) const { return PieceAt(std::clamp(s_m, 0.0, length_m_)).curvature; }

double Path::VertexArcLength(std::size_t i) const { return vertex_s_.at(i); }

bool Path::NextArc(double from_s_m, double& arc_start_s_m, double& radius_m) const {
  for (const Piece& p : pieces_) {
    if (p.curvature == 0.0 || p.s0 + p.length <= from_s_m) continue;
    arc_start_s_m = p.s0;
    radius_m = 1.0 / std::abs(p.curvature);
    return true;
  }
  return false;
}

}  // namespace mwf::agents
