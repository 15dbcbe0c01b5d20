// Command-line options shared by `mwf track` and `mwf eval-tracking` (CLI11; included by the
// commands in bench/cli only).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "bench/cli/module_params.hpp"
#include "bench/eval_tracking/bag_outputs.hpp"
#include "bench/eval_tracking/bag_run.hpp"

namespace mwf::eval_tracking {

struct BagCliArgs {
  std::string bag, model;
  cli::ParamArgs params;  // --config, --set
  std::vector<double> laser_pose;  // --laser-pose x y theta (as `mwf slam`)
  BagRunOptions o;
};

// The bag argument and --scan-topic, --odom-topic, --no-laser-odometry, --model, --laser-pose, and the
// module parameters (--config, --set) as every command takes them.
inline void AddBagCliOptions(CLI::App* c, BagCliArgs& a) {
  c->add_option("bag", a.bag, "ROS 1 bag (format 2.0)")->required();
  c->add_option("--scan-topic", a.o.scan_topic, "sensor_msgs/LaserScan topic")->required();
  c->add_option("--odom-topic", a.o.odom_topic,
                "nav_msgs/Odometry topic: track in its frame (default: in the frame of laser odometry, "
                "the scans matched to each other)");
  c->add_flag("!--no-laser-odometry", a.o.laser_odometry,
              "without --odom-topic, track in the scan frame itself instead of estimating its motion");
  c->add_option("--laser-pose", a.laser_pose,
                "laser pose on the base (the /odom child frame): X Y THETA_RAD (default: from the bag's /tf chain "
                "from the odometry child frame to the scans' frame_id; an error when /tf has none)")
      ->expected(3);
  c->add_option("--model", a.model, "leg forest model (default: the shipped one for the scan resolution)");
  cli::AddParamOptions(c, a.params, false);
}

// Applies --config, --set, --model and --laser-pose to the run options (the perception and tracker
// sections; the leg model for the bag's scanner unless --model or perception.model_path names one).
inline BagRunOptions ResolveBagCliArgs(const BagCliArgs& a) {
  BagRunOptions o = a.o;
  const runner::ModuleConfigs m = cli::LoadModuleConfigs(cli::ParamOverrides(a.params, "none"), runner::SourceInfo{});
  o.perception = m.pipeline.perception;
  o.tracker = m.pipeline.tracker;
  if (!a.model.empty()) o.perception.model_path = a.model;
  if (a.laser_pose.size() == 3) o.laser_in_base = Pose2{a.laser_pose[0], a.laser_pose[1], a.laser_pose[2]};
  return o;
}

}  // namespace mwf::eval_tracking
