#include "core/slam/rbpf/scan_matcher.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace mwf::slam::rbpf {
namespace {
constexpr int kMaxLoops = 500;  // guard; a climb normally ends after 10-30 loops
}  // namespace

ScanMatcher::ScanMatcher(const MatcherConfig& config) : config_(config) {
  if (!(config_.sigma > 0) || !(config_.lsigma > 0) || config_.kernel_size < 0 || config_.kernel_size > 10 ||
      !(config_.lstep > 0) || !(config_.astep > 0) || config_.iterations < 0 || config_.iterations > 30)
    throw std::invalid_argument("scan matcher config: sigma, lsigma, lstep, astep must be > 0, kernel_size in [0, 10], iterations in [0, 30]");
}

double ScanMatcher::NearestSquared(const grid::LogOddsGrid& map, const Eigen::Vector2d& hit,
                                   const Eigen::Vector2d& dir) const {
  using grid::kTileBits;
  using grid::kTileSize;
  const double res = map.resolution();
  const Eigen::Vector2i c = map.CellOf(hit);
  const Eigen::Vector2i f = map.CellOf(hit - dir * res);  // one cell back towards the sensor
  const int k = config_.kernel_size;
  const float occ = config_.occupied_logodds;
  const double to_m = res / grid::Tile::kMeanScale;
  double best = -1.0;
  // Distance from the end point to the mean of the hits in cell (ix, iy) with index i of tile t.
  auto consider = [&](const grid::Tile& t, std::size_t i, int ix, int iy) {
    double ex = (ix + 0.5) * res - hit.x(), ey = (iy + 0.5) * res - hit.y();
    if (t.hits[i] > 0) ex += to_m * t.mean_dx[i], ey += to_m * t.mean_dy[i];
    const double d2 = ex * ex + ey * ey;
    if (best < 0 || d2 < best) best = d2;
  };
  const int lx = c.x() & (kTileSize - 1), ly = c.y() & (kTileSize - 1);
  const int fx = f.x() & (kTileSize - 1), fy = f.y() & (kTileSize - 1);
  auto inside = [k](int l) { return l >= k && l < kTileSize - k; };
  if ((c.x() >> kTileBits) == (f.x() >> kTileBits) && (c.y() >> kTileBits) == (f.y() >> kTileBits) && inside(lx) &&
      inside(ly) && inside(fx) && inside(fy)) {
    // Fast path: both kernels lie in one tile.
    const grid::Tile* t = map.TileOf(c.x(), c.y());
    if (t == nullptr) return -1.0;
    for (int dy = -k; dy <= k; ++dy)
      for (int dx = -k; dx <= k; ++dx) {
        const std::size_t i = static_cast<std::size_t>(((ly + dy) << kTileBits) | (lx + dx));
        if (t->logodds[i] <= occ) continue;
        if (config_.free_check && t->logodds[static_cast<std::size_t>(((fy + dy) << kTileBits) | (fx + dx))] > occ) continue;
        consider(*t, i, c.x() + dx, c.y() + dy);
      }
    return best;
  }
  for (int dy = -k; dy <= k; ++dy)
    for (int dx = -k; dx <= k; ++dx) {
      const int ix = c.x() + dx, iy = c.y() + dy;
      if (map.LogOdds(ix, iy) <= occ) continue;
      if (config_.free_check && map.LogOdds(f.x() + dx, f.y() + dy) > occ) continue;
      consider(*map.TileOf(ix, iy), static_cast<std::size_t>(grid::TileIndex(ix, iy)), ix, iy);
    }
  return best;
}

double ScanMatcher::Score(const grid::LogOddsGrid& map, const Pose2& laser_pose, const MatchBeams& beams) const {
  const double c = std::cos(laser_pose.theta), s = std::sin(laser_pose.theta);
  const double inv_sigma = 1.0 / config_.sigma;
  double score = 0.0;
  for (std::size_t i = 0; i < beams.points.size(); ++i) {
    const Eigen::Vector2d& p = beams.points[i];
    const Eigen::Vector2d& d = beams.dirs[i];
    const Eigen::Vector2d hit(laser_pose.x + c * p.x() - s * p.y(), laser_pose.y + s * p.x() + c * p.y());
    const Eigen::Vector2d dir(c * d.x() - s * d.y(), s * d.x() + c * d.y());
    const double d2 = NearestSquared(map, hit, dir);
    if (d2 >= 0) score += std::exp(-d2 * inv_sigma);
  }
  return score;
}

ScanLikelihood ScanMatcher::LikelihoodAndScore(const grid::LogOddsGrid& map, const Pose2& laser_pose,
                                               const MatchBeams& beams) const {
  const double c = std::cos(laser_pose.theta), s = std::sin(laser_pose.theta);
  const double no_hit = config_.null_likelihood / config_.lsigma;
  ScanLikelihood out;
  for (std::size_t i = 0; i < beams.points.size(); ++i) {
    const Eigen::Vector2d& p = beams.points[i];
    const Eigen::Vector2d& d = beams.dirs[i];
    const Eigen::Vector2d hit(laser_pose.x + c * p.x() - s * p.y(), laser_pose.y + s * p.x() + c * p.y());
    const Eigen::Vector2d dir(c * d.x() - s * d.y(), s * d.x() + c * d.y());
    const double d2 = NearestSquared(map, hit, dir);
    if (d2 >= 0) {
      out.score += std::exp(-d2 / config_.sigma);
      out.log_likelihood += -d2 / config_.lsigma;
      ++out.matched;
    } else {
      out.log_likelihood += no_hit;
    }
  }
  return out;
}

MatchResult ScanMatcher::Optimize(const grid::LogOddsGrid& map, const Pose2& initial, const MatchBeams& beams) const {
  MatchResult r;
  Pose2 current = initial;
  double current_score = Score(map, current, beams);
  r.evaluations = 1;
  double ldelta = config_.lstep, adelta = config_.astep;
  int refinement = 0, loops = 0;
  double best_score = -1.0;
  // GMapping's loop: try the six unit moves, keep the best; when none improves, halve the steps.
  do {
    if (best_score >= current_score) {
      ++refinement;
      ldelta *= 0.5;
      adelta *= 0.5;
    }
    best_score = current_score;
    Pose2 best_local = current;
    const std::array<Pose2, 6> moves = {Pose2{ldelta, 0, 0}, Pose2{-ldelta, 0, 0}, Pose2{0, ldelta, 0},
                                        Pose2{0, -ldelta, 0}, Pose2{0, 0, adelta}, Pose2{0, 0, -adelta}};
    for (const Pose2& m : moves) {
      const Pose2 candidate{current.x + m.x, current.y + m.y, WrapAngle(current.theta + m.theta)};
      const double sc = Score(map, candidate, beams);
      ++r.evaluations;
      if (sc > current_score) {
        current_score = sc;
        best_local = candidate;
      }
    }
    current = best_local;
  } while ((current_score > best_score || refinement < config_.iterations) && ++loops < kMaxLoops);
  r.laser_pose = current;
  r.score = current_score;
  return r;
}

}  // namespace mwf::slam::rbpf
