// The one run loop (paper Fig. 2): a Source's scans and odometry drive the core pipeline (detector →
// tracker → people filter → SLAM) and, when the source takes commands and a follower is configured,
// the person follower in closed loop; every step goes to the sinks. `mwf run` (the simulator),
// `mwf slam`, `mwf track` and `mwf eval-tracking` (recordings) all run through it.
#pragma once

#include <optional>
#include <vector>

#include "core/follow/follower.hpp"
#include "core/pipeline/pipeline.hpp"
#include "core/runner/sink.hpp"
#include "core/runner/source.hpp"

namespace mwf::runner {

class Runner : private EventHandler {
 public:
  // `pipeline` must outlive the runner. With `follow`, the follower commands the source's robot at
  // the odometry rate (Run throws std::invalid_argument when the source takes no commands).
  explicit Runner(pipeline::Pipeline& pipeline, std::optional<follow::FollowerConfig> follow = std::nullopt);

  // Sinks are called in the order added; they must outlive Run.
  void AddSink(Sink* sink) { sinks_.push_back(sink); }
  // Runs the source to its end. SLAM's final optimisation is the caller's (pipeline.slam()->Finish()).
  void Run(Source& source);

  const follow::Follower* follower() const { return follower_ ? &*follower_ : nullptr; }

 private:
  void OnOdometry(const Odometry& odom) override;
  void OnScan(const LaserScan& scan, const Odometry* odom_at_scan) override;
  // The follower at the odometry rate: it keeps commanding (stop) when scans go stale.
  void Control(const Odometry& odom);

  pipeline::Pipeline& pipe_;
  std::optional<follow::Follower> follower_;
  std::vector<Sink*> sinks_;
  Source* source_ = nullptr;
  pipeline::ScanResult last_result_;
  std::optional<LaserScan> last_scan_;
};

}  // namespace mwf::runner
