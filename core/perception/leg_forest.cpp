// Random-forest leg classifier on cv::ml::RTrees (Leigh et al. 2015, leg_tracker's
// train_leg_detector; Breiman 2001). Own implementation.
#include "core/perception/leg_forest.hpp"

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include <fstream>
#include <numeric>
#include <stdexcept>

#include "core/types/rng.hpp"

namespace mwf::perception {
namespace {

std::string Serialize(const cv::ml::RTrees& model) {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << model.getDefaultName() << "{";
  model.write(fs);
  fs << "}";
  return fs.releaseAndGetString();
}

cv::Ptr<cv::ml::RTrees> Deserialize(const std::string& text) {
  cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  cv::Ptr<cv::ml::RTrees> model = cv::ml::RTrees::create();
  model->read(fs.getFirstTopLevelNode());
  return model;
}

}  // namespace

void LegForest::Train(const std::vector<FeatureVector>& features, const std::vector<bool>& is_leg,
                      const ForestTrainOptions& options) {
  if (features.size() != is_leg.size()) throw std::invalid_argument("LegForest::Train: features and labels differ in count");
  const auto legs = std::count(is_leg.begin(), is_leg.end(), true);
  if (legs == 0 || legs == static_cast<long>(is_leg.size()))
    throw std::invalid_argument("LegForest::Train: need at least one leg and one non-leg sample");
  if (options.num_trees < 1 || options.max_depth < 1 || options.min_sample_count < 1 || options.active_var_count < 1 ||
      options.active_var_count > kNumFeatures)
    throw std::invalid_argument("LegForest::Train: invalid forest options");

  // Seeded shuffle of the sample order: the seed changes the forest, the same seed reproduces it.
  std::vector<std::size_t> order(features.size());
  std::iota(order.begin(), order.end(), 0);
  Rng rng(options.seed, "leg_forest");
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.Next() % i]);

  cv::Mat data(static_cast<int>(features.size()), kNumFeatures, CV_32F);
  cv::Mat labels(static_cast<int>(features.size()), 1, CV_32S);
  for (std::size_t r = 0; r < order.size(); ++r) {
    const FeatureVector& f = features[order[r]];
    for (int k = 0; k < kNumFeatures; ++k) data.at<float>(static_cast<int>(r), k) = f[static_cast<std::size_t>(k)];
    labels.at<int>(static_cast<int>(r), 0) = is_leg[order[r]] ? 1 : 0;
  }

  cv::Ptr<cv::ml::RTrees> model = cv::ml::RTrees::create();
  model->setMaxDepth(options.max_depth);
  model->setMinSampleCount(options.min_sample_count);
  model->setRegressionAccuracy(0.f);
  model->setUseSurrogates(false);
  model->setMaxCategories(2);
  model->setCalculateVarImportance(false);
  model->setActiveVarCount(options.active_var_count);
  model->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, options.num_trees, 0.0));
  cv::theRNG().state = options.seed ? options.seed : 1;  // RTrees draws its bootstrap from its own RNG too
  cv::Ptr<cv::ml::TrainData> td = cv::ml::TrainData::create(data, cv::ml::ROW_SAMPLE, labels);
  if (!model->train(td)) throw std::runtime_error("LegForest::Train: OpenCV RTrees training failed");
  serialized_ = Serialize(*model);
  Flatten(model.get());
}

void LegForest::Load(const std::string& path) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw std::runtime_error("leg forest model '" + path + "': cannot open file (missing or unreadable)");
  }
  cv::Ptr<cv::ml::RTrees> model;
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) throw std::runtime_error("not an OpenCV FileStorage file");
    cv::FileNode root = fs.getFirstTopLevelNode();
    if (root.empty() || !root.isMap()) throw std::runtime_error("no model node");
    model = cv::ml::RTrees::create();
    model->read(root);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("leg forest model '" + path + "': corrupt or not an OpenCV RTrees model (" + e.msg + ")");
  } catch (const std::exception& e) {
    throw std::runtime_error("leg forest model '" + path + "': corrupt or not an OpenCV RTrees model (" + e.what() + ")");
  }
  if (!model->isTrained() || !model->isClassifier() || model->getRoots().empty())
    throw std::runtime_error("leg forest model '" + path + "': holds no trained classification forest");
  if (model->getVarCount() != kNumFeatures)
    throw std::runtime_error("leg forest model '" + path + "': expects " + std::to_string(model->getVarCount()) +
                             " features, the detector computes " + std::to_string(kNumFeatures));
  try {
    Flatten(model.get());
  } catch (const std::exception& e) {
    nodes_.clear();
    roots_.clear();
    throw std::runtime_error("leg forest model '" + path + "': " + e.what());
  }
  serialized_ = Serialize(*model);
}

void LegForest::Save(const std::string& path) const {
  if (!trained()) throw std::runtime_error("leg forest model '" + path + "': cannot save an untrained forest");
  try {
    cv::Ptr<cv::ml::RTrees> model = Deserialize(serialized_);
    model->save(path);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("leg forest model '" + path + "': cannot write (" + e.msg + ")");
  }
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw std::runtime_error("leg forest model '" + path + "': cannot write");
}

void LegForest::Flatten(const void* rtrees) {
  const auto& model = *static_cast<const cv::ml::RTrees*>(rtrees);
  const std::vector<cv::ml::DTrees::Node>& nodes = model.getNodes();
  const std::vector<cv::ml::DTrees::Split>& splits = model.getSplits();
  const std::vector<int>& roots = model.getRoots();
  nodes_.clear();
  roots_.clear();
  nodes_.reserve(nodes.size());
  const int n = static_cast<int>(nodes.size());
  for (const auto& src : nodes) {
    Node dst;
    if (src.split >= 0) {
      if (src.split >= static_cast<int>(splits.size()) || src.left < 0 || src.left >= n || src.right < 0 || src.right >= n)
        throw std::runtime_error("tree node refers to a missing split or child");
      const cv::ml::DTrees::Split& s = splits[static_cast<std::size_t>(src.split)];
      if (s.varIdx < 0 || s.varIdx >= kNumFeatures)
        throw std::runtime_error("tree split on an unknown feature");
      dst.feature = s.varIdx;
      dst.threshold = s.c;
      dst.inversed = s.inversed;
      dst.left = src.left;
      dst.right = src.right;
    } else {
      dst.leaf_is_leg = src.value > 0.5;
    }
    nodes_.push_back(dst);
  }
  for (int r : roots) {
    if (r < 0 || r >= n) throw std::runtime_error("tree root out of range");
    roots_.push_back(r);
  }
}

double LegForest::Confidence(const FeatureVector& features) const {
  if (roots_.empty()) return 0.0;
  int votes = 0;
  for (int root : roots_) {
    int i = root;
    for (int depth = 0; nodes_[static_cast<std::size_t>(i)].feature >= 0 && depth < 100000; ++depth) {
      const Node& nd = nodes_[static_cast<std::size_t>(i)];
      bool left = features[static_cast<std::size_t>(nd.feature)] <= nd.threshold;
      if (nd.inversed) left = !left;
      i = left ? nd.left : nd.right;
    }
    votes += nodes_[static_cast<std::size_t>(i)].leaf_is_leg ? 1 : 0;
  }
  return static_cast<double>(votes) / static_cast<double>(roots_.size());
}

}  // namespace mwf::perception
