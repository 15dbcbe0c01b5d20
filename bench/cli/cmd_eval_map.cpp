// `mwf eval-map GT.yaml EST.yaml`: ADNN of an estimated map against a ground truth (both ROS
// map_server yaml files), both directions, optionally as JSON and as an overlay picture.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "bench/cli/command.hpp"
#include "bench/eval/adnn.hpp"
#include "bench/export/json_io.hpp"
#include "bench/export/map_io.hpp"
#include "bench/render/overlay.hpp"

namespace {

struct EvalMapOptions {
  std::string gt_yaml, est_yaml, json_path, overlay_path;
  bool no_register = false;
  double occupied_thresh = 0.65;
};

void RunEvalMap(const EvalMapOptions& o) {
  const mwf::OccupancyGrid gt = mwf::exporter::LoadMap(o.gt_yaml);
  const mwf::OccupancyGrid est = mwf::exporter::LoadMap(o.est_yaml);
  mwf::eval::AdnnConfig cfg;
  cfg.occupied_thresh = o.occupied_thresh;
  cfg.register_maps = !o.no_register;
  mwf::eval::AdnnResult r;
  try {
    r = mwf::eval::ComputeAdnn(gt, est, cfg);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(o.gt_yaml + " vs " + o.est_yaml + ": " + e.what());
  }
  std::printf("ADNN gt->est: %.2f cm over %zu ground-truth points\n", 100.0 * r.gt_to_est_m, r.gt_points);
  std::printf("ADNN est->gt: %.2f cm over %zu estimated points\n", 100.0 * r.est_to_gt_m, r.est_points);
  std::printf("registration est->gt: x %.4f m, y %.4f m, theta %.3f deg; ICP residual %.2f cm after %d iterations\n",
              r.est_to_gt.x, r.est_to_gt.y, r.est_to_gt.theta * 180.0 / M_PI, 100.0 * r.icp_residual_m,
              r.icp_iterations);
  if (!o.json_path.empty()) mwf::exporter::WriteJsonFile(o.json_path, mwf::eval::AdnnToJson(r));
  if (!o.overlay_path.empty()) {
    mwf::render::OverlayOptions ov;
    ov.occupied_thresh = o.occupied_thresh;
    ov.est_to_gt = r.est_to_gt;
    ov.pixels_per_m = 1.0 / gt.resolution_m;
    mwf::render::WritePng(mwf::render::RenderOverlay(gt, est, {}, ov), o.overlay_path);
  }
}

const mwf::cli::Registrar kEvalMap("eval-map", [](CLI::App& app) {
  auto opts = std::make_shared<EvalMapOptions>();
  auto* c = app.add_subcommand("eval-map", "ADNN of an estimated map against a ground-truth map (map_server yaml files)");
  c->add_option("GT", opts->gt_yaml, "ground-truth map yaml")->required();
  c->add_option("EST", opts->est_yaml, "estimated map yaml")->required();
  c->add_option("--json", opts->json_path, "also write the result as JSON to this file");
  c->add_option("--overlay", opts->overlay_path, "also write a PNG: ground truth red, registered estimate blue");
  c->add_flag("--no-register", opts->no_register, "compare in the maps' own frames (no PCA / ICP)");
  c->add_option("--occupied-thresh", opts->occupied_thresh, "cells with p >= this are occupied points")
      ->check(CLI::Range(0.0, 1.0));
  c->callback([opts] { RunEvalMap(*opts); });
});

}  // namespace
