// Runs the rbpf back end over a CARMEN log degraded by shared/tools/carmen_degrade.py (drifting
// odometry in the FLASER pose fields) and scores the estimate by ATE after SE(2) alignment against
// the reference trajectory that tool wrote. Used by the data test and the benchmarks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/slam/rbpf/rbpf_config.hpp"
#include "core/types/laser_scan.hpp"
#include "core/types/pose2.hpp"

namespace mwf::slam::bench {

struct DegradedLog {
  std::vector<LaserScan> scans;
  std::vector<Pose2> reference;  // corrected poses
  std::vector<Pose2> odometry;   // drifting odometry (odometry[0] = reference[0])
};

// Runs `python3 <shared>/tools/carmen_degrade.py corrected_log` into `work_dir` (seed 1, the shared
// protocol); returns false when python3 or the tool is unavailable.
bool DegradeWithSharedTool(const std::string& shared_dir, const std::string& corrected_log,
                           const std::string& work_dir, std::string& degraded_log, std::string& reference);
// Reads a degraded log and its `t x y theta` reference (at most max_scans scans, 0 = all); throws
// std::runtime_error when they disagree in length.
DegradedLog LoadDegraded(const std::string& degraded_log, const std::string& reference, std::size_t max_scans = 0);

struct RunResult {
  std::vector<Pose2> estimate;
  double ate_m = 0.0;
  double odometry_ate_m = 0.0;
  double wall_s = 0.0;
  std::size_t processed = 0;
};

// Runs the filter over the log and scores it.
RunResult RunRbpf(const DegradedLog& log, const rbpf::RbpfConfig& config);

}  // namespace mwf::slam::bench
