// Constant-velocity Kalman filter of one leg track (paper Section II-A, Eqs. 3–5; Leigh et al. 2015).
#pragma once

#include <Eigen/Core>

namespace mwf::tracking {

// Noise parameters of the filter. The paper defines Q = q·I per scan at 40 Hz; the process noise
// is a rate (per second), so a prediction over Δt uses Q = q·(Δt / reference_period_s)·I. At the
// reference rate this is exactly the paper's Q; at 10 Hz one step adds four times the noise, i.e.
// the same uncertainty growth per second. R = r·I, P0 = p0·I (Eq. 5b).
struct KalmanConfig {
  double q = 0.05;                   // process noise per reference period (m², (m/s)²)
  double r = 0.1;                    // measurement noise (m²)
  double p0 = 0.05;                  // initial covariance diagonal
  double reference_period_s = 0.025; // scan period at which q is defined (the paper's 40 Hz)
  bool operator==(const KalmanConfig&) const = default;
};

// State [x y ẋ ẏ] (m, m/s) and its covariance.
class LegKalman {
 public:
  using Vector4 = Eigen::Vector4d;
  using Matrix4 = Eigen::Matrix4d;

  // Starts at [x y 0 0] with P = p0·I (Eq. 5).
  LegKalman(const Eigen::Vector2d& position, const KalmanConfig& config);

  // Eq. 4a–b: x ← A x, P ← A P Aᵀ + Q(Δt). Δt ≤ 0 or non-finite leaves the filter unchanged.
  void Predict(double dt_s);
  // Eq. 4c–e with measurement z (position, m). A non-finite z leaves the filter unchanged.
  void Update(const Eigen::Vector2d& z);

  Eigen::Vector2d position() const { return x_.head<2>(); }
  Eigen::Vector2d velocity() const { return x_.tail<2>(); }
  Eigen::Matrix2d position_covariance() const { return P_.topLeftCorner<2, 2>(); }
  const Vector4& state() const { return x_; }
  const Matrix4& covariance() const { return P_; }

  // The transition matrix A(Δt) of Eq. 3b.
  static Matrix4 Transition(double dt_s);

 private:
  KalmanConfig config_;
  Vector4 x_;
  Matrix4 P_;
};

}  // namespace mwf::tracking
