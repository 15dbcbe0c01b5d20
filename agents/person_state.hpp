// The state of one simulated pedestrian at one instant, as the simulator needs it to place the two
// leg bodies and as ground truth records it (world frame, SI units).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

namespace mwf::agents {

struct LegState {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();    // m
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s
  double radius_m = 0.06;
};

enum class Role { kLeader, kWalker, kBystander };

struct PersonState {
  std::string name;                                    // scenario name of the person
  int id = 0;                                          // 1-based index, stable for the run
  Role role = Role::kWalker;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // body centre (mid-hip), m
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s
  double heading_rad = 0.0;
  std::array<LegState, 2> legs;                        // [0] left, [1] right
  // > 0: the person wears a skirt or long coat whose hem, at laser height, is the stadium (capsule)
  // of this half-width around the two leg centres: the laser sees one wider cluster, not two legs.
  // The hem is seen by the laser only (the legs alone touch the robot).
  double skirt_radius_m = 0.0;
  bool walking = false;                                // false while standing or waiting
  bool finished = false;                               // route done
  bool gone = false;                                   // left the world (PersonSpec::leaves_at_end)
};

}  // namespace mwf::agents
