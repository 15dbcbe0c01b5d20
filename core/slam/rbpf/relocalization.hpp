// Search for the pose after bad odometry (a jump or a gap, RbpfConfig::odom_jump_m): the climb of
// the scan matcher only finds a pose within about a kernel of where it starts, while a jump leaves
// the robot anywhere within the extra noise (jump_sigma_xy_m, jump_sigma_theta_rad) of its last
// pose. This is a correlative search in the spirit of Olson's (ICRA 2009) over that window: every
// pose on a grid over the window is scored with a kernel widened to the
// grid step, on end points thinned to a spacing, and the best is refined by the ordinary climb.
// Deterministic (no random draws), so it leaves the filter's random stream alone.
#pragma once

#include "core/slam/grid/tiled_grid.hpp"
#include "core/slam/rbpf/scan_matcher.hpp"
#include "core/types/pose2.hpp"

namespace mwf::slam::rbpf {

struct RelocalizationWindow {
  double half_xy_m = 0.0;        // the window spans ± this in x and y around the guess ...
  double half_theta_rad = 0.0;   // ... and ± this in θ (at most π: every heading)
  double step_xy_m = 0.1;        // grid step in x and y; the widened kernel reaches as far
  double point_spacing_m = 0.2;  // end points scored in the grid: at least this far apart ...
  int max_points = 150;          // ... and at most this many (every k-th of them)
};

struct RelocalizationResult {
  Pose2 laser_pose;          // best pose found (laser frame in the map)
  double score = 0.0;        // its score over all beams (ScanMatcher::Score)
  bool moved = false;        // false: nothing in the window scored above the start's climb
  int grid_evaluations = 0;  // poses scored in the grid
};

// Searches `map` around `guess` (laser frame) for the beams; `matcher` is the filter's own. Returns
// the better of the climb from the guess and the climb from the grid's best pose. The grid is
// scored on `threads` threads (RbpfConfig::threads), with the same result for any count.
RelocalizationResult Relocalize(const ScanMatcher& matcher, const grid::LogOddsGrid& map, const Pose2& guess,
                                const MatchBeams& beams, const RelocalizationWindow& window, int threads = 1);

}  // namespace mwf::slam::rbpf
