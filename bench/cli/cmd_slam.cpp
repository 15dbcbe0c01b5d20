// `mwf slam LOG [--slam rbpf|graph] [--filter on|off] [--out DIR] [--config F] [--slam-config F]
// [--set S.K=V]... [--noise-seed N]`: offline SLAM on a CARMEN log (its laser lines' odometry poses) or
// a ROS bag (/scan + /odom, odometry interpolated at each scan stamp), through the one Runner
// (core/runner): with --filter on the scans first go through the leg detector, the people tracker
// and the people filter, as in `mwf run`. The laser's mounting pose is the one the recording states
// (--laser-pose overrides it). Writes DIR/map.pgm + map.yaml, DIR/trajectory.txt (`t x y theta` per
// scan, the format of shared/tools/ate.py), DIR/trajectory.tum, DIR/metrics.json and DIR/run.yaml (resolved parameters).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "bench/cli/command.hpp"
#include "bench/cli/module_params.hpp"
#include "bench/export/json_io.hpp"
#include "bench/export/map_io.hpp"
#include "bench/export/trajectory_io.hpp"
#include "bench/run/peak_memory.hpp"
#include "bench/run/timed_slam.hpp"
#include "core/config/yaml_override.hpp"
#include "core/config/yaml_reader.hpp"
#include "core/pipeline/pipeline.hpp"
#include "core/runner/pipeline_config.hpp"
#include "core/runner/recording.hpp"
#include "core/runner/runner.hpp"
#include "core/slam/factory/slam_factory.hpp"
#include "hw/recordings/bag_recording.hpp"
#include "hw/recordings/carmen_recording.hpp"

namespace mwf::cli {
namespace {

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

struct SlamArgs {
  std::string log, backend = "rbpf", out = "out/slam", scan_topic = "/scan", odom_topic = "/odom";
  double resolution = 0.0;
  std::vector<double> laser;
  std::uint64_t seed = 1;
  std::optional<std::uint64_t> noise_seed;
  std::string filter = "off";
  bool stationary = false;
  ParamArgs params;
};

bool IsBag(const std::string& path) { return path.size() > 4 && path.substr(path.size() - 4) == ".bag"; }

// The recording as the run sees it: the log's scans with their odometry (the identity for a
// scanner that stands still, seeded noise on top when asked).
runner::Recording LoadRecording(const SlamArgs& a, const std::optional<Pose2>& laser_pose) {
  runner::Recording rec;
  if (IsBag(a.log)) {
    recordings::BagRecordingOptions o;
    o.scan_topic = a.scan_topic;
    if (!a.stationary) o.odom_topic = a.odom_topic;
    o.laser_in_base = laser_pose;
    o.missing_odometry_hint = "; name it with --odom-topic, or pass --stationary for a scanner that does not move";
    rec = recordings::LoadBagRecording(a.log, o).recording;
  } else {
    rec = recordings::LoadCarmenRecording(a.log, laser_pose);
  }
  if (a.stationary) runner::MakeStationary(rec);
  if (a.noise_seed) runner::AddOdometryNoise(rec, *a.noise_seed, 0.05, 0.05);
  return rec;
}

// The module configs for this log: --config / --slam-config / --set over the defaults, the
// command line's seed, resolution and back end.
runner::ModuleConfigs Configs(const SlamArgs& a, const std::vector<config::Override>& overrides,
                              const runner::SourceInfo& sensor, const std::optional<Pose2>& laser_pose) {
  runner::ModuleConfigs m = LoadModuleConfigs(overrides, sensor, laser_pose);
  m.slam.backend = a.backend;
  m.slam.rbpf.seed = a.seed;
  if (a.resolution != 0.0) slam::SetMapResolution(m.slam, a.resolution);
  m.pipeline.track_people = a.filter == "on";
  m.pipeline.filter_enabled = true;
  return m;
}

// The back end of `m`, which checks its configuration; a message about a value the command line
// set says so.
std::unique_ptr<slam::Slam> MakeBackend(const SlamArgs& a, const std::vector<config::Override>& overrides,
                                        const runner::ModuleConfigs& m, const std::optional<Pose2>& laser_pose) {
  std::unique_ptr<slam::Slam> s;
  config::WithOverrideNames(overrides, "parameters", [&] {
    try {
      s = slam::MakeSlam(m.slam, m.pipeline.laser_in_base);
    } catch (const config::ConfigError& e) {
      std::string note;
      if (a.resolution != 0.0) note += "; --resolution sets map_resolution_m and submaps.resolution_m";
      if (laser_pose) note += "; --laser-pose sets laser_in_base";
      throw config::ConfigError(e.what() + note);
    }
  });
  return s;
}

// DIR/run.yaml: the log, the back end, the mount used (and where it came from) and every module's
// resolved parameters (usable as --config to rerun with exactly these values).
void WriteRunYaml(const SlamArgs& a, const runner::SourceInfo& info, const runner::ModuleConfigs& m) {
  YAML::Node y;
  y["log"] = std::filesystem::absolute(a.log).string();
  y["kind"] = info.kind;
  y["slam"] = a.backend;
  y["filter"] = a.filter == "on";
  if (a.noise_seed) y["noise_seed"] = *a.noise_seed;
  y["laser_in_base"] = runner::MountToYaml(m.pipeline.laser_in_base);
  y["laser_in_base_source"] = info.laser_in_base_source;
  if (!info.notes.empty()) y["read"] = info.notes;
  y["parameters"] = runner::ToYaml(m);
  const std::string path = a.out + "/run.yaml";
  std::ofstream f(path);
  f << "# mwf slam: resolved configuration (rerun: mwf slam LOG --config this file's parameters)\n" << y << "\n";
  if (!f) throw std::runtime_error(path + ": cannot write");
}

void RunSlam(const SlamArgs& a) {
  if (a.resolution != 0.0 && !(a.resolution > 0.0)) throw std::invalid_argument("--resolution must be > 0");
  slam::CheckSlamBackendName(a.backend);
  if (a.backend == "none") throw std::invalid_argument("mwf slam needs a SLAM back end: --slam rbpf or graph");
  std::optional<Pose2> laser_pose;
  if (a.laser.size() == 3) laser_pose = Pose2{a.laser[0], a.laser[1], a.laser[2]};
  const std::vector<config::Override> overrides = ParamOverrides(a.params, a.backend);
  if (a.filter != "on")
    for (const config::Override& o : overrides)
      if (o.keys.front() == "perception" || o.keys.front() == "tracker" || o.keys.front() == "filter")
        throw config::ConfigError(o.source + ": the people tracker and filter are off; add --filter on");
  // Every value checked before the log is read.
  MakeBackend(a, overrides, Configs(a, overrides, runner::SourceInfo{}, laser_pose), laser_pose);
  const runner::Recording rec = LoadRecording(a, laser_pose);
  const runner::ModuleConfigs m = Configs(a, overrides, rec.info, laser_pose);

  using Clock = std::chrono::steady_clock;
  auto clock_s = [] { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); };
  // The back end's own AddScan calls are timed (the tracker and filter apart).
  auto timed = std::make_unique<run::TimedSlam>(MakeBackend(a, overrides, m, laser_pose), clock_s);
  const run::TimedSlam& timing = *timed;
  pipeline::Pipeline pipe = m.pipeline.track_people
                                ? pipeline::Pipeline(m.pipeline, perception::LegDetector(m.pipeline.perception), std::move(timed))
                                : pipeline::Pipeline(m.pipeline, std::move(timed));
  runner::Runner runner(pipe);
  runner::RecordingSource source(rec);
  const auto t0 = Clock::now();
  runner.Run(source);
  slam::Slam* s = pipe.slam();
  s->Finish();
  if (m.pipeline.track_people && pipe.stats().skipped_no_odometry == rec.scans.size())
    throw std::runtime_error(a.log + ": every scan was skipped for want of odometry at its time; check --odom-topic");
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::filesystem::create_directories(a.out);
  const std::vector<slam::StampedPose> traj = s->Trajectory();
  if (traj.empty())
    throw std::runtime_error(a.log + ": no scan of its " + std::to_string(rec.scans.size()) +
                             " was usable (bad headers, no valid beam, or no odometry); nothing written");
  exporter::WritePoseText(traj, a.out + "/trajectory.txt");
  exporter::WriteTum(traj, a.out + "/trajectory.tum");
  exporter::SaveMap(s->Map(), a.out + "/map");
  const double mean_ms = 1e3 * wall_s / static_cast<double>(rec.scans.size());
  const double mean_proc_ms = timing.timing().MeanProcessedMs();
  WriteMetrics(a.out + "/metrics.json", a.log, a.backend, *s, rec.scans.size(), wall_s, mean_ms, mean_proc_ms,
               timing.timing().processed_updates, m.pipeline.track_people ? &pipe : nullptr);
  WriteRunYaml(a, rec.info, m);
  std::printf("laser mount: %s\n", rec.info.laser_in_base_source.c_str());
  if (!rec.info.notes.empty()) std::printf("read: %s\n", rec.info.notes.c_str());
  std::printf("%s: %zu scans (%s), %zu poses, wall %.2f s (%.2f ms/scan, %.2f ms per processed update) -> %s\n",
              s->Name().c_str(), rec.scans.size(), rec.info.kind.c_str(), traj.size(), wall_s, mean_ms, mean_proc_ms,
              a.out.c_str());
}

const Registrar kSlam("slam", [](CLI::App& app) {
  auto* c = app.add_subcommand("slam", "Run SLAM offline on a CARMEN log or a ROS bag (/scan + /odom)");
  auto args = std::make_shared<SlamArgs>();
  c->add_option("LOG", args->log, "CARMEN log (.log / .log.gz) or ROS bag (.bag)")->required()->check(CLI::ExistingFile);
  c->add_option("--slam", args->backend, "SLAM back end: rbpf or graph");
  c->add_option("--out", args->out, "output folder");
  AddParamOptions(c, args->params, true);
  c->add_option("--resolution", args->resolution, "map resolution in m (both back ends; over the config)");
  c->add_option("--laser-pose", args->laser,
                "laser pose on the base: X Y THETA_RAD (default: as the recording states it: a CARMEN log's laser "
                "pose, a bag's /tf)")
      ->expected(3);
  c->add_option("--seed", args->seed, "random seed of the rbpf back end");
  c->add_option("--noise-seed", args->noise_seed, "add seeded odometry noise (k_t 0.05, k_r 0.05) before SLAM");
  c->add_option("--scan-topic", args->scan_topic, "bag scan topic");
  c->add_option("--odom-topic", args->odom_topic, "bag odometry topic");
  c->add_option("--filter", args->filter, "people tracker + filter before SLAM: on | off")
      ->check(CLI::IsMember({"on", "off"}));
  c->add_flag("--stationary", args->stationary, "the scanner does not move: odometry is the identity pose");
  c->callback([args] { RunSlam(*args); });
});

}  // namespace
}  // namespace mwf::cli
