// Detector + tracker over a ROS bag and CLEAR-MOT scoring (issue 3 "Evaluation"; the protocol of
// leg_tracker_benchmarks' clear_mot.py, see bag_run.hpp).
#include "bench/eval_tracking/bag_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "bench/eval_tracking/truth_frames.hpp"
#include "core/perception/leg_detector.hpp"
#include "core/slam/graph/laser_odometry.hpp"
#include "core/tracking/detector_input.hpp"
#include "hw/ros_msgs/bag_io.hpp"
#include "hw/ros_msgs/conversions.hpp"
#include "hw/ros_msgs/messages.hpp"
#include "hw/ros_msgs/ros_serialization.hpp"
#include "hw/ros_msgs/tf_tree.hpp"
#include "hw/rosbag/bag_reader.hpp"

namespace mwf::eval_tracking {
namespace {

// A chain link may move this much over the bag and still count as a fixed mount.
constexpr double kMountShiftTolerance_m = 0.01;
constexpr double kMountTurnTolerance_rad = 0.0175;  // 1 degree
// The scan plane may tilt this much from the base's plane (a level mount is ~0).
constexpr double kMountTiltTolerance_rad = 0.2;

MotObject FromPerson(const ros_msgs::Person& p) { return {p.id, {p.pose.position.x, p.pose.position.y}}; }

std::vector<MotObject> FromPeople(const ros_msgs::PersonArray& a, std::optional<double>* stamp_s) {
  const double t = a.header.stamp.ToSec();
  if (t > 0.0) *stamp_s = t;
  std::vector<MotObject> out;
  for (const ros_msgs::Person& p : a.people) out.push_back(FromPerson(p));
  return out;
}

// Base pose at time t from odometry sorted by stamp (linear interpolation, clamped at the ends).
Pose2 PoseAt(const std::vector<Odometry>& odom, double t) {
  if (odom.empty()) return {};
  if (t <= odom.front().stamp_s) return odom.front().pose;
  if (t >= odom.back().stamp_s) return odom.back().pose;
  const auto it = std::lower_bound(odom.begin(), odom.end(), t,
                                   [](const Odometry& o, double s) { return o.stamp_s < s; });
  const Odometry& b = *it;
  const Odometry& a = *(it - 1);
  const double span = b.stamp_s - a.stamp_s;
  const double u = span > 0.0 ? (t - a.stamp_s) / span : 0.0;
  return {a.pose.x + u * (b.pose.x - a.pose.x), a.pose.y + u * (b.pose.y - a.pose.y),
          WrapAngle(a.pose.theta + u * WrapAngle(b.pose.theta - a.pose.theta))};
}

// The scan frame on the odometry child frame: the option, the identity when both are one frame, or
// the /tf chain; *source says which.
Pose2 LaserMount(const rosbag::BagReader& bag, const std::string& bag_path, const BagRunOptions& opt,
                 const std::string& base_frame, const std::string& scan_frame, std::string* source) {
  if (opt.laser_in_base) {
    *source = "--laser-pose (given)";
    return *opt.laser_in_base;
  }
  const std::string base = ros_msgs::NormalizeFrameId(base_frame), laser = ros_msgs::NormalizeFrameId(scan_frame);
  if (base == laser) {
    *source = "identity: the scans' frame '" + laser + "' is the child frame of " + opt.odom_topic;
    return {};
  }
  const ros_msgs::TfTree tree = ros_msgs::ReadTfTree(bag);
  const std::string hint = "; give the mount with --laser-pose X Y THETA_RAD (the scan frame on the base)";
  std::optional<ros_msgs::Mount> m;
  try {
    m = tree.FindMount(base, laser);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(bag_path + ": " + e.what() + hint);
  }
  if (!m) {
    std::string frames;
    for (const std::string& f : tree.Frames()) frames += " " + f;
    throw std::runtime_error(bag_path + ": no /tf or /tf_static chain from '" + base + "' (child frame of " +
                             opt.odom_topic + ") to '" + laser + "' (frame of " + opt.scan_topic + "); tf frames:" +
                             (frames.empty() ? std::string(" none") : frames) + hint);
  }
  if (m->max_shift_m > kMountShiftTolerance_m || m->max_turn_rad > kMountTurnTolerance_rad) {
    char buf[160];
    std::snprintf(buf, sizeof buf, " moves in /tf (up to %.3f m and %.4f rad from its first value)", m->max_shift_m,
                  m->max_turn_rad);
    throw std::runtime_error(bag_path + ": the mount " + m->Describe() + buf + ": not a fixed mount" + hint);
  }
  if (m->tilt_rad > kMountTiltTolerance_rad) {
    char buf[96];
    std::snprintf(buf, sizeof buf, " tilts the scan plane by %.3f rad from the base's plane", m->tilt_rad);
    throw std::runtime_error(bag_path + ": the mount " + m->Describe() + buf +
                             " (an upside-down or tilted laser is not supported)" + hint);
  }
  *source = "/tf: " + m->Describe();
  return m->pose;
}

}  // namespace

bool InSector(const Eigen::Vector2d& p, double min_angle_rad, double max_angle_rad) {
  const double a = std::atan2(p.y(), p.x());
  return a >= min_angle_rad && a <= max_angle_rad;
}

std::vector<MotObject> DecodeTruthPeople(const rosbag::BagMessage& m, std::optional<double>* stamp_s) {
  stamp_s->reset();
  const rosbag::MessageType& type = m.type();
  if (type.md5sum == ros_msgs::PersonType().md5sum || type.name == ros_msgs::PersonType().name) {
    try {
      return {FromPerson(ros_msgs::DecodePerson(m.data))};
    } catch (const ros_msgs::DecodeError& e) {
      throw std::runtime_error("truth message of type " + type.name + ": " + e.what());
    }
  }
  if (type.md5sum == ros_msgs::PersonArrayType().md5sum) return FromPeople(ros_msgs::DecodePersonArray(m.data), stamp_s);
  // Unknown type name: by layout.
  try {
    std::vector<MotObject> out;
    for (const ros_msgs::Person& p : ros_msgs::DecodePeopleNoHeader(m.data)) out.push_back(FromPerson(p));
    return out;
  } catch (const ros_msgs::DecodeError&) {
  }
  if (m.data.size() == 7 * 8 + 4) return {FromPerson(ros_msgs::DecodePerson(m.data))};
  try {
    return FromPeople(ros_msgs::DecodePersonArray(m.data), stamp_s);  // same layout, other md5
  } catch (const ros_msgs::DecodeError& e) {
    throw std::runtime_error("truth message of type " + type.name +
                             " is neither a leg_tracker/Person, a PersonArray nor a header-less array of "
                             "{Pose, uint32 id}: " +
                             e.what());
  }
}

BagRunResult RunOnBag(const std::string& bag_path, const BagRunOptions& opt) {
  const rosbag::BagReader bag(bag_path);
  auto require = [&](const std::string& topic) {
    if (bag.FindConnection(topic) == nullptr) {
      std::string topics;
      for (const std::string& t : bag.Topics()) topics += " " + t;
      throw std::runtime_error(bag_path + ": no topic '" + topic + "' (topics:" + topics + ")");
    }
  };
  require(opt.scan_topic);
  if (!opt.truth_topic.empty()) require(opt.truth_topic);
  std::vector<Odometry> odom;
  std::string odom_child;
  if (!opt.odom_topic.empty()) {
    require(opt.odom_topic);
    for (const auto& m : ros_msgs::ReadTopic<ros_msgs::OdometryMsg>(bag, opt.odom_topic)) {
      if (odom.empty()) odom_child = m.msg.child_frame_id;
      odom.push_back(ros_msgs::OdometryToMwf(m.msg));
    }
    if (odom.empty()) throw std::runtime_error(bag_path + ": no message on '" + opt.odom_topic + "'");
    std::stable_sort(odom.begin(), odom.end(), [](const Odometry& a, const Odometry& b) { return a.stamp_s < b.stamp_s; });
  }

  BagRunResult res;
  std::vector<TruthMessage> pending;
  std::vector<std::string> topics = {opt.scan_topic};
  if (!opt.truth_topic.empty()) topics.push_back(opt.truth_topic);
  bool last_scan_bad = false;  // the last scan record could not be used
  bag.ForEach(
      [&](const rosbag::BagMessage& m) {
        if (m.topic() == opt.scan_topic) {
          last_scan_bad = true;
          try {
            LaserScan s = ros_msgs::DecodeLaserScan(m.data);
            if (CheckScanConsistency(s).has_value()) {
              ++res.bad_scans;
              return;
            }
            res.scans.push_back(std::move(s));
            last_scan_bad = false;
          } catch (const ros_msgs::DecodeError&) {
            ++res.bad_scans;
          }
          return;
        }
        // Its scan was dropped: no frame to score it in (bench/eval_tracking/README.md, "Not covered").
        if (last_scan_bad) {
          ++res.truth_after_bad_scan;
          return;
        }
        TruthMessage t;
        t.scan_before = static_cast<long>(res.scans.size()) - 1;
        try {
          t.people = DecodeTruthPeople(m, &t.stamp_s);
        } catch (const std::runtime_error& e) {
          char at[64];
          std::snprintf(at, sizeof at, " at record time %.6f s: ", m.time.ToSec());
          throw std::runtime_error(bag_path + ": topic '" + opt.truth_topic + "'" + at + e.what());
        }
        pending.push_back(std::move(t));
      },
      topics);
  if (res.scans.empty()) throw std::runtime_error(bag_path + ": no usable scan on '" + opt.scan_topic + "'");

  // The tracking frame: odometry (through the mount), laser odometry, or the scan (or base) frame.
  std::vector<Pose2> laser_odom;
  if (!opt.odom_topic.empty()) {
    res.laser_in_base = LaserMount(bag, bag_path, opt, odom_child, res.scans.front().frame_id, &res.mount_source);
    res.tracking_frame = "odom";
  } else {
    if (opt.laser_in_base) res.laser_in_base = *opt.laser_in_base;
    res.mount_source = opt.laser_in_base ? "--laser-pose (given; no odometry)" : "none (no odometry)";
    if (opt.laser_odometry) {
      slam::graph::GraphSlamConfig gc;
      gc.laser_in_base = res.laser_in_base;
      laser_odom = slam::graph::LaserOdometry(res.scans, gc);
      res.tracking_frame = "laser odometry";
    } else {
      res.tracking_frame = opt.laser_in_base ? "base" : "scan";
    }
  }

  // Detector with the configured or default forest.
  perception::PerceptionConfig pcfg = opt.perception;
  if (pcfg.model_path.empty()) pcfg.model_path = perception::DefaultModelPath(res.scans.front().angle_increment);
  res.model_path = pcfg.model_path;
  const perception::LegDetector detector(pcfg);
  tracking::Tracker tracker(opt.tracker);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < res.scans.size(); ++k) {
    const LaserScan& s = res.scans[k];
    ScanFrame f;
    f.stamp_s = s.stamp_s;
    f.scan_in_odom = (laser_odom.empty() ? PoseAt(odom, s.stamp_s) : laser_odom[k]) * res.laser_in_base;
    f.accepted = tracking::TrackScan(detector, tracker, s, f.scan_in_odom);
    f.people_in_odom = tracker.People();
    res.frames.push_back(std::move(f));
  }
  const double total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  res.mean_step_ms = total_ms / static_cast<double>(res.scans.size());
  res.tracker_stats = tracker.Stats();
  if (opt.truth_topic.empty()) return res;

  // Truth → one frame per scan, then CLEAR-MOT at every scan.
  std::vector<double> stamps;
  for (const ScanFrame& f : res.frames) stamps.push_back(f.stamp_s);
  res.truth_messages = pending.size();
  TruthPerScan per_scan;
  try {
    per_scan = GroupTruthByScan(pending, stamps);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(bag_path + ": topic '" + opt.truth_topic + "': " + e.what());
  }
  res.truth_unmatched = per_scan.unmatched;
  ClearMot mot(opt.mot);
  for (std::size_t k = 0; k < res.frames.size(); ++k) {
    std::vector<MotObject> truth, hyps;
    for (const MotObject& o : per_scan.people[k])
      if (InSector(o.position, opt.min_angle_rad, opt.max_angle_rad)) truth.push_back(o);
    for (const PersonTrack& t : tracking::PeopleInFrame(res.frames[k].people_in_odom, res.frames[k].scan_in_odom))
      if (InSector(t.position, opt.min_angle_rad, opt.max_angle_rad)) hyps.push_back({t.id, t.position});
    res.scored.push_back({k, mot.AddFrame(truth, hyps)});
    if (!per_scan.people[k].empty()) res.truth.push_back({k, std::move(per_scan.people[k])});
  }
  res.mot = mot.Result();
  return res;
}

}  // namespace mwf::eval_tracking
