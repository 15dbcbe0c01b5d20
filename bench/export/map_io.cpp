// map_server map files (map.pgm + map.yaml): trinary export and loading (wiki.ros.org/map_server).
#include "bench/export/map_io.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/config/yaml_reader.hpp"

namespace mwf::exporter {

std::uint8_t TrinaryPixel(float p, double occupied_thresh, double free_thresh) {
  // Compared in float, the cells' type, so that a cell set to 0.65f counts as 0.65.
  if (p >= static_cast<float>(occupied_thresh)) return 0;
  if (p >= 0.0f && p <= static_cast<float>(free_thresh)) return 254;
  return 205;
}

void SaveMap(const OccupancyGrid& grid, const std::string& stem, double occupied_thresh, double free_thresh) {
  if (grid.width <= 0 || grid.height <= 0 || grid.cells.size() != static_cast<std::size_t>(grid.width) * grid.height)
    throw ExportError(stem + ".yaml: grid " + std::to_string(grid.width) + "x" + std::to_string(grid.height) +
                      " with " + std::to_string(grid.cells.size()) + " cells cannot be saved");
  if (grid.origin.theta != 0.0) throw ExportError(stem + ".yaml: grid origin must have theta 0");
  if (!(grid.resolution_m > 0.0)) throw ExportError(stem + ".yaml: resolution must be > 0");
  GreyImage img;
  img.width = grid.width;
  img.height = grid.height;
  img.pixels.resize(grid.cells.size());
  for (int iy = 0; iy < grid.height; ++iy)  // image row 0 = top = highest iy
    for (int ix = 0; ix < grid.width; ++ix)
      img.pixels[static_cast<std::size_t>(grid.height - 1 - iy) * grid.width + ix] =
          TrinaryPixel(grid.at(ix, iy), occupied_thresh, free_thresh);
  const std::string pgm_path = stem + ".pgm", yaml_path = stem + ".yaml";
  WritePgm(img, pgm_path);
  std::FILE* f = std::fopen(yaml_path.c_str(), "w");
  if (!f) throw ExportError(yaml_path + ": cannot open for writing: " + std::strerror(errno));
  std::fprintf(f,
               "image: %s\nresolution: %.9g\norigin: [%.9g, %.9g, 0.0]\nnegate: 0\noccupied_thresh: %.9g\n"
               "free_thresh: %.9g\n",
               std::filesystem::path(pgm_path).filename().string().c_str(), grid.resolution_m, grid.origin.x,
               grid.origin.y, occupied_thresh, free_thresh);
  if (std::fclose(f) != 0) throw ExportError(yaml_path + ": write failed");
}

OccupancyGrid LoadMap(const std::string& yaml_path, MapMetadata* metadata) {
  const config::Document doc = config::LoadFile(yaml_path);
  if (!doc.root.IsMap()) throw ExportError(yaml_path + ": expected a map_server yaml mapping");
  config::MapReader r(doc.root, doc.file);
  MapMetadata m;
  m.image = r.Required<std::string>("image");
  m.resolution_m = r.Required<double>("resolution");
  r.Expect(m.resolution_m >= kMinMapResolutionM && m.resolution_m <= kMaxMapResolutionM, "resolution",
           "a resolution from 1e-4 to 1e3 metres per cell");
  const auto origin = r.Required<std::vector<double>>("origin");
  r.Expect(origin.size() == 3, "origin", "[x, y, yaw]");
  r.Expect(std::abs(origin[0]) <= kMaxMapOriginM && std::abs(origin[1]) <= kMaxMapOriginM, "origin",
           "x and y within [-1e7, 1e7] metres");
  r.Expect(origin[2] == 0.0, "origin", "yaw 0 (rotated maps are not supported)");
  m.origin = Pose2{origin[0], origin[1], 0.0};
  m.negate = r.Required<int>("negate");
  r.Expect(m.negate == 0 || m.negate == 1, "negate", "0 or 1");
  m.occupied_thresh = r.Required<double>("occupied_thresh");
  m.free_thresh = r.Required<double>("free_thresh");
  r.Expect(m.free_thresh >= 0.0 && m.free_thresh < m.occupied_thresh && m.occupied_thresh <= 1.0, "free_thresh",
           "0 <= free_thresh < occupied_thresh <= 1");
  r.Optional("mode", m.mode);
  r.Expect(m.mode == "trinary" || m.mode == "scale" || m.mode == "raw", "mode", "trinary, scale or raw");
  r.Finish();

  std::filesystem::path image_path(m.image);
  if (image_path.is_relative()) image_path = std::filesystem::path(yaml_path).parent_path() / image_path;
  const GreyImage img = ReadPgm(image_path.string());
  OccupancyGrid grid(m.resolution_m, m.origin, img.width, img.height);
  for (int row = 0; row < img.height; ++row) {
    for (int ix = 0; ix < img.width; ++ix) {
      const int v = img.pixels[static_cast<std::size_t>(row) * img.width + ix];
      float& cell = grid.at(ix, img.height - 1 - row);
      if (m.mode == "raw") {
        cell = v <= 100 ? static_cast<float>(v / 100.0) : OccupancyGrid::kUnknown;
        continue;
      }
      const double occ = m.negate ? v / 255.0 : (255 - v) / 255.0;
      if (occ > m.occupied_thresh) cell = 1.0f;
      else if (occ < m.free_thresh) cell = 0.0f;
      else if (m.mode == "scale") cell = static_cast<float>(0.99 * (occ - m.free_thresh) / (m.occupied_thresh - m.free_thresh));
      else cell = OccupancyGrid::kUnknown;
    }
  }
  if (metadata) *metadata = m;
  return grid;
}

}  // namespace mwf::exporter
