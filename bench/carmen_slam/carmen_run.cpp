#include "bench/carmen_slam/carmen_run.hpp"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bench/eval/trajectory_error.hpp"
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
  r.ate_m = eval::AlignedAteRmse(log.reference, r.estimate);
  r.odometry_ate_m = eval::AlignedAteRmse(log.reference, log.odometry);
  return r;
}

}  // namespace mwf::slam::bench
