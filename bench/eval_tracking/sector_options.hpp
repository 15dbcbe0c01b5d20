// The scoring sector of `mwf eval-tracking` from its options: --min-angle/--max-angle in radians or
// --min-angle-deg/--max-angle-deg in degrees (clear_mot.py takes degrees: min_angle, max_angle).
#pragma once

#include <optional>
#include <utility>

namespace mwf::eval_tracking {

struct SectorOptions {
  std::optional<double> min_rad, max_rad, min_deg, max_deg;  // as given on the command line
};

// [min, max] in radians (±infinity where no bound is given). Throws std::runtime_error naming the
// option when a radian value cannot be a bearing (|a| > π: most likely degrees, the message
// suggests the -deg option), a degree value is beyond ±180, both forms of one bound are given, or
// min ≥ max.
std::pair<double, double> SectorFromOptions(const SectorOptions& o);

}  // namespace mwf::eval_tracking
