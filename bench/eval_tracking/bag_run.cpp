// Detector + tracker over a ROS bag and CLEAR-MOT scoring (issue 3 "Evaluation").
#include "bench/eval_tracking/bag_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/perception/leg_detector.hpp"
#include "core/tracking/detector_input.hpp"
#include "hw/ros_msgs/bag_io.hpp"
#include "hw/ros_msgs/conversions.hpp"
#include "hw/ros_msgs/messages.hpp"
#include "hw/ros_msgs/ros_serialization.hpp"
#include "hw/rosbag/bag_reader.hpp"

namespace mwf::eval_tracking {
namespace {

// Header-less PersonArray: uint32 count, then per person 7 float64 (pose) and a uint32 id.
std::vector<MotObject> DecodeHeaderless(std::span<const std::uint8_t> data) {
  ros_msgs::RosReader r(data, "people array without header");
  std::vector<MotObject> out(r.GetLength("people", 7 * 8 + 4));
  for (MotObject& o : out) {
    const double x = r.Get<double>("people[].pose.position.x");
    const double y = r.Get<double>("people[].pose.position.y");
    for (int i = 0; i < 5; ++i) r.Get<double>("people[].pose");
    o.id = r.Get<std::uint32_t>("people[].id");
    o.position = {x, y};
  }
  r.ExpectEnd();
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

}  // namespace

bool InSector(const Eigen::Vector2d& p, double min_angle_rad, double max_angle_rad) {
  const double a = std::atan2(p.y(), p.x());
  return a >= min_angle_rad && a <= max_angle_rad;
}

std::vector<MotObject> DecodeTruthPeople(const rosbag::BagMessage& m, double* stamp_s) {
  *stamp_s = 0.0;
  if (m.type().md5sum == ros_msgs::PersonArrayType().md5sum) {
    const ros_msgs::PersonArray a = ros_msgs::DecodePersonArray(m.data);
    *stamp_s = a.header.stamp.ToSec();
    std::vector<MotObject> out;
    for (const ros_msgs::Person& p : a.people) out.push_back({p.id, {p.pose.position.x, p.pose.position.y}});
    return out;
  }
  try {
    return DecodeHeaderless(m.data);
  } catch (const ros_msgs::DecodeError&) {
  }
  try {
    const ros_msgs::PersonArray a = ros_msgs::DecodePersonArray(m.data);  // same layout, other md5
    *stamp_s = a.header.stamp.ToSec();
    std::vector<MotObject> out;
    for (const ros_msgs::Person& p : a.people) out.push_back({p.id, {p.pose.position.x, p.pose.position.y}});
    return out;
  } catch (const ros_msgs::DecodeError& e) {
    throw std::runtime_error("truth message of type " + m.type().name +
                             " is neither a PersonArray nor a header-less array of {Pose, uint32 id}: " + e.what());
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
  if (!opt.odom_topic.empty()) {
    require(opt.odom_topic);
    odom = ros_msgs::ReadOdometry(bag, opt.odom_topic);
    std::stable_sort(odom.begin(), odom.end(), [](const Odometry& a, const Odometry& b) { return a.stamp_s < b.stamp_s; });
  }

  BagRunResult res;
  struct PendingTruth {
    long scan_before;  // index of the last scan before it in the bag, -1 if none
    double stamp_s;
    std::vector<MotObject> people;
  };
  std::vector<PendingTruth> pending;
  std::vector<std::string> topics = {opt.scan_topic};
  if (!opt.truth_topic.empty()) topics.push_back(opt.truth_topic);
  bag.ForEach(
      [&](const rosbag::BagMessage& m) {
        if (m.topic() == opt.scan_topic) {
          try {
            LaserScan s = ros_msgs::DecodeLaserScan(m.data);
            if (CheckScanConsistency(s).has_value()) {
              ++res.bad_scans;
              return;
            }
            res.scans.push_back(std::move(s));
          } catch (const ros_msgs::DecodeError&) {
            ++res.bad_scans;
          }
          return;
        }
        double stamp = 0.0;
        std::vector<MotObject> people = DecodeTruthPeople(m, &stamp);
        pending.push_back({static_cast<long>(res.scans.size()) - 1, stamp, std::move(people)});
      },
      topics);
  if (res.scans.empty()) throw std::runtime_error(bag_path + ": no usable scan on '" + opt.scan_topic + "'");

  // Detector with the configured or default forest.
  perception::PerceptionConfig pcfg = opt.perception;
  if (pcfg.model_path.empty()) pcfg.model_path = perception::DefaultModelPath(res.scans.front().angle_increment);
  res.model_path = pcfg.model_path;
  const perception::LegDetector detector(pcfg);
  tracking::Tracker tracker(opt.tracker);
  const auto t0 = std::chrono::steady_clock::now();
  for (const LaserScan& s : res.scans) {
    ScanFrame f;
    f.stamp_s = s.stamp_s;
    f.scan_in_odom = PoseAt(odom, s.stamp_s);
    f.accepted = tracking::TrackScan(detector, tracker, s, f.scan_in_odom);
    f.people_in_odom = tracker.People();
    res.frames.push_back(std::move(f));
  }
  const double total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  res.mean_step_ms = total_ms / static_cast<double>(res.scans.size());
  res.tracker_stats = tracker.Stats();

  // Truth → scan, then CLEAR-MOT at the annotated scans only.
  ClearMot mot(opt.mot);
  for (PendingTruth& p : pending) {
    long idx = p.scan_before;
    if (p.stamp_s > 0.0) {
      const auto it = std::lower_bound(res.frames.begin(), res.frames.end(), p.stamp_s,
                                       [](const ScanFrame& f, double t) { return f.stamp_s < t; });
      idx = static_cast<long>(it - res.frames.begin());
      if (idx == static_cast<long>(res.frames.size()) ||
          (idx > 0 && p.stamp_s - res.frames[idx - 1].stamp_s < res.frames[idx].stamp_s - p.stamp_s))
        --idx;
    }
    if (idx < 0) {
      ++res.truth_unmatched;
      continue;
    }
    const ScanFrame& f = res.frames[static_cast<std::size_t>(idx)];
    std::vector<MotObject> truth, hyps;
    for (const MotObject& o : p.people)
      if (InSector(o.position, opt.min_angle_rad, opt.max_angle_rad)) truth.push_back(o);
    for (const PersonTrack& t : tracking::PeopleInFrame(f.people_in_odom, f.scan_in_odom))
      if (InSector(t.position, opt.min_angle_rad, opt.max_angle_rad)) hyps.push_back({t.id, t.position});
    mot.AddFrame(truth, hyps);
    res.truth.push_back({static_cast<std::size_t>(idx), std::move(p.people)});
  }
  res.mot = mot.Result();
  return res;
}

}  // namespace mwf::eval_tracking
