#include "core/slam/rbpf/scan_matcher.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/slam/rbpf/exp_neg.hpp"

namespace mwf::slam::rbpf {
namespace {
constexpr int kMaxLoops = 500;  // guard; a climb normally ends after 10-30 loops
}  // namespace

void CheckMatcherConfig(const MatcherConfig& m, const grid::LimitCheck& check) {
  auto positive = [&check](double v, const char* key) { check(std::isfinite(v) && v > 0, key, "a finite number > 0"); };
  positive(m.sigma, "sigma");
  check(m.kernel_size >= 0 && m.kernel_size <= 10, "kernel_size", "a whole number in [0, 10]");
  positive(m.lstep, "lstep");
  positive(m.astep, "astep");
  check(m.iterations >= 0 && m.iterations <= 30, "iterations", "a whole number in [0, 30]");
  positive(m.lsigma, "lsigma");
  check(std::isfinite(m.null_likelihood) && m.null_likelihood <= 0, "null_likelihood", "a finite number <= 0");
  check(m.coarse_levels >= 0 && m.coarse_levels <= 31, "coarse_levels", "a whole number in [0, 31]");
  check(std::isfinite(m.coarse_point_spacing_m) && m.coarse_point_spacing_m >= 0, "coarse_point_spacing_m",
        "a finite number >= 0");
}

ScanMatcher::ScanMatcher(const MatcherConfig& config) : config_(config) {
  CheckMatcherConfig(config_, [](bool ok, const std::string& key, const std::string& expected) {
    if (!ok) throw std::invalid_argument("scan matcher config: " + key + ": expected " + expected);
  });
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

namespace {

// Beams per block of ScoreInOrder (ScoreAbove, Score) and Likelihood: a block's beams are placed,
// then searched, then summed (and ScoreInOrder tests its bound once per block).
constexpr std::size_t kBlock = 16;
// The nearest-cell search's kernel: kKernelFromConfig takes kernel_size and free_check from the
// config; kKernelDefault is GMapping's (kernel_size 1, free check on) with its constants compiled
// in. Both give the same values bit for bit; the loops below take the second when the config is
// GMapping's.
constexpr int kKernelFromConfig = -1;
constexpr int kKernelDefault = 1;
bool IsDefaultKernel(const MatcherConfig& config) { return config.kernel_size == kKernelDefault && config.free_check; }

// A block's beams placed at a pose: end points (map frame) and the cells of the end point and of
// the point one cell back towards the sensor, as arrays. One loop (Place) fills them before the
// block's nearest-cell searches, so the loads of all its beams issue together and the searches
// start from values already there (corridor_2_people, one core: 47.1–47.9 → 38.5–39.1 ms per
// update, 2026-12-22).
template <std::size_t N>
struct PlacedBeams {
  std::array<double, N> hx, hy;
  std::array<int, N> cx, cy, fx, fy;
  // Places beams index[0], …, index[m − 1] by `to_map` (a laser pose's Mapping()); m ≤ N. A beam's
  // x and y are the two lanes of a vector, each lane the scalar arithmetic of PointMap::operator()
  // bit for bit: x = (tx + c·px) + (−s)·py equals tx + c·px − s·py, as (−s)·py is −(s·py) exactly
  // (round to nearest is symmetric) and a − b is a + (−b); this needs the build's -ffp-contract=off
  // (CMakeLists.txt), so that neither form is fused into a multiply-add. Cells are floors taken by
  // truncation and a correction, for end points within int's range of cells (±2^31 cells, 43,000 km
  // at 0.02 m), as before.
  void Place(const Pose2::PointMap& to_map, double inv_res, const MatchBeams& beams, const std::size_t* index,
             std::size_t m) {
    using V2d = double __attribute__((vector_size(16)));
    using V2i = int __attribute__((vector_size(8)));
    const V2d t{to_map.x, to_map.y}, c1{to_map.c, to_map.s}, c2{-to_map.s, to_map.c}, inv{inv_res, inv_res};
    // floor for values in int's range: truncate, then one less where that rounded up.
    auto floor_to_int = [](V2d v) {
      const V2i i = __builtin_convertvector(v, V2i);
      return i + __builtin_convertvector(v < __builtin_convertvector(i, V2d), V2i);
    };
    for (std::size_t j = 0; j < m; ++j) {
      const Eigen::Vector2d& p = beams.points[index[j]];
      const Eigen::Vector2d& d = beams.dirs[index[j]];
      const V2d h = (t + c1 * p.x()) + c2 * p.y();
      const V2d u = h * inv;
      const V2d f = u - (c1 * d.x() + c2 * d.y());
      const V2i cu = floor_to_int(u), cf = floor_to_int(f);
      hx[j] = h[0];
      hy[j] = h[1];
      cx[j] = cu[0];
      cy[j] = cu[1];
      fx[j] = cf[0];
      fy[j] = cf[1];
    }
  }
};

// Squared distance (m²) from the end point `hit` (map frame) in cell c to the nearest valid
// occupied cell's hit mean, or < 0; f is the cell one cell back from `hit` towards the sensor.
template <int kKernel>
[[gnu::always_inline]] inline double NearestSquared(const MatcherConfig& config, const grid::LogOddsGrid& map,
                                                    double hit_x, double hit_y, int c_x, int c_y, int f_x, int f_y) {
  using grid::kTileBits;
  using grid::kTileSize;
  const double res = map.resolution();
  const Eigen::Vector2d hit(hit_x, hit_y);
  const Eigen::Vector2i c(c_x, c_y), f(f_x, f_y);
  const int k = kKernel == kKernelFromConfig ? config.kernel_size : kKernel, width = 2 * k + 1;
  const bool free_check = kKernel == kKernelFromConfig ? config.free_check : true;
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
  auto inside = [&](int l) { return l >= k && l < kTileSize - k; };
  if ((c.x() >> kTileBits) == (f.x() >> kTileBits) && (c.y() >> kTileBits) == (f.y() >> kTileBits) && inside(lx) &&
      inside(ly) && inside(fx) && inside(fy)) {
    // Fast path: both kernels lie in one tile; a kernel row is a bit field of one word.
    const grid::Tile* t = map.TileOf(c.x(), c.y());
    if (t == nullptr) return -1.0;
    if constexpr (kKernel == 1) {
      // The 3 × 3 kernel's valid cells as one 9-bit field (bit 3·row + col), walked by one loop.
      std::uint32_t valid = 0;
      for (int row = 0; row < 3; ++row) {
        const std::uint64_t bits = (t->occupied[static_cast<std::size_t>(ly - 1 + row)] >> (lx - 1)) &
                                   ~(t->occupied[static_cast<std::size_t>(fy - 1 + row)] >> (fx - 1)) & 7u;
        valid |= static_cast<std::uint32_t>(bits) << (3 * row);
      }
      for (; valid != 0; valid &= valid - 1) {
        const int b = __builtin_ctz(valid), row = (b * 11) >> 5, col = b - 3 * row;  // b / 3, b % 3 for b < 9
        consider(*t, static_cast<std::size_t>(((ly - 1 + row) << kTileBits) | (lx - 1 + col)), c.x() - 1 + col,
                 c.y() - 1 + row);
      }
      return result();
    }
    for (int dy = -k; dy <= k; ++dy) {
      std::uint64_t valid = (t->occupied[static_cast<std::size_t>(ly + dy)] >> (lx - k)) & width_mask;
      if (free_check) valid &= ~(t->occupied[static_cast<std::size_t>(fy + dy)] >> (fx - k));
      for (; valid != 0; valid &= valid - 1) {
        const int col = __builtin_ctzll(valid);
        consider(*t, static_cast<std::size_t>(((ly + dy) << kTileBits) | (lx - k + col)), c.x() - k + col, c.y() + dy);
      }
    }
    return result();
  }
  for (int dy = -k; dy <= k; ++dy) {
    std::uint32_t valid = map.OccupiedBits(c.x() - k, c.y() + dy, width);
    if (free_check) valid &= ~map.OccupiedBits(f.x() - k, f.y() + dy, width);
    for (; valid != 0; valid &= valid - 1) {
      const int ix = c.x() - k + __builtin_ctz(valid), iy = c.y() + dy;
      consider(*map.TileOf(ix, iy), static_cast<std::size_t>(grid::TileIndex(ix, iy)), ix, iy);
    }
  }
  return result();
}

// d2[j] = NearestSquared of beam index[j] placed by `to_map` (a laser pose's Mapping()), j < m ≤ kBlock.
template <int kKernel>
[[gnu::always_inline]] inline void SearchBlock(const MatcherConfig& config, const grid::LogOddsGrid& map,
                                               const Pose2::PointMap& to_map, const MatchBeams& beams,
                                               const std::size_t* index, std::size_t m, double* d2) {
  PlacedBeams<kBlock> placed;
  placed.Place(to_map, 1.0 / map.resolution(), beams, index, m);
  for (std::size_t j = 0; j < m; ++j)
    d2[j] = NearestSquared<kKernel>(config, map, placed.hx[j], placed.hy[j], placed.cx[j], placed.cy[j], placed.fx[j],
                                    placed.fy[j]);
}

template <bool kOrdered, int kKernel>
double SumWith(const MatcherConfig& config, const grid::LogOddsGrid& map, const Pose2& laser_pose,
               const MatchBeams& beams, double threshold, const std::uint32_t* order, double* terms) {
  // The bound is tested every kBlock beams (a test costs a few instructions, a beam dozens of cycles).
  // Exactness: each term is ExpNeg(x) ≤ 1 + 2e-15 (x ≥ 0), and a floating-point sum of n such terms,
  // in any order, is within n²·1.2e-16 of the exact one, so with a margin above twice that a sum
  // stopped here could not have passed `threshold` had it run to the end. A block's nearest-cell
  // searches run first and its exponentials and sum after them, in the order taken: the same sum as
  // one loop doing both, 9 % faster per score and 2-6 % per filter update (BM_MatcherScore/1/1,
  // BM_FilterUpdate/30, 2026-12-17), since the searches' loads and the exponentials' arithmetic then
  // overlap better.
  const Pose2::PointMap to_map = laser_pose.Mapping();
  const double inv_sigma = 1.0 / config.sigma;
  const std::size_t n = beams.points.size();
  const double margin = 1e-6 + 1e-15 * static_cast<double>(n) * static_cast<double>(n);
  std::array<double, kBlock> d2;
  std::array<std::size_t, kBlock> index;
  double score = 0.0;
  for (std::size_t i = 0; i < n; i += kBlock) {
    if (score + static_cast<double>(n - i) + margin < threshold) return score;
    const std::size_t m = std::min(kBlock, n - i);
    for (std::size_t j = 0; j < m; ++j) index[j] = kOrdered && order != nullptr ? order[i + j] : i + j;
    SearchBlock<kKernel>(config, map, to_map, beams, index.data(), m, d2.data());
    for (std::size_t j = 0; j < m; ++j) {
      const double term = d2[j] >= 0 ? ExpNeg(d2[j] * inv_sigma) : 0.0;
      if constexpr (kOrdered) terms[index[j]] = term;
      score += term;  // adding a zero leaves a sum as it was, bit for bit
    }
  }
  if (!kOrdered || order == nullptr) return score;
  // Run to the end in another order: the sum in beam-index order (Score's value).
  double in_order = 0.0;
  for (std::size_t i = 0; i < n; ++i) in_order += terms[i];
  return in_order;
}

// ScoreInOrder's loop (SumWith, for the kernel IsDefaultKernel picks); kOrdered: take `order`
// (when not null) and record `terms` (not null). Likelihood picks LikelihoodWith's kernel likewise.
template <bool kOrdered>
double Sum(const MatcherConfig& config, const grid::LogOddsGrid& map, const Pose2& laser_pose, const MatchBeams& beams,
           double threshold, const std::uint32_t* order, double* terms) {
  return IsDefaultKernel(config)
             ? SumWith<kOrdered, kKernelDefault>(config, map, laser_pose, beams, threshold, order, terms)
             : SumWith<kOrdered, kKernelFromConfig>(config, map, laser_pose, beams, threshold, order, terms);
}

template <bool kWithScore, int kKernel>
ScanLikelihood LikelihoodWith(const MatcherConfig& config, const grid::LogOddsGrid& map, const Pose2& laser_pose,
                              const MatchBeams& beams) {
  const Pose2::PointMap to_map = laser_pose.Mapping();
  const double no_hit = config.null_likelihood / config.lsigma;
  const std::size_t n = beams.points.size();
  std::array<double, kBlock> d2;
  std::array<std::size_t, kBlock> index;
  ScanLikelihood out;
  for (std::size_t i = 0; i < n; i += kBlock) {
    const std::size_t m = std::min(kBlock, n - i);
    for (std::size_t j = 0; j < m; ++j) index[j] = i + j;
    SearchBlock<kKernel>(config, map, to_map, beams, index.data(), m, d2.data());
    for (std::size_t j = 0; j < m; ++j) {
      if (d2[j] >= 0) {
        if constexpr (kWithScore) out.score += ExpNeg(d2[j] / config.sigma);
        out.log_likelihood += -d2[j] / config.lsigma;
        ++out.matched;
      } else {
        out.log_likelihood += no_hit;
      }
    }
  }
  return out;
}

template <bool kWithScore>
ScanLikelihood Likelihood(const MatcherConfig& config, const grid::LogOddsGrid& map, const Pose2& laser_pose,
                          const MatchBeams& beams) {
  return IsDefaultKernel(config) ? LikelihoodWith<kWithScore, kKernelDefault>(config, map, laser_pose, beams)
                                 : LikelihoodWith<kWithScore, kKernelFromConfig>(config, map, laser_pose, beams);
}

}  // namespace

double ScanMatcher::Score(const grid::LogOddsGrid& map, const Pose2& laser_pose, const MatchBeams& beams) const {
  return ScoreAbove(map, laser_pose, beams, -std::numeric_limits<double>::infinity());
}

double ScanMatcher::ScoreAbove(const grid::LogOddsGrid& map, const Pose2& laser_pose, const MatchBeams& beams,
                               double threshold) const {
  return ScoreInOrder(map, laser_pose, beams, threshold, nullptr, nullptr);
}

double ScanMatcher::ScoreInOrder(const grid::LogOddsGrid& map, const Pose2& laser_pose, const MatchBeams& beams,
                                 double threshold, const std::uint32_t* order, double* terms) const {
  if (order != nullptr && terms == nullptr && !beams.points.empty())
    throw std::invalid_argument("ScanMatcher::ScoreInOrder: an order needs a terms buffer to sum in beam order");
  // Score and ScoreAbove (no order, no terms) keep the loop without the per-beam index and store.
  if (order == nullptr && terms == nullptr) return Sum<false>(config_, map, laser_pose, beams, threshold, nullptr, nullptr);
  return Sum<true>(config_, map, laser_pose, beams, threshold, order, terms);
}

ScanLikelihood ScanMatcher::LikelihoodAndScore(const grid::LogOddsGrid& map, const Pose2& laser_pose,
                                               const MatchBeams& beams) const {
  return Likelihood<true>(config_, map, laser_pose, beams);
}

double ScanMatcher::LogLikelihood(const grid::LogOddsGrid& map, const Pose2& laser_pose,
                                  const MatchBeams& beams) const {
  return Likelihood<false>(config_, map, laser_pose, beams).log_likelihood;
}
namespace {

// The order in which the climb scores a move's beams: by their shortfall 1 − term at the current
// pose, largest first. A move that loses has, with ScoreInOrder's bound, lost once the beams scored
// so far fall short of 1 by more than the current pose's whole shortfall; a beam's shortfall at a
// move is mostly close to its shortfall at the current pose, so taking the large ones first reaches
// that point after fewer beams (BM_FilterUpdate/30: 25 % of a losing move's beams instead of 51 %).
// The shortfalls are sorted into bands by a float's exponent and 3 leading mantissa bits (eight
// equal steps per octave; shortfalls below 2^-20 share the last band), in beam-index order within a
// band: a counting sort, as the order is remade after every move the climb takes.
void ProbeOrder(const std::vector<double>& terms, std::vector<std::uint32_t>& order) {
  constexpr int kMinExponent = 127 - 20;              // float exponent bias 127
  constexpr int kBands = (127 - kMinExponent + 1) * 8;  // shortfalls up to 1 (exponent 127)
  auto band = [](double term) {
    const float shortfall = static_cast<float>(std::max(0.0, 1.0 - term));
    std::uint32_t bits;
    std::memcpy(&bits, &shortfall, sizeof bits);
    // Largest shortfall first: band 0.
    return kBands - 1 - std::clamp(static_cast<int>(bits >> 20) - (kMinExponent << 3), 0, kBands - 1);
  };
  std::array<std::uint32_t, kBands + 1> start{};
  for (double t : terms) ++start[static_cast<std::size_t>(band(t)) + 1];
  for (int b = 0; b < kBands; ++b) start[static_cast<std::size_t>(b) + 1] += start[static_cast<std::size_t>(b)];
  order.resize(terms.size());
  for (std::size_t i = 0; i < terms.size(); ++i)
    order[start[static_cast<std::size_t>(band(terms[i]))]++] = static_cast<std::uint32_t>(i);
}

}  // namespace

MatchResult ScanMatcher::Optimize(const grid::LogOddsGrid& map, const Pose2& initial, const MatchBeams& beams,
                                  const MatchBeams* coarse, const ClimbPenalty& penalty) const {
  MatchResult r;
  Pose2 current = initial;
  // The climb maximises score − penalty (`objective`); `current_score` is the score alone. Without a
  // penalty both are the score and a move is taken exactly when its score beats the current one.
  auto penalty_at = [&penalty](const Pose2& p) { return penalty ? penalty(p) : 0.0; };
  double current_score = 0.0, objective = 0.0;
  const MatchBeams* scored = nullptr;  // the beam set current_score is over
  // Per beam of `scored`: its term at the current pose, at the best move so far, and at the move
  // being scored; the probe order from the first (ProbeOrder).
  std::vector<double> current_terms, best_terms, move_terms;
  std::vector<std::uint32_t> order;
  double ldelta = config_.lstep, adelta = config_.astep;
  int loops = 0;
  // GMapping's loop: at each step size try the six unit moves and keep the best until none
  // improves, then halve the steps. After a move at an unchanged step, the opposite move leads back
  // to the pose just left, whose objective is below the current one, so it is not scored again (moves
  // come in ± pairs: i ^ 1). Which moves win does not depend on the order a move's beams are
  // scored in (ScoreInOrder), only how soon a losing one stops.
  for (int level = 0; level <= config_.iterations && loops < kMaxLoops; ++level, ldelta *= 0.5, adelta *= 0.5) {
    const MatchBeams& b = coarse != nullptr && level < config_.coarse_levels ? *coarse : beams;
    if (scored != &b) {
      current_terms.assign(b.points.size(), 0.0);
      best_terms.assign(b.points.size(), 0.0);
      move_terms.assign(b.points.size(), 0.0);
      current_score = ScoreInOrder(map, current, b, -std::numeric_limits<double>::infinity(), nullptr,
                                   current_terms.data());
      objective = current_score - penalty_at(current);
      ++r.evaluations;
      scored = &b;
      ProbeOrder(current_terms, order);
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
        // The move wins when score > objective + its penalty, the bound ScoreInOrder stops below.
        const double candidate_penalty = penalty_at(candidate);
        const double needed = objective + candidate_penalty;
        const double sc = ScoreInOrder(map, candidate, b, needed, order.data(), move_terms.data());
        ++r.evaluations;
        if (sc > needed) {
          current_score = sc;
          objective = sc - candidate_penalty;
          best_local = candidate;
          best_move = i;
          best_terms.swap(move_terms);
        }
      }
      if (best_move < 0) break;
      current = best_local;
      last_move = best_move;
      current_terms.swap(best_terms);
      ProbeOrder(current_terms, order);
    }
  }
  if (scored != &beams) current_score = Score(map, current, beams);  // every level was coarse
  r.laser_pose = current;
  r.score = current_score;
  return r;
}

}  // namespace mwf::slam::rbpf
