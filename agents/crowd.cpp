#include "agents/crowd.hpp"

#include <algorithm>
#include <cmath>

namespace mwf::agents {

Crowd::Crowd(const std::vector<PersonSpec>& specs, const Rng& rng) : specs_(specs) {
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const PersonSpec& s = specs_[i];
    Rng r = rng.Child(s.name);
    GaitParams g;
    g.leg_radius_m = s.leg_radius_m;
    g.hip_width_m = s.hip_width_m;
    g.cadence_factor = std::clamp(1.0 + r.Normal(0.0, s.cadence_jitter), 0.85, 1.15);
    g.first_swing_leg = static_cast<int>(r.Next() >> 63);
    // Clothing (crowd.hpp): drawn after the gait so the gait draws are unchanged by it.
    const double clothing = r.Uniform(), width = r.Uniform();
    double skirt_radius_m = 0.0;
    if (clothing < s.skirt_probability) {
      skirt_radius_m = 0.10 + 0.04 * width;
    } else if (s.trouser_extra_max_m > 0.0) {
      const double lo = std::max(0.03, s.leg_radius_m - 0.01);
      const double hi = std::min(s.leg_radius_m + s.trouser_extra_max_m, 0.5 * s.hip_width_m - 0.005);
      g.leg_radius_m = std::max(lo, lo + (hi - lo) * width);
    }
    FollowerLimits lim;
    lim.default_speed_mps = s.speed_mps;
    lim.accel_mps2 = s.accel_mps2;
    lim.turn_radius_m = s.turn_radius_m;
    Agent a;
    a.body = RouteFollower(s.start.Translation(), s.start.theta, s.route, lim);
    a.gait = Gait(g, s.start.Translation(), s.start.theta);
    agents_.push_back(a);
    PersonState st;
    st.name = s.name;
    st.id = static_cast<int>(i) + 1;
    st.role = s.role;
    st.skirt_radius_m = skirt_radius_m;
    states_.push_back(st);
    Fill(i, s.start.Translation(), a.gait.Legs(), 0.0);
  }
}

void Crowd::Step(double t_s, double dt_s, const Pose2& robot_pose) {
  const Eigen::Vector2d robot = robot_pose.Translation();
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const PersonSpec& s = specs_[i];
    Agent& a = agents_[i];
    const Eigen::Vector2d before = a.body.Position();
    const std::array<LegState, 2> legs_before = a.gait.Legs();
    if (!a.started) {
      const Trigger& tr = s.trigger;
      const bool near = tr.use_robot_point && (robot - tr.robot_point).norm() <= tr.robot_within_m;
      const bool timed = tr.use_robot_point ? (tr.time_s > 0.0 && t_s >= tr.time_s) : t_s >= tr.time_s;
      a.started = near || timed;
    }
    const double d_robot = (before - robot).norm();
    if (s.role == Role::kLeader) {
      if (a.waiting && d_robot < s.resume_distance_m) a.waiting = false;
      else if (!a.waiting && d_robot > s.wait_distance_m) a.waiting = true;
    }
    bool yield = false;
    if (s.yield_distance_m > 0.0) {
      const double h = a.body.Heading();
      const Eigen::Vector2d rel = robot - before;
      const double lon = rel.x() * std::cos(h) + rel.y() * std::sin(h);
      const double lat = -rel.x() * std::sin(h) + rel.y() * std::cos(h);
      const double v = a.body.Speed(), brake = v * v / (2.0 * s.accel_mps2);
      yield = lon > 0.0 && lon < s.yield_distance_m + brake && std::abs(lat) < s.yield_half_width_m;
    }
    a.body.Step(dt_s, !a.started || a.waiting || yield);
    a.gait.Step(dt_s, a.body.Position(), a.body.Heading(), a.body.Speed());
    Fill(i, before, legs_before, dt_s);
  }
}

void Crowd::Fill(std::size_t i, const Eigen::Vector2d& prev_position, const std::array<LegState, 2>& prev_legs,
                 double dt_s) {
  const Agent& a = agents_[i];
  PersonState& st = states_[i];
  st.position = a.body.Position();
  st.velocity = dt_s > 0.0 ? Eigen::Vector2d((st.position - prev_position) / dt_s) : Eigen::Vector2d::Zero();
  st.heading_rad = a.body.Heading();
  st.legs = a.gait.Legs();
  for (int k = 0; k < 2; ++k)
    st.legs[k].velocity = dt_s > 0.0 ? Eigen::Vector2d((st.legs[k].center - prev_legs[k].center) / dt_s)
                                     : Eigen::Vector2d::Zero();
  st.walking = a.body.Speed() > 0.0 || a.gait.Stepping();
  st.finished = a.body.Finished() && !a.gait.Stepping();
  st.gone = st.finished && specs_[i].leaves_at_end;
}

}  // namespace mwf::agents
