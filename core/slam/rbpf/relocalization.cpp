#include "core/slam/rbpf/relocalization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace mwf::slam::rbpf {
namespace {
constexpr std::size_t kFirstLevelKept = 8;  // poses of the first level refined by the second
}  // namespace

RelocalizationResult Relocalize(const ScanMatcher& matcher, const grid::LogOddsGrid& map, const Pose2& guess,
                                const MatchBeams& beams, const RelocalizationWindow& window) {
  RelocalizationResult r;
  const MatchResult at_guess = matcher.Optimize(map, guess, beams);
  r.laser_pose = at_guess.laser_pose;
  r.score = at_guess.score;
  MatchBeams sparse = ThinBeams(beams, window.point_spacing_m);
  if (sparse.points.size() > static_cast<std::size_t>(window.max_points)) {  // every k-th of them
    MatchBeams fewer;
    const std::size_t k = (sparse.points.size() + window.max_points - 1) / window.max_points;
    for (std::size_t i = 0; i < sparse.points.size(); i += k) {
      fewer.points.push_back(sparse.points[i]);
      fewer.dirs.push_back(sparse.dirs[i]);
    }
    sparse = std::move(fewer);
  }
  if (sparse.points.empty() || !(window.half_xy_m >= 0) || !(window.step_xy_m > 0)) return r;
  std::vector<double> ranges;
  for (const Eigen::Vector2d& p : sparse.points) ranges.push_back(p.norm());
  std::nth_element(ranges.begin(), ranges.begin() + static_cast<std::ptrdiff_t>(ranges.size() / 2), ranges.end());
  const double median_range_m = std::max(ranges[ranges.size() / 2], 1.0);
  const double res = map.resolution();
  // One level of the search: the poses within ±half_xy, ±half_theta of each centre, on a grid whose
  // step is the reach of the widened kernel (at most 10 cells, the matcher's bound) and whose θ step
  // moves an end point at the median range by about as much (farther ones move more; the next level
  // and the final climb correct that). Keeps the `keep` best (score, pose), best first.
  using Scored = std::pair<double, Pose2>;
  struct Level {
    std::vector<Scored> best;
    double reach_m = 0.0, step_theta = 0.0;
  };
  auto level = [&](const std::vector<Pose2>& centres, double reach_wanted_m, double half_xy, double half_theta,
                   std::size_t keep) {
    MatcherConfig wide = matcher.config();
    wide.kernel_size = std::clamp(static_cast<int>(std::ceil(reach_wanted_m / res)), 1, 10);
    Level out;
    out.reach_m = wide.kernel_size * res;
    wide.sigma = out.reach_m * out.reach_m;
    const ScanMatcher coarse(wide);
    out.step_theta = std::clamp(out.reach_m / median_range_m, 0.01, 0.2);
    const int nxy = static_cast<int>(std::ceil(half_xy / out.reach_m));
    const int nth = static_cast<int>(std::ceil(std::clamp(half_theta, 0.0, M_PI) / out.step_theta));
    std::vector<Scored>& best = out.best;
    for (const Pose2& c : centres)
      for (int k = -nth; k <= nth; ++k)
        for (int j = -nxy; j <= nxy; ++j)
          for (int i = -nxy; i <= nxy; ++i) {
            const Pose2 p{c.x + i * out.reach_m, c.y + j * out.reach_m, WrapAngle(c.theta + k * out.step_theta)};
            // A pose enters the kept ones only when it scores above the last of them when full.
            const bool full = best.size() == keep;
            const double s =
                coarse.ScoreAbove(map, p, sparse, full ? best.back().first : -std::numeric_limits<double>::infinity());
            ++r.grid_evaluations;
            if (full && s <= best.back().first) continue;
            // Insert keeping the order (best first; equal scores keep the earlier pose first).
            auto at = std::upper_bound(best.begin(), best.end(), s,
                                       [](double v, const Scored& e) { return v > e.first; });
            best.insert(at, {s, p});
            if (best.size() > keep) best.pop_back();
          }
    return out;
  };
  // Two levels: a grid of 3 steps over the whole window, then a grid of one step around each of its
  // best poses, over one step of the first.
  const Level first = level({guess}, 3.0 * window.step_xy_m, window.half_xy_m, window.half_theta_rad, kFirstLevelKept);
  std::vector<Pose2> centres;
  for (const Scored& c : first.best) centres.push_back(c.second);
  const Pose2 best = level(centres, window.step_xy_m, first.reach_m, first.step_theta, 1).best.front().second;
  const MatchResult refined = matcher.Optimize(map, best, beams);
  if (refined.score > r.score) {
    r.laser_pose = refined.laser_pose;
    r.score = refined.score;
    r.moved = true;
  }
  return r;
}

}  // namespace mwf::slam::rbpf
