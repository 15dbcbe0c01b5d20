// CLEAR-MOT (Bernardin & Stiefelhagen 2008), Section 2.1.
#include "bench/eval_tracking/clear_mot.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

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

}  // namespace

double ClearMotResult::Mota() const {
  if (ground_truth == 0) return 1.0;
  return 1.0 - static_cast<double>(misses + false_positives + id_switches) / static_cast<double>(ground_truth);
}

double ClearMotResult::Motp() const { return matches == 0 ? 0.0 : distance_sum_m / static_cast<double>(matches); }

std::string ClearMotResult::ToJson() const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "{\"frames\": %zu, \"ground_truth\": %zu, \"hypotheses\": %zu, \"matches\": %zu, \"misses\": %zu, "
                "\"false_positives\": %zu, \"id_switches\": %zu, \"mota\": %.6f, \"motp_m\": %.6f}",
                frames, ground_truth, hypotheses, matches, misses, false_positives, id_switches, Mota(), Motp());
  return buf;
}

void ClearMot::AddFrame(const std::vector<MotObject>& truth_in, const std::vector<MotObject>& hyps_in) {
  const std::vector<MotObject> truth = Finite(truth_in, "object");
  const std::vector<MotObject> hyps = Finite(hyps_in, "hypothesis");
  const double t = config_.match_threshold_m;
  std::vector<int> truth_match(truth.size(), -1), hyp_match(hyps.size(), -1);
  // 1. Keep last frame's correspondences that are still valid.
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const auto prev = previous_.find(truth[i].id);
    if (prev == previous_.end()) continue;
    for (std::size_t j = 0; j < hyps.size(); ++j)
      if (hyps[j].id == prev->second && hyp_match[j] < 0 && (truth[i].position - hyps[j].position).norm() <= t) {
        truth_match[i] = static_cast<int>(j);
        hyp_match[j] = static_cast<int>(i);
        break;
      }
  }
  // 2. Hungarian assignment of the rest within T.
  std::vector<std::size_t> free_t, free_h;
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (truth_match[i] < 0) free_t.push_back(i);
  for (std::size_t j = 0; j < hyps.size(); ++j)
    if (hyp_match[j] < 0) free_h.push_back(j);
  Eigen::MatrixXd cost(static_cast<Eigen::Index>(free_t.size()), static_cast<Eigen::Index>(free_h.size()));
  for (std::size_t a = 0; a < free_t.size(); ++a)
    for (std::size_t b = 0; b < free_h.size(); ++b)
      cost(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) =
          (truth[free_t[a]].position - hyps[free_h[b]].position).norm();
  const tracking::Assignment as = tracking::SolveGatedAssignment(cost, t);
  for (std::size_t a = 0; a < free_t.size(); ++a) {
    const int b = as.row_to_col[a];
    if (b < 0) continue;
    const std::size_t i = free_t[a], j = free_h[static_cast<std::size_t>(b)];
    truth_match[i] = static_cast<int>(j);
    hyp_match[j] = static_cast<int>(i);
    // 3. A new correspondence that contradicts the object's last one is a mismatch.
    const auto last = last_seen_.find(truth[i].id);
    if (last != last_seen_.end() && last->second != hyps[j].id) ++result_.id_switches;
  }
  // 4. Counts and the correspondence memory.
  previous_.clear();
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth_match[i] < 0) {
      ++result_.misses;
      continue;
    }
    const MotObject& h = hyps[static_cast<std::size_t>(truth_match[i])];
    ++result_.matches;
    result_.distance_sum_m += (truth[i].position - h.position).norm();
    previous_[truth[i].id] = h.id;
    last_seen_[truth[i].id] = h.id;
  }
  for (std::size_t j = 0; j < hyps.size(); ++j)
    if (hyp_match[j] < 0) ++result_.false_positives;
  result_.ground_truth += truth.size();
  result_.hypotheses += hyps.size();
  ++result_.frames;
}

}  // namespace mwf::eval_tracking
