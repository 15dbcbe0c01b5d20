// `mwf slam LOG [--slam rbpf] [--filter on|off] [--out DIR] [--noise-seed N]`: offline SLAM on a
// CARMEN log (FLASER lines; their odometry pose feeds the back end) or a ROS bag (/scan + /odom,
// odometry interpolated at each scan stamp). With --filter on the scans first go through the leg
// detector, the people tracker and the people filter (core/pipeline, as `mwf run`). Writes
// DIR/map.pgm + map.yaml, DIR/trajectory.txt (`t x y theta` per scan, the format of
// shared/tools/ate.py), DIR/trajectory.tum and DIR/metrics.json.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "bench/cli/command.hpp"
#include "bench/cli/slam_backends.hpp"
#include "bench/export/json_io.hpp"
#include "bench/export/map_io.hpp"
#include "bench/export/trajectory_io.hpp"
#include "bench/run/peak_memory.hpp"
#include "bench/run/timed_slam.hpp"
#include "core/config/yaml_override.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/filter/people_filter.hpp"
#include "core/tracking/tracker_config.hpp"
#include "core/perception/perception_config.hpp"
#include "core/pipeline/pipeline.hpp"
#include "core/slam/rbpf/rbpf_config.hpp"
#include "core/slam/rbpf/rbpf_slam.hpp"
#include "core/types/odometry_interpolation.hpp"
#include "hw/carmen/carmen_log.hpp"
#include "hw/ros_msgs/bag_io.hpp"

namespace mwf::cli {
namespace {

std::map<std::string, SlamBackendFactory>& Backends() {
  static std::map<std::string, SlamBackendFactory> b;
  return b;
}

}  // namespace

SlamBackendRegistrar::SlamBackendRegistrar(std::string name, SlamBackendFactory factory) {
  Backends().emplace(std::move(name), std::move(factory));
}

std::vector<std::string> SlamBackendNames() {
  std::vector<std::string> n;
  for (const auto& [name, f] : Backends()) n.push_back(name);
  return n;
}

std::unique_ptr<slam::Slam> MakeSlamBackend(const std::string& name, const SlamBackendOptions& options) {
  const auto it = Backends().find(name);
  if (it == Backends().end()) {
    std::string known;
    for (const auto& n : SlamBackendNames()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown SLAM back end '" + name + "'; known: " + known);
  }
  return it->second(options);
}

config::Document BackendConfig(const SlamBackendOptions& o) {
  config::Document d = o.config_path.empty() ? config::Document{"(defaults)", YAML::Node(YAML::NodeType::Map)}
                                             : config::LoadFile(o.config_path);
  if (!d.root.IsMap() && !o.overrides.empty())
    throw config::ConfigError(d.file + ": expected a mapping of keys at the top, to apply --set to");
  for (const config::Override& ov : o.overrides) config::ApplyOverride(d.root, ov);
  return d;
}

namespace {

const SlamBackendRegistrar kRbpf("rbpf", [](const SlamBackendOptions& o) -> std::unique_ptr<slam::Slam> {
  slam::rbpf::RbpfConfig c;
  if (!o.config_path.empty() || !o.overrides.empty()) {
    const config::Document d = BackendConfig(o);
    config::WithOverrideNames(o.overrides, "", [&] {
      config::MapReader r(d.root, d.file);
      c = slam::rbpf::LoadRbpfConfig(r, c);
    });
  }
  if (o.resolution_m) c.grid.resolution_m = *o.resolution_m;
  if (o.laser_pose_on_base) c.laser_pose_on_base = *o.laser_pose_on_base;
  c.seed = o.seed;
  return std::make_unique<slam::rbpf::RbpfSlam>(c);
});

struct Input {
  std::vector<LaserScan> scans;
  std::vector<Odometry> odom;  // one per scan (pose NaN when missing)
  std::string kind;
};

Input LoadCarmen(const std::string& path) {
  const carmen::CarmenLog log = carmen::ReadCarmenLog(path);
  Input in;
  in.kind = "carmen";
  for (const carmen::LaserRecord& r : log.lasers) {
    in.scans.push_back(r.scan);
    in.odom.push_back(Odometry{r.scan.stamp_s, r.odom_pose, {}});
  }
  return in;
}

// A bag without the odometry topic is an error naming the topics it has, unless the scanner is
// stationary (then the odometry is not read).
Input LoadBag(const std::string& path, const std::string& scan_topic, const std::string& odom_topic, bool stationary) {
  const rosbag::BagReader bag(path);
  Input in;
  in.kind = "rosbag";
  in.scans = ros_msgs::ReadLaserScans(bag, scan_topic);
  if (stationary) return in;
  if (bag.FindConnection(odom_topic) == nullptr) {
    std::string topics;
    for (const std::string& t : bag.Topics()) topics += (topics.empty() ? "" : ", ") + t;
    throw std::runtime_error(path + ": no odometry topic '" + odom_topic + "' (the bag has: " + topics +
                             "); name it with --odom-topic, or pass --stationary for a scanner that does not move");
  }
  const std::vector<Odometry> odom = ros_msgs::ReadOdometry(bag, odom_topic);
  for (const LaserScan& s : in.scans) in.odom.push_back(InterpolateOdometry(odom, s.stamp_s));
  return in;
}

// A scanner that does not move: the identity pose as odometry at every scan.
void MakeStationary(Input& in) {
  in.odom.clear();
  for (const LaserScan& s : in.scans) in.odom.push_back(Odometry{s.stamp_s, Pose2{}, {}});
}

// Gaussian noise added to the odometry increments (k_t per metre, k_r per radian), seeded.
void AddOdometryNoise(Input& in, std::uint64_t seed, double k_t, double k_r) {
  Rng rng(seed, "odometry_noise");
  Pose2 prev_in, noisy;
  bool first = true;
  for (Odometry& o : in.odom) {
    if (!std::isfinite(o.pose.x)) continue;
    if (first) {
      prev_in = noisy = o.pose;
      first = false;
      continue;
    }
    Pose2 d = Between(prev_in, o.pose);
    const double len = std::hypot(d.x, d.y);
    d.x += rng.Normal(0.0, k_t * len);
    d.y += rng.Normal(0.0, k_t * len);
    d.theta += rng.Normal(0.0, k_r * std::abs(d.theta) + 0.02 * len);
    prev_in = o.pose;
    noisy = noisy * d;
    o.pose = noisy;
  }
}

void WriteMetrics(const std::string& path, const std::string& log, const std::string& backend, const slam::Slam& s,
                  std::size_t scans, double wall_s, double mean_update_ms, double mean_processed_ms,
                  std::size_t processed, const pipeline::Pipeline* pipe) {
  using exporter::NumberG;  // doubles with the 6 significant digits std::ostream printed
  exporter::Json m;
  m["log"] = log;
  m["slam"] = backend;
  m["input_scans"] = scans;
  m["wall_s"] = NumberG(wall_s);
  m["mean_add_scan_ms"] = NumberG(mean_update_ms);
  m["mean_processed_update_ms"] = NumberG(mean_processed_ms);
  m["timed_processed_updates"] = processed;
  m["peak_resident_mb"] = NumberG(run::PeakResidentMb());
  m["filter_enabled"] = pipe != nullptr;
  if (pipe) {
    const pipeline::PipelineStats& ps = pipe->stats();
    m["pipeline"] = {{"scans", ps.scans},
                     {"skipped_inconsistent", ps.skipped_inconsistent},
                     {"skipped_no_odometry", ps.skipped_no_odometry},
                     {"skipped_time", ps.skipped_time},
                     {"beams_removed", ps.beams_removed},
                     {"people_started", pipe->tracker().Stats().people_started}};
  }
  // The back end's counters at the top level (a name equal to a key above would replace its value).
  for (const auto& [k, v] : s.Stats().values) m[k] = NumberG(v);
  exporter::WriteJsonFile(path, m);
}

// The tracker and filter configuration from the `--set perception|tracker|filter.KEY=VALUE`
// overrides (defaults otherwise; perception.model_path "" = the shipped model for the scanner).
pipeline::PipelineConfig PipelineConfigOf(const std::vector<config::Override>& overrides) {
  YAML::Node root(YAML::NodeType::Map);
  for (const config::Override& o : overrides) config::ApplyOverride(root, o);
  pipeline::PipelineConfig pc;
  config::WithOverrideNames(overrides, "", [&] {
    config::MapReader r(root, "--set");
    config::MapReader perception = r.Child("perception");
    pc.perception = perception::LoadPerceptionConfig(perception);
    config::MapReader tracker = r.Child("tracker");
    pc.tracker = tracking::LoadTrackerConfig(tracker);
    config::MapReader filt = r.Child("filter");
    pc.filter = filter::LoadFilterConfig(filt);
    r.Finish();
  });
  pc.filter_enabled = true;
  return pc;
}

// `pipeline`: the tracker and filter before the back end (--filter on), or none.
void RunSlam(const std::string& log, const std::string& backend, const std::string& out_dir,
             const SlamBackendOptions& options, std::optional<std::uint64_t> noise_seed, const std::string& scan_topic,
             const std::string& odom_topic, std::optional<pipeline::PipelineConfig> pipeline, bool stationary) {
  const bool filter = pipeline.has_value();
  const bool is_bag = log.size() > 4 && log.substr(log.size() - 4) == ".bag";
  Input in = is_bag ? LoadBag(log, scan_topic, odom_topic, stationary) : LoadCarmen(log);
  if (in.scans.empty()) throw std::runtime_error(log + ": no laser scans");
  if (stationary) MakeStationary(in);
  if (noise_seed) AddOdometryNoise(in, *noise_seed, 0.05, 0.05);
  using Clock = std::chrono::steady_clock;
  auto clock_s = [] { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); };
  // The back end's own AddScan calls are timed (the tracker and filter apart).
  auto timed = std::make_unique<run::TimedSlam>(MakeSlamBackend(backend, options), clock_s);
  const run::TimedSlam& timing = *timed;
  std::unique_ptr<slam::Slam> backend_slam = std::move(timed);
  // With the filter, the pipeline owns the back end and feeds it the filtered scans.
  std::unique_ptr<pipeline::Pipeline> pipe;
  if (filter) {
    pipeline::PipelineConfig pc = *pipeline;
    pc.laser_in_base = options.laser_pose_on_base.value_or(Pose2{});
    if (pc.perception.model_path.empty())
      pc.perception.model_path = perception::DefaultModelPath(in.scans.front().angle_increment);
    pipe = std::make_unique<pipeline::Pipeline>(pc, perception::LegDetector(pc.perception), std::move(backend_slam));
  }
  slam::Slam* s = pipe ? pipe->slam() : backend_slam.get();
  const auto t0 = Clock::now();
  for (std::size_t i = 0; i < in.scans.size(); ++i) {
    if (pipe) {
      if (std::isfinite(in.odom[i].pose.x)) pipe->AddOdometry(in.odom[i]);
      pipe->AddScan(in.scans[i]);
    } else {
      s->AddScan(in.scans[i], in.odom[i]);
    }
  }
  s->Finish();
  if (pipe && pipe->stats().skipped_no_odometry == in.scans.size())
    throw std::runtime_error(log + ": every scan was skipped for want of odometry at its time; check --odom-topic");
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::filesystem::create_directories(out_dir);
  const std::vector<slam::StampedPose> traj = s->Trajectory();
  if (traj.empty())
    throw std::runtime_error(log + ": no scan of its " + std::to_string(in.scans.size()) +
                             " was usable (bad headers, no valid beam, or no odometry); nothing written");
  exporter::WritePoseText(traj, out_dir + "/trajectory.txt");
  exporter::WriteTum(traj, out_dir + "/trajectory.tum");
  exporter::SaveMap(s->Map(), out_dir + "/map");
  const double mean_ms = 1e3 * wall_s / static_cast<double>(in.scans.size());
  const double mean_proc_ms = timing.timing().MeanProcessedMs();
  WriteMetrics(out_dir + "/metrics.json", log, backend, *s, in.scans.size(), wall_s, mean_ms, mean_proc_ms,
               timing.timing().processed_updates, pipe.get());
  std::printf("%s: %zu scans (%s), %zu poses, wall %.2f s (%.2f ms/scan, %.2f ms per processed update) -> %s\n",
              s->Name().c_str(), in.scans.size(), in.kind.c_str(), traj.size(), wall_s, mean_ms, mean_proc_ms,
              out_dir.c_str());
}

const Registrar kSlam("slam", [](CLI::App& app) {
  auto* c = app.add_subcommand("slam", "Run SLAM offline on a CARMEN log or a ROS bag (/scan + /odom)");
  struct Args {
    std::string log, backend = "rbpf", out = "out/slam", config, scan_topic = "/scan", odom_topic = "/odom";
    double resolution = 0.0;
    std::vector<double> laser;
    std::uint64_t seed = 1;
    std::optional<std::uint64_t> noise_seed;
    std::string filter = "off";
    bool stationary = false;
    std::vector<std::string> set;
  };
  auto args = std::make_shared<Args>();
  c->add_option("LOG", args->log, "CARMEN log (.log / .log.gz) or ROS bag (.bag)")->required()->check(CLI::ExistingFile);
  c->add_option("--slam", args->backend, "SLAM back end (rbpf, graph when built)");
  c->add_option("--out", args->out, "output folder");
  c->add_option("--config", args->config, "back-end YAML config (rbpf: RbpfConfig keys)");
  c->add_option("--resolution", args->resolution, "map resolution in m (overrides the config)");
  c->add_option("--laser-pose", args->laser, "laser pose on the base: x y theta")->expected(3);
  c->add_option("--seed", args->seed, "filter random seed");
  c->add_option("--noise-seed", args->noise_seed, "add seeded odometry noise (k_t 0.05, k_r 0.05) before SLAM");
  c->add_option("--scan-topic", args->scan_topic, "bag scan topic");
  c->add_option("--odom-topic", args->odom_topic, "bag odometry topic");
  c->add_option("--filter", args->filter, "people tracker + filter before SLAM: on | off")
      ->check(CLI::IsMember({"on", "off"}));
  c->add_flag("--stationary", args->stationary, "the scanner does not move: odometry is the identity pose");
  c->add_option("--set", args->set,
                "override a parameter, SECTION.KEY=VALUE (repeatable): SECTION is the back end (rbpf.particles=50, "
                "over --config) or, with --filter on, perception, tracker or filter (filter.zeta_m=0.3)")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  c->callback([args] {
    SlamBackendOptions o;
    o.config_path = args->config;
    if (args->resolution != 0.0) {
      if (!(args->resolution > 0.0)) throw std::invalid_argument("--resolution must be > 0");
      o.resolution_m = args->resolution;
    }
    if (args->laser.size() == 3) o.laser_pose_on_base = Pose2{args->laser[0], args->laser[1], args->laser[2]};
    o.seed = args->seed;
    // --set: the back end's section goes to its config, the others to the tracker and filter.
    std::vector<config::Override> pipeline_overrides;
    for (const std::string& arg : args->set) {
      config::Override ov = config::ParseOverride(arg);
      const std::string section = ov.keys.front();
      if (section == args->backend && ov.keys.size() > 1) {
        ov.keys.erase(ov.keys.begin());
        o.overrides.push_back(std::move(ov));
      } else if (section == "perception" || section == "tracker" || section == "filter") {
        if (args->filter != "on")
          throw config::ConfigError("--set " + arg + ": the people tracker and filter are off; add --filter on");
        pipeline_overrides.push_back(std::move(ov));
      } else if (ov.keys.size() == 1) {
        throw config::ConfigError("--set " + arg + ": expected SECTION.KEY=VALUE, e.g. " + args->backend +
                                  ".particles=50 or filter.zeta_m=0.3");
      } else {
        throw config::ConfigError("--set " + arg + ": unknown section '" + section + "'; expected " + args->backend +
                                  ".KEY (the back end), perception, tracker or filter");
      }
    }
    std::optional<pipeline::PipelineConfig> pipeline;
    if (args->filter == "on") pipeline = PipelineConfigOf(pipeline_overrides);
    MakeSlamBackend(args->backend, o);  // validates the back end's configuration before the log is read
    RunSlam(args->log, args->backend, args->out, o, args->noise_seed, args->scan_topic, args->odom_topic, pipeline,
            args->stationary);
  });
});

}  // namespace
}  // namespace mwf::cli
