// Constant-velocity Kalman filter, paper Eqs. 3–5 (Kalman 1960; Leigh et al. 2015).
#include "core/tracking/kalman.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace mwf::tracking {

LegKalman::LegKalman(const Eigen::Vector2d& position, const KalmanConfig& config)
    : config_(config), x_(position.x(), position.y(), 0.0, 0.0), P_(Matrix4::Identity() * config.p0) {}

LegKalman::Matrix4 LegKalman::Transition(double dt_s) {
  Matrix4 a = Matrix4::Identity();
  a(0, 2) = dt_s;
  a(1, 3) = dt_s;
  return a;
}

void LegKalman::Predict(double dt_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0) return;
  const Matrix4 a = Transition(dt_s);
  const double q = config_.q * dt_s / config_.reference_period_s;
  x_ = a * x_;
  P_ = a * P_ * a.transpose() + Matrix4::Identity() * q;
}

void LegKalman::Update(const Eigen::Vector2d& z) {
  if (!z.allFinite()) return;
  // H picks the position, so H P Hᵀ is the top-left block and P Hᵀ the left two columns.
  const Eigen::Matrix2d s = P_.topLeftCorner<2, 2>() + Eigen::Matrix2d::Identity() * config_.r;
  const Eigen::Matrix<double, 4, 2> k = P_.leftCols<2>() * s.inverse();
  x_ += k * (z - x_.head<2>());
  Matrix4 ikh = Matrix4::Identity();
  ikh.leftCols<2>() -= k;
  P_ = ikh * P_;
  P_ = 0.5 * (P_ + P_.transpose());  // keep it symmetric against rounding
}

}  // namespace mwf::tracking
