// Runs graph SLAM on a CARMEN text log (e.g. one written by shared/tools/carmen_degrade.py) and
// writes the trajectory as `t x y theta` per scan (for shared/tools/ate.py) and optionally the map
// as a PGM. Usage: graph_carmen LOG OUT_TRAJ [--config graph.yaml] [--map map.pgm]
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "core/config/yaml_reader.hpp"
#include "core/slam/graph/graph_slam.hpp"
#include "core/slam/graph/testing/carmen_text.hpp"

namespace {

void WritePgm(const mwf::OccupancyGrid& map, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  out << "P5\n" << map.width << " " << map.height << "\n255\n";
  for (int iy = map.height - 1; iy >= 0; --iy) {
    for (int ix = 0; ix < map.width; ++ix) {
      const float p = map.at(ix, iy);
      const unsigned char v = p < 0 ? 205 : static_cast<unsigned char>(255.0f * (1.0f - p));
      out.put(static_cast<char>(v));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: graph_carmen LOG OUT_TRAJ [--config graph.yaml] [--map map.pgm]\n";
    return 2;
  }
  std::string config_path, map_path;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--config") config_path = argv[i + 1];
    else if (k == "--map") map_path = argv[i + 1];
    else {
      std::cerr << "graph_carmen: unknown option " << k << "\n";
      return 2;
    }
  }
  try {
    mwf::slam::graph::GraphSlamConfig config;
    if (!config_path.empty()) {
      const mwf::config::Document d = mwf::config::LoadFile(config_path);
      mwf::config::MapReader r(d.root, d.file);
      config = mwf::slam::graph::LoadGraphSlamConfig(r);
    }
    std::ifstream in(argv[1]);
    if (!in) throw std::runtime_error(std::string("cannot open ") + argv[1]);
    std::stringstream text;
    text << in.rdbuf();
    const auto scans = mwf::slam::graph::testing::ParseCarmenText(text.str(), 50.0);
    mwf::slam::graph::GraphSlam slam(config);
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& s : scans) slam.AddScan(s.scan, mwf::Odometry{s.scan.stamp_s, s.odom_pose, {}});
    slam.Finish();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ofstream out(argv[2]);
    out.precision(9);
    for (const auto& p : slam.Trajectory()) out << p.stamp_s << " " << p.pose.x << " " << p.pose.y << " " << p.pose.theta << "\n";
    std::cerr << "graph_carmen: " << scans.size() << " scans, " << wall << " s";
    for (const auto& [k, v] : slam.Stats().values) std::cerr << ", " << k << " " << v;
    std::cerr << "\n";
    if (!map_path.empty()) WritePgm(slam.Map(), map_path);
  } catch (const std::exception& e) {
    std::cerr << "graph_carmen: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
