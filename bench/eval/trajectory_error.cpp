// ATE / RPE with the definitions of shared/tools/ate.py (ATE: Horn / Umeyama 2-D rigid alignment;
// RPE: Kümmerle et al. 2009), so our numbers match that script.
#include "bench/eval/trajectory_error.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

#include "bench/export/json_io.hpp"

namespace mwf::eval {
namespace {

// Angle wrapped to (-pi, pi] exactly as ate.py's wrap().
double Wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// Pose b in the frame of pose a, as ate.py's ominus().
Pose2 Ominus(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  const double dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, Wrap(b.theta - a.theta)};
}

bool HasRepeatedStamps(const std::vector<StampedPose>& p) {
  std::set<double> stamps;
  for (const auto& s : p) stamps.insert(s.stamp_s);
  return stamps.size() != p.size();
}

double Mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }

double PopulationStd(const std::vector<double>& v) {
  const double m = Mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size()));
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double Rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}

bool ByIndex(const std::vector<StampedPose>& ref, const std::vector<StampedPose>& est, const TrajectoryErrorConfig& c) {
  using A = TrajectoryErrorConfig::Association;
  if (c.association == A::kIndex) return true;
  if (c.association == A::kTime) return false;
  return HasRepeatedStamps(ref) || HasRepeatedStamps(est);
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> AssociatePoses(const std::vector<StampedPose>& ref,
                                                                const std::vector<StampedPose>& est,
                                                                const TrajectoryErrorConfig& config) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  if (ByIndex(ref, est, config)) {
    if (ref.size() != est.size())
      throw std::invalid_argument("index association needs equal lengths (" + std::to_string(ref.size()) + " vs " +
                                  std::to_string(est.size()) + ")");
    for (std::size_t i = 0; i < ref.size(); ++i) pairs.emplace_back(i, i);
    return pairs;
  }
  std::vector<std::size_t> order(ref.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ref[a].stamp_s < ref[b].stamp_s; });
  std::vector<double> stamps;
  for (std::size_t i : order) stamps.push_back(ref[i].stamp_s);
  std::map<std::size_t, std::pair<double, std::size_t>> best;  // reference index → (|dt|, estimate index)
  for (std::size_t e = 0; e < est.size(); ++e) {
    const std::size_t k = static_cast<std::size_t>(std::lower_bound(stamps.begin(), stamps.end(), est[e].stamp_s) - stamps.begin());
    for (std::size_t c : {k - 1, k}) {  // k - 1 wraps to a huge value when k == 0: skipped below
      if (c >= stamps.size()) continue;
      const double dt = std::abs(stamps[c] - est[e].stamp_s);
      const std::size_t i = order[c];
      const auto it = best.find(i);
      if (dt <= config.max_dt_s && (it == best.end() || dt < it->second.first)) best[i] = {dt, e};
    }
  }
  for (const auto& [i, v] : best) pairs.emplace_back(i, v.second);
  return pairs;
}

Pose2 AlignSe2(const std::vector<Eigen::Vector2d>& ref, const std::vector<Eigen::Vector2d>& est) {
  if (ref.empty() || ref.size() != est.size()) throw std::invalid_argument("AlignSe2: need equally many (>= 1) points");
  const double n = static_cast<double>(ref.size());
  Eigen::Vector2d mr = Eigen::Vector2d::Zero(), me = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < ref.size(); ++i) {
    mr += ref[i];
    me += est[i];
  }
  mr /= n;
  me /= n;
  double sxx = 0.0, sxy = 0.0;  // sums of dot and cross products of centred estimate and reference
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const Eigen::Vector2d e = est[i] - me, r = ref[i] - mr;
    sxx += e.x() * r.x() + e.y() * r.y();
    sxy += e.x() * r.y() - e.y() * r.x();
  }
  const double phi = std::atan2(sxy, sxx);
  const double c = std::cos(phi), s = std::sin(phi);
  return {mr.x() - (c * me.x() - s * me.y()), mr.y() - (s * me.x() + c * me.y()), phi};
}

TrajectoryError ComputeTrajectoryError(const std::vector<StampedPose>& ref, const std::vector<StampedPose>& est,
                                       const TrajectoryErrorConfig& config) {
  TrajectoryError out;
  out.by_index = ByIndex(ref, est, config);
  const auto idx = AssociatePoses(ref, est, config);
  if (idx.size() < 2) throw std::invalid_argument("trajectory error: only " + std::to_string(idx.size()) + " associated poses");
  std::vector<Pose2> r, e;
  for (const auto& [i, j] : idx) {
    r.push_back(ref[i].pose);
    e.push_back(est[j].pose);
  }
  out.matched = idx.size();
  out.aligned = config.align;
  if (config.align) {
    std::vector<Eigen::Vector2d> rp, ep;
    for (std::size_t k = 0; k < r.size(); ++k) {
      rp.push_back(r[k].Translation());
      ep.push_back(e[k].Translation());
    }
    out.alignment = AlignSe2(rp, ep);
    const double c = std::cos(out.alignment.theta), s = std::sin(out.alignment.theta), a = std::atan2(s, c);
    for (auto& p : e) p = {c * p.x - s * p.y + out.alignment.x, s * p.x + c * p.y + out.alignment.y, Wrap(p.theta + a)};
  }
  // ATE over positions and headings.
  std::vector<double> pos, rot;
  for (std::size_t k = 0; k < r.size(); ++k) {
    pos.push_back(std::hypot(e[k].x - r[k].x, e[k].y - r[k].y));
    rot.push_back(std::abs(Wrap(e[k].theta - r[k].theta) * 180.0 / M_PI));
  }
  out.ate_rmse_m = Rms(pos);
  out.ate_mean_m = Mean(pos);
  out.ate_median_m = Median(pos);
  out.ate_max_m = *std::max_element(pos.begin(), pos.end());
  out.rot_mean_abs_deg = Mean(rot);
  out.rot_rmse_deg = Rms(rot);
  if (config.rpe_delta_m <= 0.0) return out;
  // RPE: pairs at least rpe_delta_m apart along the reference path.
  std::vector<double> arc{0.0};
  for (std::size_t k = 1; k < r.size(); ++k) arc.push_back(arc.back() + std::hypot(r[k].x - r[k - 1].x, r[k].y - r[k - 1].y));
  std::vector<double> trans, rrot;
  std::size_t j = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    j = std::max(j, i + 1);
    while (j < r.size() && arc[j] - arc[i] < config.rpe_delta_m) ++j;
    if (j == r.size()) break;
    const Pose2 err = Ominus(Ominus(r[i], r[j]), Ominus(e[i], e[j]));
    trans.push_back(std::hypot(err.x, err.y));
    rrot.push_back(std::abs(err.theta * 180.0 / M_PI));
  }
  out.rpe_pairs = trans.size();
  if (trans.empty()) return out;
  out.rpe_trans_mean_m = Mean(trans);
  out.rpe_trans_std_m = PopulationStd(trans);
  out.rpe_rot_mean_deg = Mean(rrot);
  out.rpe_rot_std_deg = PopulationStd(rrot);
  return out;
}

double AlignedAteRmse(const std::vector<Pose2>& ref, const std::vector<Pose2>& est) {
  std::vector<StampedPose> r, e;
  for (const Pose2& p : ref) r.push_back({0.0, p});
  for (const Pose2& p : est) e.push_back({0.0, p});
  TrajectoryErrorConfig config;
  config.association = TrajectoryErrorConfig::Association::kIndex;
  config.rpe_delta_m = 0.0;
  return ComputeTrajectoryError(r, e, config).ate_rmse_m;
}

nlohmann::ordered_json TrajectoryErrorToJson(const TrajectoryError& t) {
  auto d6 = [](double v) { return exporter::NumberF(v, 6); };
  nlohmann::ordered_json j;
  j["assoc"] = t.by_index ? "index" : "time";
  j["matched"] = t.matched;
  j["aligned"] = t.aligned;
  j["ate_rmse_m"] = d6(t.ate_rmse_m);
  j["ate_mean_m"] = d6(t.ate_mean_m);
  j["ate_median_m"] = d6(t.ate_median_m);
  j["ate_max_m"] = d6(t.ate_max_m);
  j["rot_mean_abs_deg"] = d6(t.rot_mean_abs_deg);
  j["rot_rmse_deg"] = d6(t.rot_rmse_deg);
  j["rpe_pairs"] = t.rpe_pairs;
  j["rpe_trans_mean_m"] = d6(t.rpe_trans_mean_m);
  j["rpe_trans_std_m"] = d6(t.rpe_trans_std_m);
  j["rpe_rot_mean_deg"] = d6(t.rpe_rot_mean_deg);
  j["rpe_rot_std_deg"] = d6(t.rpe_rot_std_deg);
  return j;
}

}  // namespace mwf::eval
