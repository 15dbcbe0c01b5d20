// CLEAR-MOT metrics (Bernardin & Stiefelhagen 2008, "Evaluating multiple object tracking
// performance: the CLEAR MOT metrics") with the rules of the leg_tracker_benchmarks scorer
// (angusleigh/leg_tracker_benchmarks, clear_mot/scripts/clear_mot.py; Leigh et al. 2015):
//
//  * A frame is scored with whatever truth and hypotheses it has; a frame without truth still
//    counts its hypotheses as false positives (the caller scores every scan, see bag_run.hpp).
//  * A pair matches only when its distance is strictly below T (clear_mot.py: `dist < 0.75`).
//  * The remembered correspondences (hypothesis id → object id) are kept first when both ids are
//    present and still < T apart. The memory is not reset at a frame where a pair is absent: a pair
//    is forgotten only when its hypothesis or its object is matched to someone else.
//  * The rest are assigned by Munkres on the plain distance matrix of the remaining objects and
//    hypotheses (least total distance over min(#objects, #hypotheses) pairs, with no gate), and an
//    assigned pair counts as a match only when it is < T apart.
//  * A match is an ID switch when its hypothesis was remembered with another object (a track
//    jumping to another person), or, for a hypothesis without memory, when its object was
//    remembered with another hypothesis (a person taken over by another track); otherwise it is a
//    correct assignment. So ground truth = correct + switches + misses.
//  * MOTA = 1 − (switches + false positives + misses) / ground truth; MOTP = mean distance over all
//    matches, ID switches included.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace mwf::eval_tracking {

// A ground-truth object or a tracker hypothesis at one frame: identity and planar position (m).
struct MotObject {
  std::int64_t id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};

struct ClearMotConfig {
  double match_threshold_m = 0.75;  // T: a pair is a match only when strictly closer than T
};

struct ClearMotResult {
  std::size_t frames = 0;
  std::size_t ground_truth = 0;     // Σ g_t: annotated objects over all frames
  std::size_t hypotheses = 0;       // Σ hypotheses over all frames
  std::size_t matches = 0;          // Σ c_t: matched pairs, ID switches included
  std::size_t correct = 0;          // matches that are not ID switches (clear_mot.py "correct")
  std::size_t misses = 0;           // Σ m_t
  std::size_t false_positives = 0;  // Σ fp_t
  std::size_t id_switches = 0;      // Σ mme_t
  double distance_sum_m = 0.0;      // Σ d_t over matches
  // MOTA = 1 − (misses + false positives + ID switches) / ground truth (1 with no ground truth).
  double Mota() const;
  // MOTP = mean distance of matched pairs (m); 0 with no match.
  double Motp() const;
  // The counts and both metrics (6 decimals, bench/export/json_io.hpp) as a JSON object.
  nlohmann::ordered_json ToJson() const;
};

// What happened to one object or hypothesis in one frame.
enum class MotEventKind { kMatch, kSwitch, kMiss, kFalsePositive };
const char* ToString(MotEventKind kind);  // "match", "switch", "miss", "fp"

struct MotEvent {
  MotEventKind kind = MotEventKind::kMatch;
  bool has_truth = false, has_hypothesis = false;  // a miss has no hypothesis, a FP no truth
  MotObject truth, hypothesis;                     // valid per the flags
  double distance_m = 0.0;                         // between the pair (match and switch only)
};

// Frame-by-frame CLEAR-MOT with the rules above. For a sequence call AddFrame once per frame,
// frames without truth included.
class ClearMot {
 public:
  explicit ClearMot(const ClearMotConfig& config = {}) : config_(config) {}

  // Scores one frame and returns its events: matches and switches in object order, then misses,
  // then false positives in hypothesis order. Objects or hypotheses with non-finite positions are
  // ignored; ids must be unique within each list (a duplicate throws std::invalid_argument).
  std::vector<MotEvent> AddFrame(const std::vector<MotObject>& truth, const std::vector<MotObject>& hypotheses);
  const ClearMotResult& Result() const { return result_; }

 private:
  ClearMotConfig config_;
  ClearMotResult result_;
  std::map<std::int64_t, std::int64_t> hyp_to_truth_;  // remembered correspondences (clear_mot.py
  std::map<std::int64_t, std::int64_t> truth_to_hyp_;  // prev_matched_ids) and their inverse
};

}  // namespace mwf::eval_tracking
