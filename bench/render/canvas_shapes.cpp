// Canvas: markers, arrows, ellipses, scale bar and legend swatches.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench/render/canvas.hpp"
#include "bench/render/canvas_impl.hpp"

namespace mwf::render {

void Canvas::DrawEllipse(const Eigen::Vector2d& center, const Eigen::Matrix2d& covariance, double n_sigma, Rgba c,
                         double width_px) {
  const Eigen::Matrix2d sym = 0.5 * (covariance + covariance.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(sym);
  if (eig.info() != Eigen::Success || !sym.allFinite()) throw RenderError("Canvas::DrawEllipse: covariance is not finite");
  const Eigen::Vector2d axes = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt() * n_sigma;
  const Eigen::Matrix2d rot = eig.eigenvectors();
  constexpr int kSegments = 64;
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(kSegments);
  for (int i = 0; i < kSegments; ++i) {
    const double a = 2.0 * M_PI * i / kSegments;
    pts.push_back(center + rot * Eigen::Vector2d(axes.x() * std::cos(a), axes.y() * std::sin(a)));
  }
  DrawPolyline(pts, c, width_px, true);
}

void Canvas::DrawMarker(const Eigen::Vector2d& p, Marker shape, double size_px, Rgba c) {
  impl_->MakeCurrent();
  gl::SetColor(c);
  const Eigen::Vector2d g = impl_->ToGl(p);
  const double h = 0.5 * size_px;
  const double w = std::max(1.0, size_px / 5.0);
  switch (shape) {
    case Marker::kDisc:
      gl::Disc(g, h);
      break;
    case Marker::kSquare:
      gl::Square(g, size_px);
      break;
    case Marker::kCross:
      gl::Segment(g + Eigen::Vector2d(-h, -h), g + Eigen::Vector2d(h, h), w);
      gl::Segment(g + Eigen::Vector2d(-h, h), g + Eigen::Vector2d(h, -h), w);
      break;
    case Marker::kPlus:
      gl::Segment(g + Eigen::Vector2d(-h, 0), g + Eigen::Vector2d(h, 0), w);
      gl::Segment(g + Eigen::Vector2d(0, -h), g + Eigen::Vector2d(0, h), w);
      break;
    case Marker::kTriangle:
      glBegin(GL_TRIANGLES);
      glVertex2d(g.x() - h, g.y() - h);
      glVertex2d(g.x() + h, g.y() - h);
      glVertex2d(g.x(), g.y() + h);
      glEnd();
      break;
  }
}

void Canvas::DrawArrow(const Eigen::Vector2d& from, const Eigen::Vector2d& to, Rgba c, double width_px,
                       double head_px) {
  impl_->MakeCurrent();
  gl::SetColor(c);
  const Eigen::Vector2d a = impl_->ToGl(from), b = impl_->ToGl(to);
  const Eigen::Vector2d d = b - a;
  const double len = d.norm();
  if (len <= 0.0) return;
  const Eigen::Vector2d u = d / len, n(-u.y(), u.x());
  const double head = std::min(head_px, len);
  gl::Segment(a, b - u * head * 0.8, width_px);
  const Eigen::Vector2d base = b - u * head;
  glBegin(GL_TRIANGLES);
  glVertex2d(b.x(), b.y());
  glVertex2d(base.x() + n.x() * head * 0.45, base.y() + n.y() * head * 0.45);
  glVertex2d(base.x() - n.x() * head * 0.45, base.y() - n.y() * head * 0.45);
  glEnd();
}

void Canvas::DrawPose(const Pose2& pose, double length_m, Rgba c, double width_px) {
  const Eigen::Vector2d p = pose.Translation();
  const Eigen::Vector2d tip = p + length_m * Eigen::Vector2d(std::cos(pose.theta), std::sin(pose.theta));
  DrawArrow(p, tip, c, width_px, std::max(4.0, 4.0 * width_px));
  DrawMarker(p, Marker::kDisc, std::max(3.0, 2.5 * width_px), c);
}

void Canvas::DrawScaleBar(double length_m, Rgba c) {
  impl_->MakeCurrent();
  gl::SetColor(c);
  const double len = std::clamp(length_m * impl_->scale, 0.0, 1e6);  // pixels; any scale stays drawable
  const double x0 = 8.0, y0 = 8.0;
  gl::Segment({x0, y0}, {x0 + len, y0}, 3.0);
  gl::Segment({x0 + 1.0, y0 - 1.5}, {x0 + 1.0, y0 + 6.0}, 2.0);
  gl::Segment({x0 + len - 1.0, y0 - 1.5}, {x0 + len - 1.0, y0 + 6.0}, 2.0);
  char label[32];
  std::snprintf(label, sizeof label, "%g m", length_m);
  DrawTextPx({x0 + len + 4.0, impl_->height - y0 - 7.0}, label, c, 1);
}

void Canvas::DrawLegendSwatches(const std::vector<Rgba>& entries, double swatch_px) {
  impl_->MakeCurrent();
  const double x = impl_->width - 8.0 - 0.5 * swatch_px;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double y = impl_->height - 8.0 - 0.5 * swatch_px - static_cast<double>(i) * (swatch_px + 4.0);
    gl::SetColor(colors::kBlack);
    gl::Square({x, y}, swatch_px + 2.0);
    gl::SetColor(entries[i]);
    gl::Square({x, y}, swatch_px);
  }
}

}  // namespace mwf::render
