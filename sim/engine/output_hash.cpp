#include "sim/engine/output_hash.hpp"

namespace mwf::sim {

void OutputHash::OnOdometry(const Odometry& o) {
  Add('o');
  Add(o.stamp_s);
  Add(o.pose);
  Add(o.twist);
  ++odometry_;
}

void OutputHash::OnScan(const ScanFrame& f) {
  Add('s');
  Add(f.scan.stamp_s);
  for (float r : f.scan.ranges) Add(r);
  for (const auto& l : f.labels) {
    Add(static_cast<std::uint8_t>(l.kind));
    Add(l.person_id);
    Add(l.leg);
  }
  Add(f.truth.robot_pose);
  Add(f.truth.robot_velocity);
  for (const auto& p : f.truth.people) {
    Add(p.position.x()), Add(p.position.y()), Add(p.velocity.x()), Add(p.velocity.y());
    for (const auto& leg : p.legs) Add(leg.center.x()), Add(leg.center.y());
  }
  Add(f.truth.contacts.static_begun);
  Add(f.truth.contacts.person_begun);
  ++scans_;
}

void OutputHash::OnCommand(double stamp_s, const Twist& cmd) {
  Add('c');
  Add(stamp_s);
  Add(cmd);
}

}  // namespace mwf::sim
