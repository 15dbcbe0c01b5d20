// The 17 cluster features of Leigh et al. 2015 (after Arras et al. 2007). Definitions in
// cluster_features.hpp; own implementation.
#include "core/perception/cluster_features.hpp"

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

// Median of v (reorders v): mean of the two middle values for an even count.
double Median(std::vector<double>& v) {
  const std::size_t n = v.size();
  const auto hi = v.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(v.begin(), hi, v.end());
  const double upper = *hi;
  if (n % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), hi));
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
  for (const auto& q : p) mean += q;
  mean /= nd;
  std::vector<double> buf(n);
  for (std::size_t i = 0; i < n; ++i) buf[i] = p[i].x();
  const double median_x = Median(buf);
  for (std::size_t i = 0; i < n; ++i) buf[i] = p[i].y();
  const Vec median(median_x, Median(buf));

  // Second moments about the mean; sums for the circle fit (points relative to the mean).
  double sum_sq = 0.0, sum_med = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0, sxr = 0.0, syr = 0.0;
  for (const auto& q : p) {
    const Vec d = q - mean;
    const double r2 = d.squaredNorm();
    sum_sq += r2;
    sxx += d.x() * d.x();
    sxy += d.x() * d.y();
    syy += d.y() * d.y();
    sxr += d.x() * r2;
    syr += d.y() * r2;
    sum_med += (q - median).norm();
  }
  f[0] = static_cast<float>(n);
  f[1] = n > 1 ? Finite(std::sqrt(sum_sq / (nd - 1.0))) : 0.f;
  f[2] = Finite(sum_med / nd);
  f[3] = Finite((p.back() - p.front()).norm());

  // Linearity: residual of the total-least-squares line = smallest eigenvalue of the scatter matrix.
  const double half_tr = 0.5 * (sxx + syy);
  const double root = std::sqrt(std::max(0.0, 0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy));
  const double linearity = std::max(0.0, half_tr - root);
  const double lambda_max = half_tr + root;
  f[4] = Finite(linearity);

  // Circle fit (Kåsa): |d|² = 2a·dx + 2b·dy + c in mean-centred coordinates. The normal equations
  // decouple: S·(a, b) = ½(Σ dx|d|², Σ dy|d|²) with S the scatter matrix, c = Σ|d|² / n.
  double radius = kMaxRadius, circularity = linearity;
  const double det = sxx * syy - sxy * sxy;
  if (n >= 3 && linearity > 1e-12 * lambda_max && det > 0.0) {
    const double a = 0.5 * (syy * sxr - sxy * syr) / det;
    const double b = 0.5 * (sxx * syr - sxy * sxr) / det;
    const Vec centre(a, b);
    const double r = std::sqrt(sum_sq / nd + centre.squaredNorm());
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

  // Boundary length and regularity (population std of the n − 1 segment lengths).
  double length = 0.0, length_sq = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double l = (p[i + 1] - p[i]).norm();
    length += l;
    length_sq += l * l;
  }
  f[7] = Finite(length);
  if (n >= 2) {
    const double m = length / (nd - 1.0);
    f[8] = Finite(std::sqrt(std::max(0.0, length_sq / (nd - 1.0) - m * m)));
  }

  // Curvature, angular difference, inscribed angles over interior points.
  double curvature = 0.0, ang_sum = 0.0, iav_sum = 0.0, iav_sq = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec to_next = p[i + 1] - p[i];
    const Vec to_prev = p[i - 1] - p[i];
    const double denom = to_next.norm() * to_prev.norm() * (p[i + 1] - p[i - 1]).norm();
    curvature += denom > 0.0 ? 2.0 * std::abs(Cross(to_next, to_prev)) / denom : 0.0;
    ang_sum += AngleCcw(to_next, to_prev);
    const double iav = AngleCcw(p.back() - p[i], p.front() - p[i]);
    iav_sum += iav;
    iav_sq += iav * iav;
  }
  if (n >= 3) {
    const double interior = nd - 2.0;
    f[9] = Finite(curvature / interior);
    f[10] = Finite(ang_sum / interior);
    const double iav_mean = iav_sum / interior;
    f[11] = Finite(iav_mean);
    f[12] = Finite(std::sqrt(std::max(0.0, iav_sq / interior - iav_mean * iav_mean)));
  }

  const double distance = median.norm();
  f[13] = Finite(distance);
  f[14] = Finite(distance / nd);
  f[15] = cluster.beams.empty() ? 1.f : Occluded(scan, cluster.beams.back() + 1L, p.back());
  f[16] = cluster.beams.empty() ? 1.f : Occluded(scan, cluster.beams.front() - 1L, p.front());
  return f;
}

}  // namespace mwf::perception
