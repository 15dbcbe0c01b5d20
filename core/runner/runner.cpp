#include "core/runner/runner.hpp"

#include <stdexcept>

namespace mwf::runner {

Runner::Runner(pipeline::Pipeline& pipeline, std::optional<follow::FollowerConfig> follow) : pipe_(pipeline) {
  if (follow) follower_.emplace(*follow);
}

void Runner::Run(Source& source) {
  if (follower_ && !source.TakesCommands())
    throw std::invalid_argument(source.Info().name + ": the " + source.Info().kind +
                                " source drives no robot; following needs a source that takes commands");
  source_ = &source;
  source.Run(*this);
  source_ = nullptr;
}

void Runner::OnOdometry(const Odometry& odom) {
  pipe_.AddOdometry(odom);
  if (follower_) Control(odom);
}

void Runner::OnScan(const LaserScan& scan, const Odometry* odom_at_scan) {
  last_result_ = pipe_.AddScan(scan, odom_at_scan);
  last_scan_ = scan;
  const ScanStep step{scan, last_result_, pipe_};
  for (Sink* s : sinks_) s->OnScan(step);
}

void Runner::Control(const Odometry& odom) {
  const double now_s = odom.stamp_s;
  follow::FollowerInput in;
  in.now_s = now_s;
  in.robot_in_odom = odom.pose;
  in.last_scan_stamp_s = pipe_.last_scan_stamp();
  in.last_odom_stamp_s = pipe_.last_odom_stamp();
  // People are in the odometry frame, as of the last scan (at most one scan period old).
  if (last_result_.used) in.people = last_result_.people;
  in.raw_scan = last_scan_ ? &*last_scan_ : nullptr;
  in.laser_in_base = pipe_.config().laser_in_base;
  const follow::FollowerOutput out = follower_->Update(in);
  source_->Command(out.command);
  pipe_.SetExpectedPerson(follower_->selector().ExpectedRegion(now_s, odom.pose));
  const ControlStep step{now_s, out, last_result_.used ? &last_result_ : nullptr};
  for (Sink* s : sinks_) s->OnControl(step);
}

}  // namespace mwf::runner
