// Random-forest leg classifier (Leigh et al. 2015; Breiman 2001) on OpenCV's cv::ml::RTrees. The
// confidence of a cluster is the fraction of trees voting "leg". After training or loading, the trees
// are copied into a flat array so that prediction allocates nothing (and matches RTrees::getVotes).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/perception/cluster_features.hpp"

namespace mwf::perception {

struct ForestTrainOptions {
  int num_trees = 40;           // trees in the forest
  int max_depth = 10;           // maximum tree depth (keeps shipped models small)
  int min_sample_count = 10;    // a node with fewer samples is not split
  int active_var_count = 4;     // features tried at each split (leg_tracker: 2; sqrt(17) ≈ 4)
  std::uint64_t seed = 1;       // training is a pure function of (samples, labels, options)
};

class LegForest {
 public:
  LegForest() = default;

  // Trains on `features` with labels (true = leg). Needs at least one sample of each class; throws
  // std::invalid_argument otherwise.
  void Train(const std::vector<FeatureVector>& features, const std::vector<bool>& is_leg,
             const ForestTrainOptions& options);
  // Loads a model saved by Save (OpenCV FileStorage; ".gz" suffix = gzip). Throws std::runtime_error
  // naming `path` when the file is missing, unreadable, corrupt or not a 17-feature two-class forest.
  void Load(const std::string& path);
  // Saves the model; throws std::runtime_error naming `path` on failure or when untrained.
  void Save(const std::string& path) const;

  // Fraction of trees voting "leg", in [0, 1]. Requires a trained or loaded forest (else 0).
  double Confidence(const FeatureVector& features) const;
  bool trained() const { return !roots_.empty(); }
  int num_trees() const { return static_cast<int>(roots_.size()); }

 private:
  struct Node {
    int feature = -1;       // split feature; -1 at a leaf
    float threshold = 0.f;  // go left when value <= threshold (right when inversed)
    bool inversed = false;
    int left = -1, right = -1;
    bool leaf_is_leg = false;
  };
  void Flatten(const void* rtrees);  // copies cv::ml::RTrees trees into nodes_/roots_

  std::vector<Node> nodes_;
  std::vector<int> roots_;
  std::string serialized_;  // the OpenCV model text (for Save)
};

}  // namespace mwf::perception
