// Reading leg_tracker's labelled training bags (Leigh et al. 2015) through hw/ (our bag reader).
#include "bench/train_legs/real_data.hpp"

#include <stdexcept>

#include "core/perception/leg_detector.hpp"
#include "hw/ros_msgs/bag_io.hpp"
#include "hw/ros_msgs/messages.hpp"
#include "hw/rosbag/bag_reader.hpp"

namespace mwf::perception {

std::vector<LabelledScan> ReadLabelledBag(const std::string& path, const std::string& scan_topic,
                                          const std::string& label_topic) {
  const rosbag::BagReader bag(path);
  for (const auto& t : {scan_topic, label_topic}) {
    if (!bag.FindConnection(t)) throw std::runtime_error(path + ": no topic '" + t + "'");
  }
  std::vector<LabelledScan> out;
  std::vector<Eigen::Vector2d> labels;
  bool have_labels = false;
  bag.ForEach(
      [&](const rosbag::BagMessage& m) {
        if (m.topic() == label_topic) {
          const ros_msgs::PoseArray pa = ros_msgs::DecodePoseArray(m.data);
          labels.clear();
          for (const auto& p : pa.poses) labels.emplace_back(p.position.x, p.position.y);
          have_labels = true;
        } else if (have_labels) {
          out.push_back({ros_msgs::DecodeLaserScan(m.data), labels});
        }
      },
      {scan_topic, label_topic});
  return out;
}

std::vector<LaserScan> ReadScanTopic(const std::string& path, const std::string& topic) {
  const rosbag::BagReader bag(path);
  return ros_msgs::ReadLaserScans(bag, topic);
}

RealSplit BuildRealSplit(const std::string& dir, const PerceptionConfig& config, int heldout_positive,
                         double holdout_neg_fraction) {
  RealSplit split;
  for (int k : {1, 2, 3, 4, 6, 7}) {
    const std::string path = dir + "/positive_" + std::to_string(k) + "_extracted.bag";
    std::vector<LabelledScan> scans = ReadLabelledBag(path);
    auto& dst = k == heldout_positive ? split.test : split.train;
    for (const auto& ls : scans) {
      for (auto& s : PositiveSamples(ls.scan, ls.legs, config)) dst.push_back(s);
    }
    if (k == heldout_positive) {
      split.heldout_bag = path;
      split.test_scans = std::move(scans);
    }
  }
  const std::string neg = dir + "/negative_2.bag";
  for (const char* topic : {"/left_scan", "/right_scan", "/rear_scan"}) {
    const std::vector<LaserScan> scans = ReadScanTopic(neg, topic);
    const auto first_test = static_cast<std::size_t>(static_cast<double>(scans.size()) * (1.0 - holdout_neg_fraction));
    for (std::size_t i = 0; i < scans.size(); ++i) {
      auto& dst = i >= first_test ? split.test : split.train;
      for (auto& s : ClusterSamples(scans[i], config)) dst.push_back(s);
    }
  }
  return split;
}

LabelRecall MeasureLabelRecall(const std::vector<LabelledScan>& scans, const PerceptionConfig& config,
                               const LegForest& forest, double radius_m) {
  const LegDetector detector(config, forest);
  LabelRecall r;
  for (const auto& ls : scans) {
    const std::vector<LegDetection> dets = detector.Detect(ls.scan);
    r.detections += static_cast<long>(dets.size());
    for (const auto& leg : ls.legs) {
      ++r.labels;
      for (const auto& d : dets) {
        if ((d.position - leg).norm() <= radius_m) {
          ++r.found;
          break;
        }
      }
    }
    for (const auto& d : dets) {
      bool matched = false;
      for (const auto& leg : ls.legs) matched = matched || (d.position - leg).norm() <= radius_m;
      r.unmatched += matched ? 0 : 1;
    }
  }
  return r;
}

}  // namespace mwf::perception
