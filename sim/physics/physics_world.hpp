// The Box2D world of a simulation: static structure from world::Geometry, kinematic leg bodies that
// follow the pedestrians, one dynamic robot body, contact counting and labelled ray casts.
#pragma once

#include <box2d/box2d.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "agents/person_state.hpp"
#include "core/types/pose2.hpp"
#include "sim/physics/beam_sweep.hpp"
#include "sim/physics/labels.hpp"
#include "sim/scenario/geometry.hpp"

namespace mwf::sim {

// Contacts the robot began with other bodies since the world was built (a contact that persists
// over many steps counts once), and how many are touching now.
struct ContactCounts {
  int static_begun = 0;
  int person_begun = 0;
  int touching_now = 0;
};

// Result of one ray cast: distance to the first labelled fixture, or none.
struct RayHit {
  bool hit = false;
  double range_m = 0.0;
  BeamLabel label;
};

class PhysicsWorld {
 public:
  // Builds the static body: walls as two-sided edges, convex solids of <= 8 vertices as polygons
  // (others as closed loops of two-sided edges), posts as circles; all tagged kTagStatic.
  explicit PhysicsWorld(const world::Geometry& geometry);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Adds the robot: a dynamic box of length_m (along x) × width_m centred on the base frame, at
  // `pose`, with total mass mass_kg. Only one robot per world.
  b2Body* AddRobot(double length_m, double width_m, double mass_kg, const Pose2& pose);
  b2Body* robot() const { return robot_; }

  // Sets where every person's legs must be after the next Step(dt): a leg seen for the first time
  // is created there at once; others get the velocity that carries them there in dt seconds.
  void MoveLegsTo(const std::vector<agents::PersonState>& people, double dt_s);

  // Advances the physics by dt_s (8 velocity, 3 position iterations).
  void Step(double dt_s);

  // First labelled fixture along the ray from `origin` in unit direction `dir` within max_range_m
  // (robot fixtures are ignored).
  RayHit CastRay(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double max_range_m) const;

  // Casts every beam of `fan` from the sensor pose (world frame) against the static structure and
  // the legs as they are now: true ranges (m) of hits closer than max_range_m, +Inf and
  // HitKind::kNothing where a beam hits nothing. Same hits as CastRay per beam (beam_sweep.hpp),
  // except that the laser also sees skirt hems (PersonState::skirt_radius_m: circles of that radius
  // at both leg centres and their two outer tangents, labelled as the person's legs), which have
  // no Box2D body.
  void CastScan(const BeamFan& fan, const Pose2& sensor, double max_range_m, std::vector<double>* ranges,
                std::vector<BeamLabel>* labels) const;

  const ContactCounts& contacts() const { return listener_.counts; }
  b2World& box2d() { return world_; }
  int static_fixture_count() const { return static_fixtures_; }

 private:
  struct Listener : b2ContactListener {
    ContactCounts counts;
    void BeginContact(b2Contact* contact) override;
    void EndContact(b2Contact* contact) override;
  };
  struct LegBody {
    int person_id;
    int leg;
    b2Body* body;
    double skirt_radius_m;  // agents::PersonState::skirt_radius_m (laser only)
  };

  void AddEdge(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  void AddSolid(const world::Solid& solid);
  LegBody* FindLeg(int person_id, int leg);

  b2World world_;
  Listener listener_;
  b2Body* static_body_ = nullptr;
  b2Body* robot_ = nullptr;
  std::vector<LegBody> legs_;
  int static_fixtures_ = 0;
  std::vector<SweepSegment> static_segments_;
  std::vector<SweepCircle> static_circles_;
  mutable std::vector<SweepCircle> leg_circles_;  // scratch for CastScan
  mutable std::vector<SweepSegment> leg_segments_;  // scratch for CastScan (skirt hems)
  mutable std::vector<std::uintptr_t> tags_;      // scratch for CastScan
};

}  // namespace mwf::sim
