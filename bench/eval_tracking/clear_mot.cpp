// CLEAR-MOT (Bernardin & Stiefelhagen 2008, Section 2.1) with the rules of clear_mot.py of
// leg_tracker_benchmarks, as listed in clear_mot.hpp.
#include "bench/eval_tracking/clear_mot.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include "bench/export/json_io.hpp"
#include "core/tracking/munkres.hpp"

namespace mwf::eval_tracking {
namespace {

std::vector<MotObject> Finite(const std::vector<MotObject>& in, const char* what) {
  std::vector<MotObject> out;
  std::set<std::int64_t> ids;
  for (const MotObject& o : in) {
    if (!o.position.allFinite()) continue;
    if (!ids.insert(o.id).second)
      throw std::invalid_argument(std::string("ClearMot: duplicate ") + what + " id " + std::to_string(o.id));
    out.push_back(o);
  }
  return out;
}

// Index of the object with this id, or -1.
int Find(const std::vector<MotObject>& v, std::int64_t id) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i].id == id) return static_cast<int>(i);
  return -1;
}

}  // namespace

const char* ToString(MotEventKind kind) {
  switch (kind) {
    case MotEventKind::kMatch: return "match";
    case MotEventKind::kSwitch: return "switch";
    case MotEventKind::kMiss: return "miss";
    case MotEventKind::kFalsePositive: return "fp";
  }
  return "?";
}

double ClearMotResult::Mota() const {
  if (ground_truth == 0) return 1.0;
  return 1.0 - static_cast<double>(misses + false_positives + id_switches) / static_cast<double>(ground_truth);
}

double ClearMotResult::Motp() const { return matches == 0 ? 0.0 : distance_sum_m / static_cast<double>(matches); }

nlohmann::ordered_json ClearMotResult::ToJson() const {
  nlohmann::ordered_json j;
  j["frames"] = frames;
  j["ground_truth"] = ground_truth;
  j["hypotheses"] = hypotheses;
  j["matches"] = matches;
  j["correct"] = correct;
  j["misses"] = misses;
  j["false_positives"] = false_positives;
  j["id_switches"] = id_switches;
  j["mota"] = exporter::NumberF(Mota(), 6);
  j["motp_m"] = exporter::NumberF(Motp(), 6);
  return j;
}

std::vector<MotEvent> ClearMot::AddFrame(const std::vector<MotObject>& truth_in, const std::vector<MotObject>& hyps_in) {
  const std::vector<MotObject> truth = Finite(truth_in, "object");
  const std::vector<MotObject> hyps = Finite(hyps_in, "hypothesis");
  const double t = config_.match_threshold_m;
  auto dist = [&](std::size_t i, std::size_t j) { return (truth[i].position - hyps[j].position).norm(); };
  std::vector<int> truth_match(truth.size(), -1), hyp_match(hyps.size(), -1);
  // 1. Remembered correspondences whose two ids are both present and still strictly within T.
  for (const auto& [hyp_id, truth_id] : hyp_to_truth_) {
    const int j = Find(hyps, hyp_id), i = Find(truth, truth_id);
    if (i < 0 || j < 0 || !(dist(static_cast<std::size_t>(i), static_cast<std::size_t>(j)) < t)) continue;
    truth_match[static_cast<std::size_t>(i)] = j;
    hyp_match[static_cast<std::size_t>(j)] = i;
  }
  // 2. Munkres on the plain distances of the rest (no gate), then only pairs strictly within T.
  std::vector<std::size_t> free_t, free_h;
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (truth_match[i] < 0) free_t.push_back(i);
  for (std::size_t j = 0; j < hyps.size(); ++j)
    if (hyp_match[j] < 0) free_h.push_back(j);
  if (!free_t.empty() && !free_h.empty()) {
    Eigen::MatrixXd cost(static_cast<Eigen::Index>(free_t.size()), static_cast<Eigen::Index>(free_h.size()));
    for (std::size_t a = 0; a < free_t.size(); ++a)
      for (std::size_t b = 0; b < free_h.size(); ++b)
        cost(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = dist(free_t[a], free_h[b]);
    const tracking::Assignment as = tracking::SolveAssignment(cost);
    for (std::size_t a = 0; a < free_t.size(); ++a) {
      const int b = as.row_to_col[a];
      if (b < 0) continue;
      const std::size_t i = free_t[a], j = free_h[static_cast<std::size_t>(b)];
      if (!(dist(i, j) < t)) continue;
      truth_match[i] = static_cast<int>(j);
      hyp_match[j] = static_cast<int>(i);
    }
  }
  // 3. Events and counts; a match contradicting the memory (either side) is an ID switch.
  std::vector<MotEvent> events;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth_match[i] < 0) continue;
    const MotObject& h = hyps[static_cast<std::size_t>(truth_match[i])];
    MotEvent e{MotEventKind::kMatch, true, true, truth[i], h, dist(i, static_cast<std::size_t>(truth_match[i]))};
    const auto by_hyp = hyp_to_truth_.find(h.id);
    if (by_hyp != hyp_to_truth_.end()) {
      if (by_hyp->second != truth[i].id) e.kind = MotEventKind::kSwitch;  // the track jumped
    } else if (truth_to_hyp_.count(truth[i].id) != 0) {
      e.kind = MotEventKind::kSwitch;  // the person was taken over by another track
    }
    ++(e.kind == MotEventKind::kSwitch ? result_.id_switches : result_.correct);
    ++result_.matches;
    result_.distance_sum_m += e.distance_m;
    events.push_back(e);
  }
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (truth_match[i] < 0) {
      events.push_back({MotEventKind::kMiss, true, false, truth[i], {}, 0.0});
      ++result_.misses;
    }
  for (std::size_t j = 0; j < hyps.size(); ++j)
    if (hyp_match[j] < 0) {
      events.push_back({MotEventKind::kFalsePositive, false, true, {}, hyps[j], 0.0});
      ++result_.false_positives;
    }
  // 4. Memory: forget every pair sharing an id with a match of this frame, then remember the matches.
  for (const MotEvent& e : events) {
    if (!e.has_truth || !e.has_hypothesis) continue;
    const auto h = hyp_to_truth_.find(e.hypothesis.id);
    if (h != hyp_to_truth_.end()) {
      truth_to_hyp_.erase(h->second);
      hyp_to_truth_.erase(h);
    }
    const auto o = truth_to_hyp_.find(e.truth.id);
    if (o != truth_to_hyp_.end()) {
      hyp_to_truth_.erase(o->second);
      truth_to_hyp_.erase(o);
    }
  }
  for (const MotEvent& e : events)
    if (e.has_truth && e.has_hypothesis) {
      hyp_to_truth_[e.hypothesis.id] = e.truth.id;
      truth_to_hyp_[e.truth.id] = e.hypothesis.id;
    }
  result_.ground_truth += truth.size();
  result_.hypotheses += hyps.size();
  ++result_.frames;
  return events;
}

}  // namespace mwf::eval_tracking
