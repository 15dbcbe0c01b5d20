#include "core/slam/rbpf/relocalization.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "core/slam/rbpf/parallel_for.hpp"

namespace mwf::slam::rbpf {
namespace {
constexpr std::size_t kFirstLevelKept = 8;  // poses of the first level refined by the second
}  // namespace

RelocalizationResult Relocalize(const ScanMatcher& matcher, const grid::LogOddsGrid& map, const Pose2& guess,
                                const MatchBeams& beams, const RelocalizationWindow& window, int threads) {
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
  // and the final climb correct that). Keeps the `keep` best (score, pose), best first; of equal
  // scores the pose earlier in the grid's order first.
  //
  // The grid's poses are scored in chunks on `threads` threads, each keeping its own `keep` best;
  // the kept lists merged in that order are the sequential search's kept list whatever the thread
  // count: a pose a thread leaves out scores below `keep` poses of its own (ScoreAbove's bound is
  // strict), and ties are ordered by grid index, not by arrival.
  struct Scored {
    double score;
    std::size_t index;
    Pose2 pose;
  };
  auto before = [](const Scored& a, const Scored& b) {
    return a.score > b.score || (a.score == b.score && a.index < b.index);
  };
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
    const auto side = static_cast<std::size_t>(2 * nxy + 1), turns = static_cast<std::size_t>(2 * nth + 1);
    const std::size_t total = centres.size() * turns * side * side;
    // Pose number `index` of the grid: centre, then θ, then y, then x (x fastest).
    auto pose_at = [&](std::size_t index) {
      const int i = static_cast<int>(index % side) - nxy, j = static_cast<int>(index / side % side) - nxy;
      const int k = static_cast<int>(index / (side * side) % turns) - nth;
      const Pose2& c = centres[index / (side * side * turns)];
      return Pose2{c.x + i * out.reach_m, c.y + j * out.reach_m, WrapAngle(c.theta + k * out.step_theta)};
    };
    constexpr std::size_t kChunk = 256;
    const int workers = std::max(threads, 1);
    std::vector<std::vector<Scored>> kept(static_cast<std::size_t>(workers));
    ParallelFor((total + kChunk - 1) / kChunk, workers, [&](std::size_t chunk, int worker) {
      std::vector<Scored>& best = kept[static_cast<std::size_t>(worker)];
      for (std::size_t index = chunk * kChunk; index < std::min(total, (chunk + 1) * kChunk); ++index) {
        const Pose2 p = pose_at(index);
        // A pose enters the kept ones only when it scores above the last of them when full.
        const bool full = best.size() == keep;
        const double s =
            coarse.ScoreAbove(map, p, sparse, full ? best.back().score : -std::numeric_limits<double>::infinity());
        if (full && s <= best.back().score) continue;
        const Scored e{s, index, p};
        best.insert(std::upper_bound(best.begin(), best.end(), e, before), e);
        if (best.size() > keep) best.pop_back();
      }
    });
    for (const std::vector<Scored>& k : kept) out.best.insert(out.best.end(), k.begin(), k.end());
    std::sort(out.best.begin(), out.best.end(), before);
    if (out.best.size() > keep) out.best.resize(keep);
    r.grid_evaluations += static_cast<int>(total);
    return out;
  };
  // Two levels: a grid of 3 steps over the whole window, then a grid of one step around each of its
  // best poses, over one step of the first.
  const Level first = level({guess}, 3.0 * window.step_xy_m, window.half_xy_m, window.half_theta_rad, kFirstLevelKept);
  std::vector<Pose2> centres;
  for (const Scored& c : first.best) centres.push_back(c.pose);
  const Pose2 best = level(centres, window.step_xy_m, first.reach_m, first.step_theta, 1).best.front().pose;
  const MatchResult refined = matcher.Optimize(map, best, beams);
  if (refined.score > r.score) {
    r.laser_pose = refined.laser_pose;
    r.score = refined.score;
    r.moved = true;
  }
  return r;
}

}  // namespace mwf::slam::rbpf
