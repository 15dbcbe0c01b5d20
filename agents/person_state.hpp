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
  bool walking = false;                                // false while standing or waiting
  bool finished = false;                               // route done
  bool gone = false;                                   // left the world (PersonSpec::leaves_at_end)
};

}  // namespace mwf::agents
