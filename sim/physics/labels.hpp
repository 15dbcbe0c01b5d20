// Ground-truth labels of what a laser beam hit, and their encoding in Box2D fixture user data.
#pragma once

#include <cstdint>

namespace mwf::sim {

enum class HitKind : std::uint8_t { kNothing = 0, kStatic = 1, kPerson = 2 };

// What one beam's reported point lies on: nothing (no return), static structure (walls, solids,
// posts), or leg `leg` (0 left, 1 right) of person `person_id` (1-based, agents::PersonState::id).
struct BeamLabel {
  HitKind kind = HitKind::kNothing;
  int person_id = 0;
  int leg = -1;

  static BeamLabel Static() { return {HitKind::kStatic, 0, -1}; }
  static BeamLabel Person(int id, int leg_index) { return {HitKind::kPerson, id, leg_index}; }
  bool operator==(const BeamLabel&) const = default;
};

// Fixture tags stored in b2FixtureUserData::pointer. The laser ignores kTagNone and kTagRobot.
inline constexpr std::uintptr_t kTagNone = 0;
inline constexpr std::uintptr_t kTagRobot = 1;
inline constexpr std::uintptr_t kTagStatic = 2;
inline constexpr std::uintptr_t kTagFirstLeg = 3;

// Tag of leg `leg` (0/1) of person `person_id` (>= 1).
inline constexpr std::uintptr_t LegTag(int person_id, int leg) {
  return kTagFirstLeg + 2 * static_cast<std::uintptr_t>(person_id - 1) + static_cast<std::uintptr_t>(leg);
}

// Label a beam gets when it hits a fixture with `tag` (robot and untagged read as nothing).
inline BeamLabel LabelOfTag(std::uintptr_t tag) {
  if (tag == kTagStatic) return BeamLabel::Static();
  if (tag >= kTagFirstLeg) {
    const auto k = tag - kTagFirstLeg;
    return BeamLabel::Person(static_cast<int>(k / 2) + 1, static_cast<int>(k % 2));
  }
  return {};
}

}  // namespace mwf::sim
