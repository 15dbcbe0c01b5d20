#include "core/slam/rbpf/scan_matcher.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "core/slam/rbpf/exp_neg.hpp"

namespace mwf::slam::rbpf {
namespace {
constexpr int kMaxLoops = 500;  // guard; a climb normally ends after 10-30 loops
}  // namespace

ScanMatcher::ScanMatcher(const MatcherConfig& config) : config_(config) {
  if (!(config_.sigma > 0) || !(config_.lsigma > 0) || config_.kernel_size < 0 || config_.kernel_size > 10 ||
      !(config_.lstep > 0) || !(config_.astep > 0) || config_.iterations < 0 || config_.iterations > 30 ||
      config_.coarse_levels < 0 || config_.coarse_levels > 31 || !(config_.coarse_point_spacing_m >= 0))
    throw std::invalid_argument(
        "scan matcher config: sigma, lsigma, lstep, astep must be > 0, kernel_size in [0, 10], iterations in [0, 30], "
        "coarse_levels in [0, 31], coarse_point_spacing_m >= 0");
}

MatchBeams ThinBeams(const MatchBeams& beams, double spacing_m) {
  MatchBeams out;
  const double spacing2 = spacing_m * spacing_m;
  for (std::size_t i = 0; i < beams.points.size(); ++i) {
    if (!out.points.empty() && (beams.points[i] - out.points.back()).squaredNorm() < spacing2) continue;
    out.points.push_back(beams.points[i]);
    out.dirs.push_back(beams.dirs[i]);
  }
  return out;
}

[[gnu::always_inline]] inline double ScanMatcher::NearestSquared(const grid::LogOddsGrid& map,
                                                                 const Eigen::Vector2d& hit,
                                                                 const Eigen::Vector2d& dir) const {
  using grid::kTileBits;
  using grid::kTileSize;
  const double res = map.resolution(), inv_res = 1.0 / res;
  // Cells of the end point and of the point one cell back towards the sensor (floor without libm).
  auto cell = [](double v) {
    const int i = static_cast<int>(v);
    return i - (v < i);
  };
  const Eigen::Vector2i c(cell(hit.x() * inv_res), cell(hit.y() * inv_res));
  const Eigen::Vector2i f(cell(hit.x() * inv_res - dir.x()), cell(hit.y() * inv_res - dir.y()));
  const int k = config_.kernel_size, width = 2 * k + 1;
  const std::uint32_t width_mask = (std::uint32_t{1} << width) - 1;
  const double to_m = res * (1.0 / grid::Tile::kMeanScale);
  double best = std::numeric_limits<double>::infinity();
  // Distance from the end point to the mean of the hits in cell (ix, iy) with index i of tile t.
  auto consider = [&](const grid::Tile& t, std::size_t i, int ix, int iy) {
    double ex = (ix + 0.5) * res - hit.x(), ey = (iy + 0.5) * res - hit.y();
    // A cell without end points has a zero offset (Tile::HitMean's contract): no test of its count.
    const grid::Tile::HitMean& m = t.hits[i];
    ex += to_m * m.dx, ey += to_m * m.dy;
    best = std::min(best, ex * ex + ey * ey);
  };
  auto result = [&best] { return best < std::numeric_limits<double>::infinity() ? best : -1.0; };
  const int lx = c.x() & (kTileSize - 1), ly = c.y() & (kTileSize - 1);
  const int fx = f.x() & (kTileSize - 1), fy = f.y() & (kTileSize - 1);
  auto inside = [k](int l) { return l >= k && l < kTileSize - k; };
  if ((c.x() >> kTileBits) == (f.x() >> kTileBits) && (c.y() >> kTileBits) == (f.y() >> kTileBits) && inside(lx) &&
      inside(ly) && inside(fx) && inside(fy)) {
    // Fast path: both kernels lie in one tile; a kernel row is a bit field of one word.
    const grid::Tile* t = map.TileOf(c.x(), c.y());
    if (t == nullptr) return -1.0;
    for (int dy = -k; dy <= k; ++dy) {
      std::uint64_t valid = (t->occupied[static_cast<std::size_t>(ly + dy)] >> (lx - k)) & width_mask;
      if (config_.free_check) valid &= ~(t->occupied[static_cast<std::size_t>(fy + dy)] >> (fx - k));
      for (; valid != 0; valid &= valid - 1) {
        const int col = __builtin_ctzll(valid);
        consider(*t, static_cast<std::size_t>(((ly + dy) << kTileBits) | (lx - k + col)), c.x() - k + col, c.y() + dy);
      }
    }
    return result();
  }
  for (int dy = -k; dy <= k; ++dy) {
    std::uint32_t valid = map.OccupiedBits(c.x() - k, c.y() + dy, width);
    if (config_.free_check) valid &= ~map.OccupiedBits(f.x() - k, f.y() + dy, width);
    for (; valid != 0; valid &= valid - 1) {
      const int ix = c.x() - k + __builtin_ctz(valid), iy = c.y() + dy;
      consider(*map.TileOf(ix, iy), static_cast<std::size_t>(grid::TileIndex(ix, iy)), ix, iy);
    }
  }
  return result();
}

[[gnu::always_inline]] inline double ScanMatcher::NearestSquaredAt(const grid::LogOddsGrid& map,
                                                                   const Pose2::PointMap& to_map,
                                                                   const MatchBeams& beams, std::size_t i) const {
  const Eigen::Vector2d& d = beams.dirs[i];
  const Eigen::Vector2d dir(to_map.c * d.x() - to_map.s * d.y(), to_map.s * d.x() + to_map.c * d.y());
  return NearestSquared(map, to_map(beams.points[i]), dir);
}

double ScanMatcher::Score(const grid::LogOddsGrid& map, const Pose2& laser_pose, const MatchBeams& beams) const {
  return ScoreAbove(map, laser_pose, beams, -std::numeric_limits<double>::infinity());
}

double ScanMatcher::ScoreAbove(const grid::LogOddsGrid& map, const Pose2& laser_pose, const MatchBeams& beams,
                               double threshold) const {
  // The bound is tested every kBlock beams (a test costs a few instructions, a beam dozens of cycles).
  // Exactness: each term is ExpNeg(x) ≤ 1 + 2e-15 (x ≥ 0), and a floating-point sum of n such terms
  // is within n²·1.2e-16 of the exact one, so with a margin above twice that a sum stopped here
  // could not have passed `threshold` had it run to the end. A block's nearest-cell searches run
  // first and its exponentials and sum after them, in beam order: the same sum as one loop doing
  // both, 9 % faster per score and 2-6 % per filter update (BM_MatcherScore/1/1, BM_FilterUpdate/30,
  // 2026-12-17), since the searches' loads and the exponentials' arithmetic then overlap better.
  const Pose2::PointMap to_map = laser_pose.Mapping();
  const double inv_sigma = 1.0 / config_.sigma;
  const std::size_t n = beams.points.size();
  const double margin = 1e-6 + 1e-15 * static_cast<double>(n) * static_cast<double>(n);
  std::array<double, kBlock> d2;
  double score = 0.0;
  for (std::size_t i = 0; i < n; i += kBlock) {
    if (score + static_cast<double>(n - i) + margin < threshold) return score;
    const std::size_t m = std::min(kBlock, n - i);
    for (std::size_t j = 0; j < m; ++j) d2[j] = NearestSquaredAt(map, to_map, beams, i + j);
    for (std::size_t j = 0; j < m; ++j)
      if (d2[j] >= 0) score += ExpNeg(d2[j] * inv_sigma);
  }
  return score;
}

template <bool kWithScore>
ScanLikelihood ScanMatcher::Likelihood(const grid::LogOddsGrid& map, const Pose2& laser_pose,
                                       const MatchBeams& beams) const {
  const Pose2::PointMap to_map = laser_pose.Mapping();
  const double no_hit = config_.null_likelihood / config_.lsigma;
  const std::size_t n = beams.points.size();
  std::array<double, kBlock> d2;
  ScanLikelihood out;
  for (std::size_t i = 0; i < n; i += kBlock) {
    const std::size_t m = std::min(kBlock, n - i);
    for (std::size_t j = 0; j < m; ++j) d2[j] = NearestSquaredAt(map, to_map, beams, i + j);
    for (std::size_t j = 0; j < m; ++j) {
      if (d2[j] >= 0) {
        if constexpr (kWithScore) out.score += ExpNeg(d2[j] / config_.sigma);
        out.log_likelihood += -d2[j] / config_.lsigma;
        ++out.matched;
      } else {
        out.log_likelihood += no_hit;
      }
    }
  }
  return out;
}

ScanLikelihood ScanMatcher::LikelihoodAndScore(const grid::LogOddsGrid& map, const Pose2& laser_pose,
                                               const MatchBeams& beams) const {
  return Likelihood<true>(map, laser_pose, beams);
}

double ScanMatcher::LogLikelihood(const grid::LogOddsGrid& map, const Pose2& laser_pose,
                                  const MatchBeams& beams) const {
  return Likelihood<false>(map, laser_pose, beams).log_likelihood;
}

MatchResult ScanMatcher::Optimize(const grid::LogOddsGrid& map, const Pose2& initial, const MatchBeams& beams,
                                  const MatchBeams* coarse, const ClimbPenalty& penalty) const {
  MatchResult r;
  Pose2 current = initial;
  // The climb maximises score − penalty (`objective`); `current_score` is the score alone. Without a
  // penalty both are the score and a move is taken exactly when its score beats the current one.
  auto penalty_at = [&penalty](const Pose2& p) { return penalty ? penalty(p) : 0.0; };
  double current_score = 0.0, objective = 0.0;
  const MatchBeams* scored = nullptr;  // the beam set current_score is over
  double ldelta = config_.lstep, adelta = config_.astep;
  int loops = 0;
  // GMapping's loop: at each step size try the six unit moves and keep the best until none
  // improves, then halve the steps. After a move at an unchanged step, the opposite move leads back
  // to the pose just left, whose objective is below the current one, so it is not scored again (moves
  // come in ± pairs: i ^ 1).
  for (int level = 0; level <= config_.iterations && loops < kMaxLoops; ++level, ldelta *= 0.5, adelta *= 0.5) {
    const MatchBeams& b = coarse != nullptr && level < config_.coarse_levels ? *coarse : beams;
    if (scored != &b) {
      current_score = Score(map, current, b);
      objective = current_score - penalty_at(current);
      ++r.evaluations;
      scored = &b;
    }
    const std::array<Pose2, 6> moves = {Pose2{ldelta, 0, 0}, Pose2{-ldelta, 0, 0}, Pose2{0, ldelta, 0},
                                        Pose2{0, -ldelta, 0}, Pose2{0, 0, adelta}, Pose2{0, 0, -adelta}};
    int last_move = -1;
    while (loops++ < kMaxLoops) {
      Pose2 best_local = current;
      int best_move = -1;
      for (int i = 0; i < 6; ++i) {
        if (last_move >= 0 && i == (last_move ^ 1)) continue;
        const Pose2& m = moves[static_cast<std::size_t>(i)];
        const Pose2 candidate{current.x + m.x, current.y + m.y, WrapAngle(current.theta + m.theta)};
        // The move wins when score > objective + its penalty, the bound ScoreAbove stops below.
        const double candidate_penalty = penalty_at(candidate);
        const double needed = objective + candidate_penalty;
        const double sc = ScoreAbove(map, candidate, b, needed);
        ++r.evaluations;
        if (sc > needed) {
          current_score = sc;
          objective = sc - candidate_penalty;
          best_local = candidate;
          best_move = i;
        }
      }
      if (best_move < 0) break;
      current = best_local;
      last_move = best_move;
    }
  }
  if (scored != &beams) current_score = Score(map, current, beams);  // every level was coarse
  r.laser_pose = current;
  r.score = current_score;
  return r;
}

}  // namespace mwf::slam::rbpf
