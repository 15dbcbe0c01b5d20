// The 17 cluster features of Leigh et al. 2015 (after Arras et al. 2007). Definitions in
// cluster_features.hpp; own implementation.
#include "core/perception/cluster_features.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace mwf::perception {
namespace {

using Vec = Eigen::Vector2d;

double Cross(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }

// Counter-clockwise angle from a to b in [0, 2π); 0 when either is zero.
double AngleCcw(const Vec& a, const Vec& b) {
  double th = std::atan2(Cross(a, b), a.dot(b));
  if (th < 0.0) th += 2.0 * M_PI;
  return th;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return 0.5 * (v[(n - 1) / 2] + v[n / 2]);
}

// Mean and population standard deviation of `v` (0, 0 when empty).
std::pair<double, double> MeanStd(const std::vector<double>& v) {
  if (v.empty()) return {0.0, 0.0};
  double sum = 0.0;
  for (double x : v) sum += x;
  const double mean = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return {mean, std::sqrt(ss / static_cast<double>(v.size()))};
}

// Occlusion flag for a cluster end point `end` whose neighbour beam is `neighbour` (may be out of range).
float Occluded(const LaserScan& scan, long neighbour, const Vec& end) {
  if (neighbour < 0 || neighbour >= static_cast<long>(scan.size())) return 1.f;
  const auto k = static_cast<std::size_t>(neighbour);
  if (!scan.IsValid(k)) return 1.f;
  return static_cast<double>(scan.ranges[k]) > end.norm() ? 0.f : 1.f;
}

float Finite(double x) {
  const auto f = static_cast<float>(x);
  return std::isfinite(f) ? f : 0.f;
}

}  // namespace

const std::array<const char*, kNumFeatures>& FeatureNames() {
  static const std::array<const char*, kNumFeatures> kNames = {
      "num_points",      "std",           "avg_median_dev", "width",           "linearity",
      "circularity",     "radius",        "boundary_length", "boundary_regularity", "mean_curvature",
      "mean_angular_diff", "iav_mean",    "iav_std",        "distance",        "distance_per_point",
      "occluded_next",   "occluded_prev"};
  return kNames;
}

FeatureVector ComputeFeatures(const Cluster& cluster, const LaserScan& scan) {
  FeatureVector f{};
  const auto& p = cluster.points;
  const std::size_t n = p.size();
  if (n == 0) return f;
  const double nd = static_cast<double>(n);

  // Mean and component-wise median.
  Vec mean = Vec::Zero();
  std::vector<double> xs, ys;
  xs.reserve(n);
  ys.reserve(n);
  for (const auto& q : p) {
    mean += q;
    xs.push_back(q.x());
    ys.push_back(q.y());
  }
  mean /= nd;
  const Vec median(Median(std::move(xs)), Median(std::move(ys)));

  double sum_sq = 0.0, sum_med = 0.0;
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& q : p) {
    const Vec d = q - mean;
    sum_sq += d.squaredNorm();
    scatter += d * d.transpose();
    sum_med += (q - median).norm();
  }
  f[0] = static_cast<float>(n);
  f[1] = n > 1 ? Finite(std::sqrt(sum_sq / (nd - 1.0))) : 0.f;
  f[2] = Finite(sum_med / nd);
  f[3] = Finite((p.back() - p.front()).norm());

  // Linearity: residual of the total-least-squares line = smallest eigenvalue of the scatter matrix.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter, Eigen::EigenvaluesOnly);
  const double linearity = std::max(0.0, eig.eigenvalues()(0));
  f[4] = Finite(linearity);

  // Circle fit (Kåsa): x² + y² = 2a·x + 2b·y + c on points relative to the mean (for conditioning).
  double radius = kMaxRadius, circularity = linearity;
  if (n >= 3) {
    Eigen::MatrixXd A(static_cast<Eigen::Index>(n), 3);
    Eigen::VectorXd b(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) {
      const Vec d = p[i] - mean;
      const auto r = static_cast<Eigen::Index>(i);
      A(r, 0) = 2.0 * d.x();
      A(r, 1) = 2.0 * d.y();
      A(r, 2) = 1.0;
      b(r) = d.squaredNorm();
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    qr.setThreshold(1e-9);
    const Eigen::Vector3d sol = qr.rank() == 3 ? Eigen::Vector3d(qr.solve(b)) : Eigen::Vector3d(0, 0, -1);
    const Vec centre(sol(0), sol(1));
    const double r_sq = sol(2) + centre.squaredNorm();
    const double r = r_sq > 0.0 ? std::sqrt(r_sq) : 0.0;
    if (std::isfinite(r) && r > 0.0 && r < kMaxRadius) {
      radius = r;
      circularity = 0.0;
      for (const auto& q : p) {
        const double e = r - (q - mean - centre).norm();
        circularity += e * e;
      }
    }
  }
  f[5] = Finite(circularity);
  f[6] = Finite(radius);

  // Boundary length and regularity.
  std::vector<double> seg;
  seg.reserve(n);
  for (std::size_t i = 0; i + 1 < n; ++i) seg.push_back((p[i + 1] - p[i]).norm());
  double length = 0.0;
  for (double s : seg) length += s;
  f[7] = Finite(length);
  f[8] = Finite(MeanStd(seg).second);

  // Curvature, angular difference, inscribed angles over interior points.
  double curvature = 0.0;
  std::vector<double> ang, iav;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec to_next = p[i + 1] - p[i];
    const Vec to_prev = p[i - 1] - p[i];
    const double a = to_next.norm(), c = to_prev.norm(), bl = (p[i + 1] - p[i - 1]).norm();
    const double twice_area = std::abs(Cross(to_next, to_prev));
    const double denom = a * bl * c;
    curvature += denom > 0.0 ? 2.0 * twice_area / denom : 0.0;
    ang.push_back(AngleCcw(to_next, to_prev));
    iav.push_back(AngleCcw(p.back() - p[i], p.front() - p[i]));
  }
  const double interior = static_cast<double>(ang.size());
  f[9] = interior > 0 ? Finite(curvature / interior) : 0.f;
  f[10] = Finite(MeanStd(ang).first);
  const auto [iav_mean, iav_std] = MeanStd(iav);
  f[11] = Finite(iav_mean);
  f[12] = Finite(iav_std);

  const double distance = median.norm();
  f[13] = Finite(distance);
  f[14] = Finite(distance / nd);
  f[15] = cluster.beams.empty() ? 1.f : Occluded(scan, cluster.beams.back() + 1L, p.back());
  f[16] = cluster.beams.empty() ? 1.f : Occluded(scan, cluster.beams.front() - 1L, p.front());
  return f;
}

}  // namespace mwf::perception
