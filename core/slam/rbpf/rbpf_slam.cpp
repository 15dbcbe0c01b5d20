#include "core/slam/rbpf/rbpf_slam.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "core/slam/rbpf/gaussian_proposal.hpp"
#include "core/slam/rbpf/motion_model.hpp"
#include "core/slam/rbpf/parallel_for.hpp"
#include "core/slam/rbpf/relocalization.hpp"
#include "core/slam/rbpf/resampling.hpp"

namespace mwf::slam::rbpf {
namespace {

// The proposal steps of a config: one map cell in x, y and the turn that moves a point 2 m away by
// that much, unless given.
ProposalSteps ResolvedSteps(const RbpfConfig& c) {
  ProposalSteps s;
  s.xy_m = c.proposal_step_m > 0 ? c.proposal_step_m : c.grid.resolution_m;
  s.theta_rad = c.proposal_step_rad > 0 ? c.proposal_step_rad : s.xy_m / 2.0;
  return s;
}

}  // namespace

RbpfSlam::RbpfSlam(const RbpfConfig& config)
    : config_((CheckRbpfConfig(config), config)),
      matcher_(config.matcher),
      proposal_steps_(ResolvedSteps(config)),
      rng_(config.seed, "rbpf"),
      budget_grid_(config.grid) {
  particles_.resize(static_cast<std::size_t>(config_.particles), Particle{{}, {}, 0.0, 0.0, budget_grid_, nullptr});
}

bool RbpfSlam::HasMatchBeam(const LaserScan& scan) const {
  const double usable = std::min({config_.max_urange_m, config_.max_range_m, scan.range_max});
  const std::size_t step = static_cast<std::size_t>(config_.lskip) + 1;
  for (std::size_t i = 0; i < scan.size(); i += step)
    if (scan.IsValid(i) && scan.ranges[i] <= usable) return true;
  return false;
}

RbpfSlam::Beams RbpfSlam::PrepareBeams(const LaserScan& scan) {
  if (!beam_dirs_ || !beam_dirs_->Matches(scan)) beam_dirs_ = BeamDirections::Of(scan);
  Beams b;
  const double max_range = std::min(config_.max_range_m, scan.range_max);
  const double usable = std::min(config_.max_urange_m, max_range);
  const std::size_t step = static_cast<std::size_t>(config_.lskip) + 1;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.IsValid(i) || scan.ranges[i] > max_range) continue;
    const Eigen::Vector2d& dir = beam_dirs_->Direction(i);
    const double r = scan.ranges[i];
    if (r <= usable && i % step == 0) {  // matching beams: every (lskip+1)-th
      b.match.points.push_back(dir * r);
      b.match.dirs.push_back(dir);
    }
    b.ends.push_back(dir * std::min(r, usable));
    b.hit.push_back(r <= usable);
  }
  // Of those, only end points at least match_point_spacing_m from the previous one kept.
  if (config_.match_point_spacing_m > 0) b.match = ThinBeams(b.match, config_.match_point_spacing_m);
  if (config_.matcher.coarse_levels > 0) b.coarse = ThinBeams(b.match, config_.matcher.coarse_point_spacing_m);
  return b;
}

void RbpfSlam::Insert(Particle& p, const Beams& beams) const {
  const Pose2 laser = p.pose * config_.laser_in_base;
  const Eigen::Vector2d origin = laser.Translation();
  const Pose2::PointMap to_map = laser.Mapping();
  for (std::size_t i = 0; i < beams.ends.size(); ++i) p.map.InsertBeam(origin, to_map(beams.ends[i]), beams.hit[i]);
}

void RbpfSlam::AddScan(const LaserScan& scan, const Odometry& odom_at_scan) {
  ++counters_.scans;
  if (CheckScanConsistency(scan).has_value()) {
    ++counters_.skipped_bad_header;
    return;
  }
  if (started_ && scan.stamp_s < last_stamp_s_) {
    ++counters_.skipped_time_backwards;
    return;
  }
  if (!HasMatchBeam(scan)) {
    ++counters_.skipped_no_beams;
    return;
  }
  if (started_ && scan.size() != last_beam_count_) ++counters_.beam_count_changes;
  last_beam_count_ = scan.size();
  last_stamp_s_ = scan.stamp_s;

  // Odometry step since the previous scan, with missing and jumping odometry replaced.
  Pose2 delta;
  if (!IsFinite(odom_at_scan.pose)) {
    ++counters_.odom_missing;
    pending_extra_xy_ = std::hypot(pending_extra_xy_, config_.missing_sigma_xy_m);
    pending_extra_theta_ = std::hypot(pending_extra_theta_, config_.missing_sigma_theta_rad);
    force_update_ = true;
  } else {
    if (have_odom_) {
      delta = Between(last_odom_, odom_at_scan.pose);
      if (std::hypot(delta.x, delta.y) > config_.odom_jump_m || std::abs(delta.theta) > config_.odom_jump_rad) {
        ++counters_.odom_jumps;
        delta = Pose2{};
        pending_extra_xy_ = std::hypot(pending_extra_xy_, config_.jump_sigma_xy_m);
        pending_extra_theta_ = std::hypot(pending_extra_theta_, config_.jump_sigma_theta_rad);
        pending_jump_ = true;
        force_update_ = true;
      }
    }
    last_odom_ = odom_at_scan.pose;
    have_odom_ = true;
  }

  if (!started_) {
    // First scan: every particle starts at the odometry pose (identity when missing) with one map.
    started_ = true;
    last_processed_stamp_s_ = scan.stamp_s;
    const Pose2 start = IsFinite(odom_at_scan.pose) ? odom_at_scan.pose : Pose2{};
    Particle& first = particles_.front();
    first.pose = first.pose_at_update = start;
    Insert(first, PrepareBeams(scan));
    for (std::size_t i = 1; i < particles_.size(); ++i) {
      particles_[i].pose = particles_[i].pose_at_update = start;
      particles_[i].map = first.map;  // shares every tile
      particles_[i].twin_of = 0;
    }
    ++counters_.processed;
    force_update_ = false;
    pending_extra_xy_ = pending_extra_theta_ = 0.0;
    pending_jump_ = false;
    AppendPaths(scan.stamp_s);
    return;
  }

  // Follow the odometry mean until the next processed scan.
  motion_since_update_ = motion_since_update_ * delta;
  linear_since_update_ += std::hypot(delta.x, delta.y);
  angular_since_update_ += std::abs(delta.theta);
  for (Particle& p : particles_) p.pose = p.pose_at_update * motion_since_update_;

  if (force_update_ || linear_since_update_ >= config_.linear_update_m ||
      angular_since_update_ >= config_.angular_update_rad ||
      (config_.temporal_update_s >= 0 && scan.stamp_s - last_processed_stamp_s_ > config_.temporal_update_s)) {
    last_processed_stamp_s_ = scan.stamp_s;
    ProcessScan(PrepareBeams(scan), pending_extra_xy_, pending_extra_theta_, pending_jump_);
    motion_since_update_ = Pose2{};
    linear_since_update_ = angular_since_update_ = 0.0;
    pending_extra_xy_ = pending_extra_theta_ = 0.0;
    pending_jump_ = false;
    force_update_ = false;
  }
  AppendPaths(scan.stamp_s);
}

void RbpfSlam::ForEachParticle(std::size_t n, const std::function<void(std::size_t)>& work) const {
  // work(i) touches only particle i's data, so the result does not depend on which thread ran it.
  ParallelFor(n, config_.threads, [&work](std::size_t i, int) { work(i); });
}

void RbpfSlam::ProcessScan(const Beams& beams, double extra_xy, double extra_theta, bool after_jump) {
  ++counters_.processed;
  const Pose2& mount = config_.laser_in_base;
  const Pose2 mount_inv = mount.Inverse();
  // Improved proposal: each particle's pose is matched in its own map (see Proposal). All random
  // draws happen first, in particle order, so the random stream and hence the result do not depend
  // on how many threads then match the particles (each reads only its own map).
  const std::size_t n = particles_.size();
  const bool gaussian = config_.proposal == Proposal::kGaussian;
  std::vector<Pose2> sampled(n);
  std::vector<std::array<double, 3>> normals(gaussian ? n : 0);
  for (std::size_t i = 0; i < n; ++i) {
    sampled[i] =
        SampleMotion(particles_[i].pose_at_update, motion_since_update_, config_.motion, rng_, extra_xy, extra_theta);
    if (gaussian)
      for (double& z : normals[i]) z = rng_.Normal();
  }
  struct Outcome {
    Pose2 pose;
    double log_likelihood = 0.0;
    bool rejected = false;
  };
  // Gaussian: climb from the odometry prediction (p.pose), except after bad odometry, whose wide
  // extra noise is there to spread the search (then from the motion sample); GMapping: always from
  // the motion sample. Climbing from the prediction, a twin (same pose and map as an earlier
  // particle, see Particle::twin_of) climbs as that particle does, so its climb and fit are reused.
  const bool from_prediction = gaussian && extra_xy == 0.0 && extra_theta == 0.0;
  // After bad odometry: the window of its extra noise is searched once, in the map of the particle of
  // highest weight (relocalization.hpp), and every particle's climb starts from its prediction moved
  // by the correction found there (the particles' maps agree to within a few cells).
  std::vector<Pose2> starts = sampled;
  if (extra_xy > 0.0 || extra_theta > 0.0) {
    std::size_t top = 0;
    for (std::size_t i = 1; i < n; ++i)
      if (particles_[i].log_weight > particles_[top].log_weight) top = i;
    // ±3 sigmas of the extra noise; after a jump every heading, as the odometry says nothing of the
    // turn it hid.
    RelocalizationWindow window;
    window.half_xy_m = 3.0 * extra_xy;
    window.half_theta_rad = after_jump ? M_PI : 3.0 * extra_theta;
    const RelocalizationResult found =
        Relocalize(matcher_, particles_[top].map, particles_[top].pose * mount, beams.match, window, config_.threads);
    if (found.moved) ++counters_.relocalizations;
    const Pose2 correction = particles_[top].pose.Inverse() * (found.laser_pose * mount_inv);
    for (std::size_t i = 0; i < n; ++i) starts[i] = particles_[i].pose * correction;
  }
  std::vector<std::size_t> leaders, twins;
  for (std::size_t i = 0; i < n; ++i) (from_prediction && particles_[i].twin_of >= 0 ? twins : leaders).push_back(i);
  std::vector<MatchResult> climbs(n);
  std::vector<std::optional<GaussianProposal>> fits(n);
  std::vector<Outcome> outcomes(n);
  // The outcome of particle i from the climb and fit of particle l (i itself or the one it twins).
  auto finish = [&](std::size_t i, std::size_t l) {
    Outcome& o = outcomes[i];
    o.rejected = !(climbs[l].score > config_.minimum_score);
    if (fits[l]) {
      o.pose = DrawFrom(*fits[l], normals[i]);
      o.log_likelihood = fits[l]->log_eta;
      return;
    }
    o.pose = o.rejected ? sampled[i] : climbs[l].laser_pose * mount_inv;
    o.log_likelihood = matcher_.LogLikelihood(particles_[i].map, o.pose * mount, beams.match);
  };
  ForEachParticle(leaders.size(), [&](std::size_t k) {
    const std::size_t i = leaders[k];
    const Particle& p = particles_[i];
    // The motion prior's penalty (RbpfConfig::motion_prior_weight), on climbs from the prediction.
    ClimbPenalty penalty;
    if (from_prediction && config_.motion_prior_weight > 0.0)
      penalty = [&](const Pose2& laser_pose) {
        return -config_.motion_prior_weight *
               MotionLogDensity(p.pose_at_update, motion_since_update_, laser_pose * mount_inv, config_.motion);
      };
    climbs[i] = matcher_.Optimize(p.map, (from_prediction ? p.pose : starts[i]) * mount, beams.match,
                                  beams.coarse.points.empty() ? nullptr : &beams.coarse, penalty);
    if (gaussian && climbs[i].score > config_.minimum_score) {
      const MotionPrior prior{p.pose_at_update, motion_since_update_, config_.motion, extra_xy, extra_theta};
      fits[i] = FitGaussianProposal(matcher_, p.map, beams.match, mount, climbs[i].laser_pose * mount_inv, prior,
                                    proposal_steps_);
    }
    finish(i, i);
  });
  ForEachParticle(twins.size(), [&](std::size_t k) {
    finish(twins[k], static_cast<std::size_t>(particles_[twins[k]].twin_of));
  });
  for (std::size_t i : leaders) counters_.match_evaluations += static_cast<std::size_t>(climbs[i].evaluations);
  for (Particle& p : particles_) p.twin_of = -1;  // their poses differ from here on
  std::vector<double> log_weights;
  log_weights.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    Particle& p = particles_[i];
    p.pose = outcomes[i].pose;
    if (outcomes[i].rejected) ++counters_.matches_rejected;
    p.log_weight += outcomes[i].log_likelihood;
    p.weight_sum += outcomes[i].log_likelihood;
    log_weights.push_back(p.log_weight);
  }
  const std::vector<double> w =
      NormalizeLogWeights(log_weights, 1.0 / (config_.ogain * static_cast<double>(particles_.size())));
  counters_.last_neff = EffectiveSampleSize(w);
  if (counters_.last_neff < config_.resample_threshold * static_cast<double>(particles_.size())) {
    ++counters_.resamplings;
    const std::vector<int> parents = LowVarianceResample(w, rng_);
    std::vector<Particle> next;
    next.reserve(particles_.size());
    std::vector<int> first_copy(particles_.size(), -1);  // per parent: its first copy in `next`
    for (int i : parents) {
      next.push_back(particles_[static_cast<std::size_t>(i)]);  // map tiles and path shared
      next.back().log_weight = 0.0;
      int& first = first_copy[static_cast<std::size_t>(i)];
      if (first >= 0) next.back().twin_of = first;
      else first = static_cast<int>(next.size()) - 1;
    }
    particles_ = std::move(next);
  }
  // Map insertion, one particle per thread: in a concurrent-write phase each grid clones every tile
  // it shared at the start, so no grid writes a tile another may be cloning. The phase is used for
  // any thread count, so maps and tile statistics do not depend on it. A twin (a copy made by this
  // resampling) would write the same cells at the same pose: it drops its map first, so the one it
  // twins may write tiles in place, and then shares that particle's new map.
  for (Particle& p : particles_) {
    p.pose_at_update = p.pose;
    if (p.twin_of >= 0) p.map = budget_grid_;
  }
  std::vector<std::size_t> writers;
  for (std::size_t i = 0; i < n; ++i)
    if (particles_[i].twin_of < 0) writers.push_back(i);
  budget_grid_.budget().BeginPhase();
  for (std::size_t i : writers) particles_[i].map.BeginConcurrentWrites();
  // Ends the phase and hands the twins their maps also when an insertion throws (memory bound), so
  // every twin holds what the particle it twins holds.
  struct PhaseEnd {
    RbpfSlam& slam;
    ~PhaseEnd() {
      for (Particle& p : slam.particles_) p.map.EndConcurrentWrites();
      slam.budget_grid_.budget().EndPhase();
      for (Particle& p : slam.particles_)
        if (p.twin_of >= 0) p.map = slam.particles_[static_cast<std::size_t>(p.twin_of)].map;
    }
  } phase_end{*this};
  ForEachParticle(writers.size(), [&](std::size_t k) { Insert(particles_[writers[k]], beams); });
}

void RbpfSlam::AppendPaths(double stamp_s) {
  for (Particle& p : particles_) p.path = std::make_shared<PathNode>(StampedPose{stamp_s, p.pose}, std::move(p.path));
}

int RbpfSlam::BestParticle() const {
  int best = 0;
  for (std::size_t i = 1; i < particles_.size(); ++i)
    if (particles_[i].weight_sum > particles_[static_cast<std::size_t>(best)].weight_sum) best = static_cast<int>(i);
  return best;
}

Pose2 RbpfSlam::CurrentPose() const { return particles_[static_cast<std::size_t>(BestParticle())].pose; }

std::vector<StampedPose> RbpfSlam::Trajectory() const {
  return PathOf(particles_[static_cast<std::size_t>(BestParticle())].path.get());
}

OccupancyGrid RbpfSlam::Map() const { return particles_[static_cast<std::size_t>(BestParticle())].map.ToOccupancyGrid(); }

SlamStats RbpfSlam::Stats() const {
  SlamStats s;
  auto add = [&s](const char* k, double v) { s.values.emplace_back(k, v); };
  add("scans", static_cast<double>(counters_.scans));
  add("processed_scans", static_cast<double>(counters_.processed));
  add("resamplings", static_cast<double>(counters_.resamplings));
  add("skipped_bad_header", static_cast<double>(counters_.skipped_bad_header));
  add("skipped_no_beams", static_cast<double>(counters_.skipped_no_beams));
  add("skipped_time_backwards", static_cast<double>(counters_.skipped_time_backwards));
  add("beam_count_changes", static_cast<double>(counters_.beam_count_changes));
  add("odom_missing", static_cast<double>(counters_.odom_missing));
  add("odom_jumps", static_cast<double>(counters_.odom_jumps));
  add("relocalizations", static_cast<double>(counters_.relocalizations));
  add("matches_rejected", static_cast<double>(counters_.matches_rejected));
  add("match_evaluations", static_cast<double>(counters_.match_evaluations));
  add("last_neff", counters_.last_neff);
  add("live_tiles", static_cast<double>(LiveTiles()));
  add("peak_tiles", static_cast<double>(PeakTiles()));
  add("peak_map_mb", static_cast<double>(PeakTiles() * grid::TileBudget::kTileBytes) / 1048576.0);
  return s;
}

}  // namespace mwf::slam::rbpf
