// Leg/person tracker, paper Section II-A (Leigh et al. 2015): KF per leg, GNN via Munkres,
// person initiation from leg pairs (δ moved together, confidence > c_min, free space),
// deletion by P[0,0] > ε or confidence < c_min.
#include "core/tracking/tracker.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "core/tracking/munkres.hpp"

namespace mwf::tracking {

Tracker::Tracker(const TrackerConfig& config) : config_(config), grid_(config.grid) {}

void Tracker::Reset() {
  legs_.clear();
  people_.clear();
  candidates_.clear();
  grid_.Clear();
}

bool Tracker::Update(const TrackerInput& in) {
  if (!std::isfinite(in.stamp_s) || (has_stamp_ && in.stamp_s <= last_stamp_)) {
    ++stats_.scans_skipped_time;
    return false;
  }
  const Pose2& pose = in.scan_in_odom;
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) {
    ++stats_.scans_skipped_pose;
    return false;
  }
  double dt = has_stamp_ ? in.stamp_s - last_stamp_ : config_.kalman.reference_period_s;
  if (dt > config_.max_time_gap_s) {
    // After a long gap every covariance would exceed ε anyway: start over, keeping id counters.
    Reset();
    ++stats_.resets;
    dt = config_.kalman.reference_period_s;
  }
  last_stamp_ = in.stamp_s;
  has_stamp_ = true;

  // Detections into the odometry frame: the strong ones (≥ γ) first, then the weak ones that may
  // continue a track.
  std::vector<LegDetection> dets;
  dets.reserve(in.legs.size() + in.weak.size());
  auto add = [&](const LegDetection& d) {
    if (!d.position.allFinite() || !std::isfinite(d.confidence)) {
      ++stats_.detections_dropped;
      return false;
    }
    dets.push_back({pose.Transform(d.position), std::clamp(d.confidence, 0.0, 1.0)});
    return true;
  };
  for (const LegDetection& d : in.legs) add(d);
  const std::size_t num_strong = dets.size();
  std::vector<std::size_t> weak_of_det;  // input index of each weak detection in dets
  if (config_.weak_detections_continue)
    for (std::size_t i = 0; i < in.weak.size(); ++i)
      if (add(in.weak[i].detection)) weak_of_det.push_back(i);
  const std::vector<bool> continued = AssociateAndUpdate(dets, num_strong, dt);

  // Static points: the unclassified clusters and the weak ones that continued no track.
  std::vector<bool> weak_is_leg(in.weak.size(), false);
  for (std::size_t k = 0; k < weak_of_det.size(); ++k) weak_is_leg[weak_of_det[k]] = continued[k];
  std::vector<Eigen::Vector2d> statics;
  statics.reserve(in.static_points.size());
  const Pose2::PointMap to_frame = pose.Mapping();
  for (const Eigen::Vector2d& p : in.static_points) statics.push_back(to_frame(p));
  for (std::size_t i = 0; i < in.weak.size(); ++i)
    if (!weak_is_leg[i])
      for (const Eigen::Vector2d& p : in.weak[i].points) statics.push_back(to_frame(p));
  grid_.Insert(statics, in.stamp_s, dt);

  DeleteLegs();
  UpdatePeople(dt);
  StartPeople();

  if (++scans_since_prune_ >= 40) {
    grid_.Prune(pose.Translation(), in.stamp_s);
    scans_since_prune_ = 0;
  }
  ++stats_.scans_accepted;
  return true;
}

std::vector<bool> Tracker::AssociateAndUpdate(const std::vector<LegDetection>& dets, std::size_t num_strong,
                                               double dt) {
  const double alpha = std::pow(config_.confidence_alpha, dt / config_.kalman.reference_period_s);
  for (LegTrack& t : legs_) t.filter.Predict(dt);
  // Gated GNN on the Euclidean distance between predicted tracks and detections. The gate covers
  // the measurement error (gate_m) and how far a leg can swing off its constant-velocity prediction
  // in one scan period (gate_speed_mps · Δt), so it is the same at 40 Hz and at 7.5 Hz.
  // Δt is capped at the slowest scan period served (5 Hz): after dropped scans the gate must not
  // outgrow the distance between two people's legs. A weak detection may continue a track that has
  // moved, belongs to a person, or had a strong detection within weak_only_static_s: a track on a
  // static object, started by one strong vote, must not live on weak votes for ever (and hide its
  // object from the free-space grid).
  constexpr double kGateMaxPeriodS = 0.2;
  const double gate = config_.gate_m + config_.gate_speed_mps * std::min(dt, kGateMaxPeriodS);
  const double no_pair = std::numeric_limits<double>::quiet_NaN();
  Eigen::MatrixXd cost(static_cast<Eigen::Index>(legs_.size()), static_cast<Eigen::Index>(dets.size()));
  for (std::size_t i = 0; i < legs_.size(); ++i) {
    const bool takes_weak = legs_[i].person_id != 0 || legs_[i].path_m > 0.0 ||
                            last_stamp_ - legs_[i].last_strong_s <= config_.weak_only_static_s;
    for (std::size_t j = 0; j < dets.size(); ++j)
      cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          j < num_strong || takes_weak ? (legs_[i].filter.position() - dets[j].position).norm() : no_pair;
  }
  const Assignment a = SolveGatedAssignment(cost, gate);
  for (std::size_t i = 0; i < legs_.size(); ++i) {
    LegTrack& t = legs_[i];
    const int j = a.row_to_col[i];
    t.matched = j >= 0;
    const double dc = t.matched ? dets[static_cast<std::size_t>(j)].confidence : 0.0;
    if (t.matched) {
      if (static_cast<std::size_t>(j) < num_strong) t.last_strong_s = last_stamp_;
      t.filter.Update(dets[static_cast<std::size_t>(j)].position);
      const double moved = (t.filter.position() - t.odometer_anchor).norm();
      if (moved >= config_.motion_dead_band_m) {
        t.path_m += moved;
        t.odometer_anchor = t.filter.position();
      }
    }
    t.confidence = alpha * t.confidence + (1.0 - alpha) * dc;  // Eq. 6
  }
  // Unmatched strong detections start tracks at [x y 0 0] with P0 (Eq. 5); weak ones never do.
  for (std::size_t j = 0; j < num_strong; ++j) {
    if (a.col_to_row[j] >= 0) continue;
    LegTrack t{next_leg_id_++, LegKalman(dets[j].position, config_.kalman), dets[j].confidence, true, 0};
    t.odometer_anchor = dets[j].position;
    t.last_strong_s = last_stamp_;
    legs_.push_back(std::move(t));
  }
  std::vector<bool> continued(dets.size() - num_strong);
  for (std::size_t j = num_strong; j < dets.size(); ++j) continued[j - num_strong] = a.col_to_row[j] >= 0;
  return continued;
}

bool Tracker::MovedTogether(const LegTrack& a, const LegTrack& b, const Candidate& c) const {
  if (config_.motion == InitiationMotion::kDisplacement)
    return (a.filter.position() - c.anchor_a).norm() >= config_.delta_m &&
           (b.filter.position() - c.anchor_b).norm() >= config_.delta_m;
  return a.path_m - c.path_a_m >= config_.delta_m && b.path_m - c.path_b_m >= config_.delta_m;
}

void Tracker::DeleteLegs() {
  std::vector<std::uint32_t> gone;
  for (const LegTrack& t : legs_)
    if (!(t.filter.covariance()(0, 0) <= config_.epsilon) || !(t.confidence >= config_.c_min)) gone.push_back(t.id);
  if (gone.empty()) return;
  auto is_gone = [&](std::uint32_t id) { return std::find(gone.begin(), gone.end(), id) != gone.end(); };
  legs_.erase(std::remove_if(legs_.begin(), legs_.end(), [&](const LegTrack& t) { return is_gone(t.id); }),
              legs_.end());
  for (auto it = candidates_.begin(); it != candidates_.end();)
    it = (is_gone(it->first.first) || is_gone(it->first.second)) ? candidates_.erase(it) : std::next(it);
  for (Person& p : people_)
    for (std::uint32_t& leg : p.legs)
      if (leg != 0 && is_gone(leg)) leg = 0;
}

LegTrack* Tracker::FindLeg(std::uint32_t id) {
  for (LegTrack& t : legs_)
    if (t.id == id) return &t;
  return nullptr;
}

const LegTrack* Tracker::FindLeg(std::uint32_t id) const {
  for (const LegTrack& t : legs_)
    if (t.id == id) return &t;
  return nullptr;
}

std::uint32_t Tracker::NearestFreeLeg(const Eigen::Vector2d& p, double max_dist) const {
  std::uint32_t best = 0;
  double best_d = max_dist;
  for (const LegTrack& t : legs_) {
    if (t.person_id != 0 || !(t.confidence > config_.c_min)) continue;
    const double d = (t.filter.position() - p).norm();
    if (d <= best_d) {
      best_d = d;
      best = t.id;
    }
  }
  return best;
}

void Tracker::RefreshPerson(Person& p) const {
  const LegTrack* a = p.legs[0] ? FindLeg(p.legs[0]) : nullptr;
  const LegTrack* b = p.legs[1] ? FindLeg(p.legs[1]) : nullptr;
  if (a && b) {
    p.position = 0.5 * (a->filter.position() + b->filter.position());
    p.velocity = 0.5 * (a->filter.velocity() + b->filter.velocity());
    p.covariance = 0.25 * (a->filter.position_covariance() + b->filter.position_covariance());
    p.confidence = 0.5 * (a->confidence + b->confidence);
  } else if (a || b) {
    const LegTrack* l = a ? a : b;
    p.position = l->filter.position();
    p.velocity = l->filter.velocity();
    p.covariance = l->filter.position_covariance();
    p.confidence = l->confidence;
  }
}

void Tracker::UpdatePeople(double dt) {
  const double alpha = std::pow(config_.confidence_alpha, dt / config_.kalman.reference_period_s);
  const double q = config_.kalman.q * dt / config_.kalman.reference_period_s;
  for (Person& p : people_) {
    LegTrack* a = p.legs[0] ? FindLeg(p.legs[0]) : nullptr;
    LegTrack* b = p.legs[1] ? FindLeg(p.legs[1]) : nullptr;
    // Legs that drifted apart: the less confident one leaves the person.
    if (a && b && (a->filter.position() - b->filter.position()).norm() > config_.max_pair_distance_m) {
      const int slot = a->confidence < b->confidence ? 0 : 1;
      LegTrack*& released = slot == 0 ? a : b;
      released->person_id = 0;
      released->free_since_path_m = released->path_m;
      p.legs[slot] = 0;
      released = nullptr;
    }
    if (!a && !b) {
      // Both legs lost (occlusion): coast at constant velocity, re-acquire a free leg nearby.
      p.position += p.velocity * dt;
      p.covariance += Eigen::Matrix2d::Identity() * q;
      p.confidence *= alpha;
      const std::uint32_t id = NearestFreeLeg(p.position, config_.max_pair_distance_m);
      if (id != 0) {
        p.legs[0] = id;
        a = FindLeg(id);
        a->person_id = p.id;
      }
    }
    if ((a != nullptr) != (b != nullptr)) {
      // One leg (the other occluded or merged): take the nearest free leg track as the second.
      const LegTrack* l = a ? a : b;
      const std::uint32_t id = NearestFreeLeg(l->filter.position(), config_.max_pair_distance_m);
      if (id != 0) {
        p.legs[a ? 1 : 0] = id;
        FindLeg(id)->person_id = p.id;
      }
    }
    if (p.legs[0] || p.legs[1]) {
      RefreshPerson(p);
      p.last_leg_stamp_s = last_stamp_;
    }
  }
  people_.erase(std::remove_if(people_.begin(), people_.end(),
                               [&](const Person& p) {
                                 return !p.legs[0] && !p.legs[1] &&
                                        last_stamp_ - p.last_leg_stamp_s > config_.person_coast_s;
                               }),
                people_.end());
}

void Tracker::StartPeople() {
  // Pairs of free leg tracks close enough to be one person become candidates, anchored where they
  // were when first paired; a candidate that separates is dropped.
  std::vector<const LegTrack*> free;
  for (const LegTrack& t : legs_)
    if (t.person_id == 0) free.push_back(&t);
  for (auto it = candidates_.begin(); it != candidates_.end();) {
    const LegTrack* a = FindLeg(it->first.first);
    const LegTrack* b = FindLeg(it->first.second);
    const bool keep = a && b && a->person_id == 0 && b->person_id == 0 &&
                      (a->filter.position() - b->filter.position()).norm() <= config_.max_pair_distance_m;
    it = keep ? std::next(it) : candidates_.erase(it);
  }
  std::vector<std::tuple<double, std::uint32_t, std::uint32_t, bool>> ready;  // bool: only by region
  for (std::size_t i = 0; i < free.size(); ++i)
    for (std::size_t j = i + 1; j < free.size(); ++j) {
      const LegTrack* a = free[i];
      const LegTrack* b = free[j];
      if (a->id > b->id) std::swap(a, b);
      const double d = (a->filter.position() - b->filter.position()).norm();
      if (d > config_.max_pair_distance_m) continue;
      const auto key = std::make_pair(a->id, b->id);
      auto it = candidates_.find(key);
      if (it == candidates_.end()) {
        candidates_.emplace(key, Candidate{a->filter.position(), b->filter.position(), a->path_m, b->path_m, last_stamp_});
        continue;
      }
      const bool moved = MovedTogether(*a, *b, it->second);
      const bool expected = expected_ && last_stamp_ - it->second.paired_since_s >= config_.expected_min_pair_s &&
                            expected_->Contains(a->filter.position()) && expected_->Contains(b->filter.position());
      const bool confident = a->confidence > config_.c_min && b->confidence > config_.c_min;
      const bool in_free = grid_.IsFree(a->filter.position(), last_stamp_) &&
                           grid_.IsFree(b->filter.position(), last_stamp_);
      if ((moved || expected) && confident && in_free) ready.emplace_back(d, a->id, b->id, !moved);
    }
  // Closest qualifying pairs first; a leg joins at most one person.
  std::sort(ready.begin(), ready.end());
  for (const auto& [d, ida, idb, by_region] : ready) {
    LegTrack* a = FindLeg(ida);
    LegTrack* b = FindLeg(idb);
    if (a->person_id != 0 || b->person_id != 0) continue;
    StartPerson(*a, b);
    candidates_.erase(std::make_pair(ida, idb));
    if (by_region) ++stats_.people_started_in_region;
  }
  // A lone leg track (its partner hidden behind it or merged into its cluster) that travelled
  // single_leg_path_m on its own (since it started, or since it left a person) with a confident
  // classification, in free space, starts a person with one leg. A leg with another free leg track
  // within pairing distance is left to the pair rule above.
  if (config_.single_leg_min_confidence <= 0.0) return;
  auto has_partner = [&](const LegTrack& t) {
    for (const LegTrack& o : legs_)
      if (o.id != t.id && o.person_id == 0 &&
          (o.filter.position() - t.filter.position()).norm() <= config_.max_pair_distance_m)
        return true;
    return false;
  };
  for (LegTrack& t : legs_) {
    if (t.person_id != 0 || t.path_m - t.free_since_path_m < config_.single_leg_path_m ||
        !(t.confidence >= config_.single_leg_min_confidence) ||
        !grid_.IsFree(t.filter.position(), last_stamp_) || has_partner(t))
      continue;
    StartPerson(t, nullptr);
    ++stats_.people_started_single;
  }
}

void Tracker::StartPerson(LegTrack& a, LegTrack* b) {
  Person p;
  p.id = next_person_id_++;
  p.legs[0] = a.id;
  a.person_id = p.id;
  if (b != nullptr) {
    p.legs[1] = b->id;
    b->person_id = p.id;
  }
  RefreshPerson(p);
  p.last_leg_stamp_s = last_stamp_;
  people_.push_back(p);
  ++stats_.people_started;
}

std::vector<PersonTrack> Tracker::People() const {
  std::vector<PersonTrack> out;
  out.reserve(people_.size());
  for (const Person& p : people_) out.push_back({p.id, p.position, p.velocity, p.covariance, p.confidence});
  return out;
}

std::vector<PersonTrack> PeopleInFrame(const std::vector<PersonTrack>& people, const Pose2& frame_in_odom) {
  const Pose2 odom_in_frame = frame_in_odom.Inverse();
  const Eigen::Matrix2d rot = odom_in_frame.Matrix().topLeftCorner<2, 2>();
  std::vector<PersonTrack> out = people;
  for (PersonTrack& p : out) {
    p.position = odom_in_frame.Transform(p.position);
    p.velocity = rot * p.velocity;
    p.covariance = rot * p.covariance * rot.transpose();
  }
  return out;
}

}  // namespace mwf::tracking
