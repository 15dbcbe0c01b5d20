// CLEAR-MOT metrics (Bernardin & Stiefelhagen 2008, "Evaluating multiple object tracking
// performance: the CLEAR MOT metrics"), with the 0.75 m match threshold of Leigh et al. 2015.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace mwf::eval_tracking {

// A ground-truth object or a tracker hypothesis at one frame: identity and planar position (m).
struct MotObject {
  std::int64_t id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};

struct ClearMotConfig {
  double match_threshold_m = 0.75;  // T: a pair farther apart is never a match
};

struct ClearMotResult {
  std::size_t frames = 0;
  std::size_t ground_truth = 0;     // Σ g_t: annotated objects over all frames
  std::size_t hypotheses = 0;       // Σ hypotheses over all frames
  std::size_t matches = 0;          // Σ c_t
  std::size_t misses = 0;           // Σ m_t
  std::size_t false_positives = 0;  // Σ fp_t
  std::size_t id_switches = 0;      // Σ mme_t
  double distance_sum_m = 0.0;      // Σ d_t over matches
  // MOTA = 1 − (misses + false positives + ID switches) / ground truth (1 with no ground truth).
  double Mota() const;
  // MOTP = mean distance of matched pairs (m); 0 with no match.
  double Motp() const;
  // The counts and both metrics as a JSON object.
  std::string ToJson() const;
};

// Frame-by-frame CLEAR-MOT: correspondences of the previous frame that are still within T are
// kept; the remaining objects and hypotheses are matched by Hungarian assignment on distance
// (most pairs within T, then least total distance); a match whose object was last matched to a
// different hypothesis is an ID switch. For sparse ground truth call AddFrame only at annotated
// frames: the correspondence memory spans the skipped frames.
class ClearMot {
 public:
  explicit ClearMot(const ClearMotConfig& config = {}) : config_(config) {}

  // Scores one frame. Objects or hypotheses with non-finite positions are ignored; ids must be
  // unique within each list (a duplicate throws std::invalid_argument).
  void AddFrame(const std::vector<MotObject>& truth, const std::vector<MotObject>& hypotheses);
  const ClearMotResult& Result() const { return result_; }

 private:
  ClearMotConfig config_;
  ClearMotResult result_;
  std::map<std::int64_t, std::int64_t> previous_;   // object → hypothesis matched at the last frame
  std::map<std::int64_t, std::int64_t> last_seen_;  // object → hypothesis it was last matched to
};

}  // namespace mwf::eval_tracking
