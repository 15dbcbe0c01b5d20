#include "bench/slam_bench/carmen_run.hpp"

#include <Eigen/Core>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <cmath>
#include <stdexcept>

#include "core/slam/rbpf/rbpf_slam.hpp"
#include "hw/carmen/carmen_log.hpp"

namespace mwf::slam::bench {

bool DegradeWithSharedTool(const std::string& shared_dir, const std::string& corrected_log,
                           const std::string& work_dir, std::string& degraded_log, std::string& reference) {
  const std::string tool = shared_dir + "/tools/carmen_degrade.py";
  if (!std::filesystem::exists(tool)) return false;
  std::filesystem::create_directories(work_dir);
  degraded_log = work_dir + "/degraded.log";
  reference = work_dir + "/reference.txt";
  const std::string cmd = "python3 '" + tool + "' '" + corrected_log + "' '" + degraded_log + "' --ref-out '" +
                          reference + "' 2>/dev/null";
  return std::system(cmd.c_str()) == 0;
}

DegradedLog LoadDegraded(const std::string& degraded_log, const std::string& reference, std::size_t max_scans) {
  const carmen::CarmenLog log = carmen::ReadCarmenLog(degraded_log);
  std::ifstream in(reference);
  if (!in) throw std::runtime_error(reference + ": cannot open");
  DegradedLog out;
  std::string line;
  for (const carmen::LaserRecord& r : log.lasers) {
    if (max_scans > 0 && out.scans.size() >= max_scans) break;
    double t = 0;
    Pose2 p;
    do {
      if (!std::getline(in, line)) throw std::runtime_error(reference + ": fewer poses than scans in " + degraded_log);
    } while (line.empty() || line[0] == '#');
    std::istringstream fields(line);
    if (!(fields >> t >> p.x >> p.y >> p.theta)) throw std::runtime_error(reference + ": expected 't x y theta'");
    out.scans.push_back(r.scan);
    out.odometry.push_back(r.odom_pose);
    out.reference.push_back(p);
  }
  return out;
}

double AlignedAte(const std::vector<Pose2>& ref, const std::vector<Pose2>& est) {
  if (ref.size() != est.size() || ref.empty()) throw std::invalid_argument("AlignedAte: sizes differ or empty");
  const double n = static_cast<double>(ref.size());
  Eigen::Vector2d mr = Eigen::Vector2d::Zero(), me = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < ref.size(); ++i) mr += ref[i].Translation(), me += est[i].Translation();
  mr /= n;
  me /= n;
  double sxx = 0, sxy = 0;  // Σ e'·r' and Σ e'×r' of centred points
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const Eigen::Vector2d r = ref[i].Translation() - mr, e = est[i].Translation() - me;
    sxx += e.dot(r);
    sxy += e.x() * r.y() - e.y() * r.x();
  }
  const double th = std::atan2(sxy, sxx), c = std::cos(th), s = std::sin(th);
  double sq = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const Eigen::Vector2d e = est[i].Translation() - me;
    const Eigen::Vector2d a(c * e.x() - s * e.y() + mr.x(), s * e.x() + c * e.y() + mr.y());
    sq += (a - ref[i].Translation()).squaredNorm();
  }
  return std::sqrt(sq / n);
}

RunResult RunRbpf(const DegradedLog& log, const rbpf::RbpfConfig& config) {
  rbpf::RbpfSlam slam(config);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < log.scans.size(); ++i)
    slam.AddScan(log.scans[i], Odometry{log.scans[i].stamp_s, log.odometry[i], {}});
  RunResult r;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const StampedPose& p : slam.Trajectory()) r.estimate.push_back(p.pose);
  r.processed = slam.counters().processed;
  if (r.estimate.size() != log.reference.size()) throw std::runtime_error("RunRbpf: scans were skipped");
  r.ate_m = AlignedAte(log.reference, r.estimate);
  r.odometry_ate_m = AlignedAte(log.reference, log.odometry);
  return r;
}

}  // namespace mwf::slam::bench
