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
#include "core/pipeline/pipeline.hpp"
#include "core/runner/recording.hpp"
#include "core/runner/runner.hpp"
#include "core/tracking/tracker.hpp"
#include "hw/recordings/bag_recording.hpp"
#include "hw/ros_msgs/messages.hpp"
#include "hw/ros_msgs/ros_serialization.hpp"
#include "hw/rosbag/bag_reader.hpp"

namespace mwf::eval_tracking {
namespace {

MotObject FromPerson(const ros_msgs::Person& p) { return {p.id, {p.pose.position.x, p.pose.position.y}}; }

std::vector<MotObject> FromPeople(const ros_msgs::PersonArray& a, std::optional<double>* stamp_s) {
  const double t = a.header.stamp.ToSec();
  if (t > 0.0) *stamp_s = t;
  std::vector<MotObject> out;
  for (const ros_msgs::Person& p : a.people) out.push_back(FromPerson(p));
  return out;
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

namespace {

// The tracker's state after every scan, in scan order (skipped scans included, with the last
// known scan pose: their tracks are those of the scan before).
class FrameSink : public runner::Sink {
 public:
  explicit FrameSink(std::vector<ScanFrame>& frames, const Pose2& laser_in_base)
      : frames_(frames), last_scan_in_odom_(Pose2{} * laser_in_base) {}
  void OnScan(const runner::ScanStep& step) override {
    if (step.result.used) last_scan_in_odom_ = step.result.scan_in_odom;
    ScanFrame f;
    f.stamp_s = step.scan.stamp_s;
    f.scan_in_odom = last_scan_in_odom_;
    f.accepted = step.result.used;
    f.people_in_odom = step.pipeline.tracker().People();
    frames_.push_back(std::move(f));
  }

 private:
  std::vector<ScanFrame>& frames_;
  Pose2 last_scan_in_odom_;
};

}  // namespace

BagRunResult RunOnBag(const std::string& bag_path, const BagRunOptions& opt) {
  BagRunResult res;
  std::vector<TruthMessage> pending;
  recordings::BagRecordingOptions ro;
  ro.scan_topic = opt.scan_topic;
  ro.odom_topic = opt.odom_topic;
  ro.laser_in_base = opt.laser_in_base;
  if (!opt.truth_topic.empty()) ro.other_topics = {opt.truth_topic};
  ro.on_other = [&](const rosbag::BagMessage& m, std::size_t scans_kept, bool last_scan_dropped) {
    // Its scan was dropped: no frame to score it in (bench/eval_tracking/README.md, "Not covered").
    if (last_scan_dropped) {
      ++res.truth_after_bad_scan;
      return;
    }
    TruthMessage t;
    t.scan_before = static_cast<long>(scans_kept) - 1;
    try {
      t.people = DecodeTruthPeople(m, &t.stamp_s);
    } catch (const std::runtime_error& e) {
      char at[64];
      std::snprintf(at, sizeof at, " at record time %.6f s: ", m.time.ToSec());
      throw std::runtime_error(bag_path + ": topic '" + opt.truth_topic + "'" + at + e.what());
    }
    pending.push_back(std::move(t));
  };
  recordings::BagRecording bag = recordings::LoadBagRecording(bag_path, ro);
  runner::Recording& rec = bag.recording;
  res.bad_scans = bag.bad_scans;
  res.laser_in_base = rec.info.laser_in_base;
  res.mount_source = rec.info.laser_in_base_source;

  // The tracking frame: odometry (through the mount), laser odometry, or the scan (or base) frame.
  if (!opt.odom_topic.empty()) {
    res.tracking_frame = "odom";
  } else if (opt.laser_odometry) {
    runner::UseLaserOdometry(rec);
    res.tracking_frame = "laser odometry";
  } else {
    runner::MakeStationary(rec);
    res.tracking_frame = opt.laser_in_base ? "base" : "scan";
  }

  // Detector (the configured forest, or the shipped one for the scanner) and tracker, no SLAM.
  pipeline::PipelineConfig pc;
  pc.perception = opt.perception;
  perception::ChooseLegModel(pc.perception, rec.info.angle_increment_rad);
  pc.tracker = opt.tracker;
  pc.laser_in_base = res.laser_in_base;
  res.model_path = pc.perception.model_path;
  pipeline::Pipeline pipe(pc, perception::LegDetector(pc.perception), nullptr);
  runner::Runner runner(pipe);
  FrameSink frames(res.frames, res.laser_in_base);
  runner.AddSink(&frames);
  runner::RecordingSource source(rec);
  const auto t0 = std::chrono::steady_clock::now();
  runner.Run(source);
  const double total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  res.mean_step_ms = total_ms / static_cast<double>(rec.scans.size());
  res.tracker_stats = pipe.tracker().Stats();
  res.scans = std::move(rec.scans);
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
