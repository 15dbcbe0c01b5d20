#include "sim/physics/physics_world.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace mwf::sim {
namespace {

b2Vec2 V(const Eigen::Vector2d& p) { return {static_cast<float>(p.x()), static_cast<float>(p.y())}; }

// True when the polygon (counter-clockwise or clockwise) is strictly convex.
bool IsConvex(const std::vector<Eigen::Vector2d>& pts) {
  const std::size_t n = pts.size();
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e1 = pts[(i + 1) % n] - pts[i];
    const Eigen::Vector2d e2 = pts[(i + 2) % n] - pts[(i + 1) % n];
    const double cross = e1.x() * e2.y() - e1.y() * e2.x();
    if (std::abs(cross) < 1e-9) return false;
    const int s = cross > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return true;
}

// Closest-hit ray callback that skips untagged and robot fixtures.
class ClosestHit : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    const std::uintptr_t tag = fixture->GetUserData().pointer;
    if (tag == kTagNone || tag == kTagRobot) return -1.0f;
    if (fraction < best_fraction) {
      best_fraction = fraction;
      best_tag = tag;
    }
    return fraction;
  }
  float best_fraction = 2.0f;
  std::uintptr_t best_tag = kTagNone;
};

}  // namespace

PhysicsWorld::PhysicsWorld(const world::Geometry& geometry) : world_(b2Vec2(0.0f, 0.0f)) {
  world_.SetContactListener(&listener_);
  b2BodyDef def;
  def.type = b2_staticBody;
  static_body_ = world_.CreateBody(&def);
  for (const auto& wall : geometry.walls) {
    const std::size_t n = wall.points.size();
    for (std::size_t i = 0; i + 1 < n; ++i) AddEdge(wall.points[i], wall.points[i + 1]);
    if (wall.closed && n > 2) AddEdge(wall.points[n - 1], wall.points[0]);
  }
  for (const auto& solid : geometry.solids) AddSolid(solid);
  for (const auto& post : geometry.posts) {
    b2CircleShape circle;
    circle.m_p = V(post.center);
    circle.m_radius = static_cast<float>(post.radius_m);
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.userData.pointer = kTagStatic;
    static_body_->CreateFixture(&fd);
    ++static_fixtures_;
    static_circles_.push_back({post.center, post.radius_m, kTagStatic});
  }
}

PhysicsWorld::~PhysicsWorld() { world_.SetContactListener(nullptr); }

void PhysicsWorld::AddEdge(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  if ((a - b).norm() < 1e-6) return;  // Box2D rejects zero-length edges
  b2EdgeShape edge;
  edge.SetTwoSided(V(a), V(b));
  static_segments_.push_back({a, b, kTagStatic});
  b2FixtureDef fd;
  fd.shape = &edge;
  fd.userData.pointer = kTagStatic;
  static_body_->CreateFixture(&fd);
  ++static_fixtures_;
}

void PhysicsWorld::AddSolid(const world::Solid& solid) {
  const auto& pts = solid.points;
  if (pts.size() >= 3 && pts.size() <= static_cast<std::size_t>(b2_maxPolygonVertices) && IsConvex(pts)) {
    b2Vec2 v[b2_maxPolygonVertices];
    for (std::size_t i = 0; i < pts.size(); ++i) v[i] = V(pts[i]);
    b2PolygonShape poly;
    poly.Set(v, static_cast<int32>(pts.size()));
    if (poly.m_count == static_cast<int32>(pts.size())) {  // Set keeps every vertex: no welding
      b2FixtureDef fd;
      fd.shape = &poly;
      fd.userData.pointer = kTagStatic;
      static_body_->CreateFixture(&fd);
      ++static_fixtures_;
      for (std::size_t i = 0; i < pts.size(); ++i) static_segments_.push_back({pts[i], pts[(i + 1) % pts.size()], kTagStatic});
      return;
    }
  }
  // Concave, large or degenerate: its outline as two-sided edges (the robot starts outside solids).
  for (std::size_t i = 0; i < pts.size(); ++i) AddEdge(pts[i], pts[(i + 1) % pts.size()]);
}

b2Body* PhysicsWorld::AddRobot(double length_m, double width_m, double mass_kg, const Pose2& pose) {
  if (robot_ != nullptr) throw std::logic_error("PhysicsWorld: robot already added");
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(static_cast<float>(pose.x), static_cast<float>(pose.y));
  def.angle = static_cast<float>(pose.theta);
  def.bullet = true;
  robot_ = world_.CreateBody(&def);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(length_m / 2), static_cast<float>(width_m / 2));
  b2FixtureDef fd;
  fd.shape = &box;
  fd.density = static_cast<float>(mass_kg / (length_m * width_m));
  fd.friction = 0.3f;
  fd.userData.pointer = kTagRobot;
  robot_->CreateFixture(&fd);
  return robot_;
}

PhysicsWorld::LegBody* PhysicsWorld::FindLeg(int person_id, int leg) {
  for (auto& l : legs_)
    if (l.person_id == person_id && l.leg == leg) return &l;
  return nullptr;
}

void PhysicsWorld::MoveLegsTo(const std::vector<agents::PersonState>& people, double dt_s) {
  for (const auto& person : people) {
    for (int leg = 0; leg < 2; ++leg) {
      const auto& state = person.legs[static_cast<std::size_t>(leg)];
      const b2Vec2 target = V(state.center);
      LegBody* existing = FindLeg(person.id, leg);
      if (existing == nullptr) {
        b2BodyDef def;
        def.type = b2_kinematicBody;
        def.position = target;
        b2Body* body = world_.CreateBody(&def);
        b2CircleShape circle;
        circle.m_radius = static_cast<float>(state.radius_m);
        b2FixtureDef fd;
        fd.shape = &circle;
        fd.userData.pointer = LegTag(person.id, leg);
        body->CreateFixture(&fd);
        legs_.push_back({person.id, leg, body, person.skirt_radius_m});
        continue;
      }
      if (person.gone) {  // left the world: no more laser returns or contacts
        existing->body->SetEnabled(false);
        continue;
      }
      const b2Vec2 delta = target - existing->body->GetPosition();
      existing->body->SetLinearVelocity(static_cast<float>(1.0 / dt_s) * delta);
    }
  }
}

void PhysicsWorld::Step(double dt_s) { world_.Step(static_cast<float>(dt_s), 8, 3); }

RayHit PhysicsWorld::CastRay(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double max_range_m) const {
  ClosestHit cb;
  const b2Vec2 p1 = V(origin);
  const b2Vec2 p2 = V(origin + max_range_m * dir);
  world_.RayCast(&cb, p1, p2);
  if (cb.best_tag == kTagNone) return {};
  return {true, static_cast<double>(cb.best_fraction) * max_range_m, LabelOfTag(cb.best_tag)};
}

void PhysicsWorld::CastScan(const BeamFan& fan, const Pose2& sensor, double max_range_m, std::vector<double>* ranges,
                            std::vector<BeamLabel>* labels) const {
  const auto n = static_cast<std::size_t>(fan.count());
  ranges->assign(n, max_range_m);
  tags_.assign(n, kTagNone);
  SweepSegments(fan, sensor, max_range_m, static_segments_, ranges->data(), tags_.data());
  SweepCircles(fan, sensor, max_range_m, static_circles_, ranges->data(), tags_.data());
  leg_circles_.clear();
  leg_segments_.clear();
  for (const auto& leg : legs_) {
    if (!leg.body->IsEnabled()) continue;
    const b2Vec2 p = leg.body->GetPosition();
    const Eigen::Vector2d c(p.x, p.y);
    const std::uintptr_t tag = LegTag(leg.person_id, leg.leg);
    if (leg.skirt_radius_m <= 0.0) {
      leg_circles_.push_back({c, leg.body->GetFixtureList()->GetShape()->m_radius, tag});
      continue;
    }
    // Skirt hem: a circle around this leg, and once per person (at the right leg) the outer tangents
    // joining it to the circle around the left leg.
    leg_circles_.push_back({c, leg.skirt_radius_m, tag});
    if (leg.leg != 1) continue;
    for (const auto& other : legs_) {
      if (other.person_id != leg.person_id || other.leg != 0) continue;
      const b2Vec2 q = other.body->GetPosition();
      const Eigen::Vector2d d = Eigen::Vector2d(q.x, q.y) - c;
      if (d.norm() < 1e-9) break;
      const Eigen::Vector2d side = leg.skirt_radius_m * Eigen::Vector2d(-d.y(), d.x()).normalized();
      leg_segments_.push_back({c + side, c + d + side, tag});
      leg_segments_.push_back({c - side, c + d - side, tag});
      break;
    }
  }
  SweepCircles(fan, sensor, max_range_m, leg_circles_, ranges->data(), tags_.data());
  SweepSegments(fan, sensor, max_range_m, leg_segments_, ranges->data(), tags_.data());
  labels->resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    (*labels)[k] = LabelOfTag(tags_[k]);
    if (tags_[k] == kTagNone) (*ranges)[k] = std::numeric_limits<double>::infinity();
  }
}

void PhysicsWorld::Listener::BeginContact(b2Contact* contact) {
  const std::uintptr_t a = contact->GetFixtureA()->GetUserData().pointer;
  const std::uintptr_t b = contact->GetFixtureB()->GetUserData().pointer;
  if (a != kTagRobot && b != kTagRobot) return;
  const std::uintptr_t other = a == kTagRobot ? b : a;
  if (!contact->IsTouching()) return;
  ++counts.touching_now;
  if (other == kTagStatic) ++counts.static_begun;
  if (other >= kTagFirstLeg) ++counts.person_begun;
}

void PhysicsWorld::Listener::EndContact(b2Contact* contact) {
  const std::uintptr_t a = contact->GetFixtureA()->GetUserData().pointer;
  const std::uintptr_t b = contact->GetFixtureB()->GetUserData().pointer;
  if (a != kTagRobot && b != kTagRobot) return;
  if (counts.touching_now > 0) --counts.touching_now;
}

}  // namespace mwf::sim
