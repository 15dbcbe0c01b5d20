// `mwf track BAG --scan-topic T [--odom-topic O [--laser-pose X Y THETA]] [--model M] [--config YAML]
// [--out DIR]`: runs the leg detector and the person tracker (paper II-A) over a recorded bag and
// writes DIR/tracks.csv and DIR/tracks.png (scans and people trajectories).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>

#include "bench/cli/command.hpp"
#include "bench/cli/bag_cli.hpp"

namespace {

struct Args {
  mwf::eval_tracking::BagCliArgs in;
  std::string out = ".";
};

void Run(const Args& a) {
  const auto r = mwf::eval_tracking::RunOnBag(a.in.bag, mwf::eval_tracking::ResolveBagCliArgs(a.in));
  std::filesystem::create_directories(a.out);
  const std::string csv = a.out + "/tracks.csv", png = a.out + "/tracks.png";
  mwf::eval_tracking::WriteTracksCsv(r, csv);
  mwf::eval_tracking::RenderTracks(r, png);
  std::set<std::uint32_t> ids;
  std::size_t person_scans = 0;
  for (const auto& f : r.frames) {
    person_scans += f.people_in_odom.empty() ? 0 : 1;
    for (const auto& p : f.people_in_odom) ids.insert(p.id);
  }
  const auto& st = r.tracker_stats;
  std::printf("model: %s\n", r.model_path.c_str());
  std::printf("laser mount: %s\n", r.mount_source.c_str());
  std::printf("scans: %zu used, %zu bad (skipped), %llu skipped by the tracker (time), %llu resets\n",
              r.scans.size(), r.bad_scans, static_cast<unsigned long long>(st.scans_skipped_time),
              static_cast<unsigned long long>(st.resets));
  std::printf("people: %zu ids, present in %zu of %zu scans\n", ids.size(), person_scans, r.frames.size());
  std::printf("detector + tracker: %.3f ms per scan (wall clock)\n", r.mean_step_ms);
  std::printf("wrote %s and %s (frame: %s)\n", csv.c_str(), png.c_str(), r.tracking_frame.c_str());
}

const mwf::cli::Registrar kTrack("track", [](CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* c = app.add_subcommand("track", "Run the leg detector and people tracker on a ROS bag");
  mwf::eval_tracking::AddBagCliOptions(c, args->in);
  c->add_option("--out", args->out, "output folder (tracks.csv, tracks.png)");
  c->callback([args] { Run(*args); });
});

}  // namespace
