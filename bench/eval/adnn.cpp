// ADNN (Santos, Portugal, Rocha 2013; paper "Evaluation metric"): PCA coarse registration, ICP fine
// registration (point-to-point, Besl & McKay 1992, closed-form 2-D rigid fit per iteration), mean
// nearest-neighbour distance in both directions.
#include "bench/eval/adnn.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "bench/eval/nearest.hpp"
#include "bench/export/json_io.hpp"

namespace mwf::eval {
namespace {

Eigen::Vector2d Centroid(const Points& pts) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : pts) c += p;
  return c / static_cast<double>(pts.size());
}

// Angle of the eigenvector of the largest eigenvalue of the points' covariance.
double FirstAxisAngle(const Points& pts, const Eigen::Vector2d& centroid) {
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : pts) {
    const Eigen::Vector2d d = p - centroid;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov / static_cast<double>(pts.size()));
  const Eigen::Vector2d v = eig.eigenvectors().col(1);  // eigenvalues ascending
  return std::atan2(v.y(), v.x());
}

// Least-squares rigid transform T with ref ≈ T·mov over paired points (Horn / Umeyama in 2-D).
Pose2 FitRigid(const Points& ref, const Points& mov) {
  const Eigen::Vector2d cr = Centroid(ref), cm = Centroid(mov);
  double sdot = 0.0, scross = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const Eigen::Vector2d r = ref[i] - cr, m = mov[i] - cm;
    sdot += m.dot(r);
    scross += m.x() * r.y() - m.y() * r.x();
  }
  const double phi = std::atan2(scross, sdot);
  const double c = std::cos(phi), s = std::sin(phi);
  return {cr.x() - (c * cm.x() - s * cm.y()), cr.y() - (s * cm.x() + c * cm.y()), phi};
}

double MeanNearest(const Points& from, const NearestIndex& to, const Pose2& from_to_target) {
  double sum = 0.0;
  for (const auto& p : from) sum += std::sqrt(to.Nearest(from_to_target.Transform(p)).second);
  return sum / static_cast<double>(from.size());
}

Points Transformed(const Points& pts, const Pose2& t) {
  Points out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(t.Transform(p));
  return out;
}

Registration IcpWithIndex(const Points& reference, const NearestIndex& index, const Points& moving,
                          const Pose2& initial, const AdnnConfig& cfg) {
  Registration r;
  r.moving_to_reference = initial;
  const double gate2 = cfg.icp_max_correspondence_m * cfg.icp_max_correspondence_m;
  Points ref_pairs, mov_pairs;
  ref_pairs.reserve(moving.size());
  mov_pairs.reserve(moving.size());
  for (int it = 0; it < cfg.icp_max_iterations; ++it) {
    // Correspondences: each moving point with its nearest reference point, within the gate.
    ref_pairs.clear();
    mov_pairs.clear();
    double sum = 0.0;
    for (const auto& p : moving) {
      const auto [j, d2] = index.Nearest(r.moving_to_reference.Transform(p));
      if (d2 > gate2) continue;
      ref_pairs.push_back(reference[j]);
      mov_pairs.push_back(p);
      sum += std::sqrt(d2);
    }
    r.inliers = static_cast<int>(mov_pairs.size());
    r.residual_m = mov_pairs.empty() ? std::numeric_limits<double>::infinity() : sum / static_cast<double>(mov_pairs.size());
    if (mov_pairs.size() < 2) break;
    // Closed-form update of the whole transform from the pairs.
    const Pose2 next = FitRigid(ref_pairs, mov_pairs);
    const Pose2 step = Between(r.moving_to_reference, next);
    r.moving_to_reference = next;
    r.iterations = it + 1;
    if (std::hypot(step.x, step.y) < cfg.icp_tolerance_m && std::abs(step.theta) < cfg.icp_tolerance_m) break;
  }
  return r;
}

void CheckConfig(const AdnnConfig& c) {
  if (!(c.icp_max_correspondence_m > 0.0) || c.icp_max_iterations < 1 || !(c.icp_tolerance_m > 0.0))
    throw std::invalid_argument("AdnnConfig: need icp_max_correspondence_m > 0, icp_max_iterations >= 1, icp_tolerance_m > 0");
}

}  // namespace

Points OccupiedPoints(const OccupancyGrid& grid, double occupied_thresh) {
  Points pts;
  const float thresh = static_cast<float>(occupied_thresh);  // cells are float: 0.65f counts as 0.65
  for (int iy = 0; iy < grid.height; ++iy)
    for (int ix = 0; ix < grid.width; ++ix)
      if (grid.at(ix, iy) >= thresh) pts.push_back(grid.origin.Transform(Eigen::Vector2d((ix + 0.5) * grid.resolution_m, (iy + 0.5) * grid.resolution_m)));
  return pts;
}

std::vector<Pose2> PcaCandidates(const Points& reference, const Points& moving) {
  if (reference.size() < 2 || moving.size() < 2) throw std::invalid_argument("PcaCandidates: need >= 2 points in each set");
  const Eigen::Vector2d cr = Centroid(reference), cm = Centroid(moving);
  const double theta = WrapAngle(FirstAxisAngle(reference, cr) - FirstAxisAngle(moving, cm));
  std::vector<Pose2> out;
  for (const double a : {theta, WrapAngle(theta + M_PI)}) {
    const double c = std::cos(a), s = std::sin(a);
    out.push_back({cr.x() - (c * cm.x() - s * cm.y()), cr.y() - (s * cm.x() + c * cm.y()), a});
  }
  return out;
}

Registration Icp(const Points& reference, const Points& moving, const Pose2& initial, const AdnnConfig& config) {
  CheckConfig(config);
  if (reference.empty() || moving.empty()) throw std::invalid_argument("Icp: empty point set");
  const NearestIndex index(reference);
  return IcpWithIndex(reference, index, moving, initial, config);
}

Registration Register(const Points& reference, const Points& moving, const AdnnConfig& config) {
  CheckConfig(config);
  if (reference.size() < 2 || moving.size() < 2) throw std::invalid_argument("Register: need >= 2 points in each set");
  const NearestIndex ref_index(reference);
  std::vector<Pose2> starts = PcaCandidates(reference, moving);
  if (config.try_identity) starts.push_back(Pose2{});
  starts.insert(starts.end(), config.extra_starts.begin(), config.extra_starts.end());
  Registration best;
  best.score_m = std::numeric_limits<double>::infinity();
  for (const Pose2& start : starts) {
    Registration r = IcpWithIndex(reference, ref_index, moving, start, config);
    // Score: mean of both ADNN directions under this candidate's final transform.
    const Points moved = Transformed(moving, r.moving_to_reference);
    const NearestIndex moved_index(moved);
    r.score_m = 0.5 * (MeanNearest(moving, ref_index, r.moving_to_reference) + MeanNearest(reference, moved_index, Pose2{}));
    if (r.score_m < best.score_m) best = r;
  }
  return best;
}

double MeanNearestDistance(const Points& from, const Points& to) {
  if (from.empty()) return 0.0;
  if (to.empty()) throw std::invalid_argument("MeanNearestDistance: empty target set");
  const NearestIndex index(to);
  return MeanNearest(from, index, Pose2{});
}

AdnnResult ComputeAdnn(const Points& gt, const Points& est, const AdnnConfig& config) {
  if (gt.empty() || est.empty())
    throw std::invalid_argument("ADNN: a map has no occupied cells (ground truth " + std::to_string(gt.size()) +
                                ", estimate " + std::to_string(est.size()) + " points)");
  AdnnResult r;
  r.gt_points = gt.size();
  r.est_points = est.size();
  if (config.register_maps && gt.size() >= 2 && est.size() >= 2) {
    const Registration reg = Register(gt, est, config);
    r.est_to_gt = reg.moving_to_reference;
    r.icp_residual_m = reg.residual_m;
    r.icp_iterations = reg.iterations;
  }
  const Points moved = Transformed(est, r.est_to_gt);
  r.gt_to_est_m = MeanNearestDistance(gt, moved);
  r.est_to_gt_m = MeanNearestDistance(moved, gt);
  return r;
}

AdnnResult ComputeAdnn(const OccupancyGrid& gt, const OccupancyGrid& est, const AdnnConfig& config) {
  return ComputeAdnn(OccupiedPoints(gt, config.occupied_thresh), OccupiedPoints(est, config.occupied_thresh), config);
}

nlohmann::ordered_json AdnnToJson(const AdnnResult& r) {
  using exporter::NumberF;
  const double residual_cm = std::isfinite(r.icp_residual_m) ? 100.0 * r.icp_residual_m : -1.0;
  nlohmann::ordered_json j;
  j["adnn_cm"] = NumberF(100.0 * r.gt_to_est_m, 4);
  j["adnn_reverse_cm"] = NumberF(100.0 * r.est_to_gt_m, 4);
  j["gt_points"] = r.gt_points;
  j["est_points"] = r.est_points;
  j["est_to_gt"] = {{"x", NumberF(r.est_to_gt.x, 6)},
                    {"y", NumberF(r.est_to_gt.y, 6)},
                    {"theta", NumberF(r.est_to_gt.theta, 6)}};
  j["icp_residual_cm"] = NumberF(residual_cm, 4);
  j["icp_iterations"] = r.icp_iterations;
  return j;
}

}  // namespace mwf::eval
