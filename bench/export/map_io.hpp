// Occupancy maps as files: ROS map_server format (map.pgm + map.yaml, trinary) and binary PGM.
// map_server semantics (wiki.ros.org/map_server): a pixel value v reads as occupancy
// p = (255 - v) / 255 (or v / 255 with negate: 1); p > occupied_thresh is occupied, p < free_thresh
// free, anything else unknown. The first image row is the top (largest y) of the map.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/types/occupancy_grid.hpp"
#include "core/types/pose2.hpp"

namespace mwf::exporter {

class ExportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An 8-bit greyscale image, top row first.
struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height
};

// Writes a binary (P5) 8-bit PGM; throws ExportError naming the path on failure.
void WritePgm(const GreyImage& image, const std::string& path);
// Reads a P5 (binary) or P2 (ASCII) PGM with maxval <= 255, comments allowed; throws ExportError
// naming the path, byte offset and what was expected on malformed or truncated input, and on bytes
// after the image (one whitespace byte after a P5 raster, any whitespace after a P2 one, allowed).
GreyImage ReadPgm(const std::string& path);

// The fields of a map_server yaml file.
struct MapMetadata {
  std::string image;  // as written in the yaml (relative paths are relative to the yaml's folder)
  double resolution_m = 0.02;
  Pose2 origin;  // pose of the lower-left pixel's corner
  int negate = 0;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  std::string mode = "trinary";  // trinary | scale | raw
};

// Trinary pixel of a cell: 0 when p >= occupied_thresh, 254 when 0 <= p <= free_thresh, else 205.
std::uint8_t TrinaryPixel(float p, double occupied_thresh = 0.65, double free_thresh = 0.196);

// Writes `<stem>.pgm` and `<stem>.yaml` for a grid (e.g. SaveMap(grid, "out/run/map") → map.pgm,
// map.yaml; the yaml names the image by its bare file name). Cells are thresholded to trinary
// pixels with the given thresholds, which the yaml also records. Throws ExportError on failure;
// requires origin.theta == 0 (throws otherwise).
void SaveMap(const OccupancyGrid& grid, const std::string& stem, double occupied_thresh = 0.65,
             double free_thresh = 0.196);
// Bounds LoadMap accepts (metres): a resolution from 0.1 mm to 1 km per cell, an origin within
// ±1e7 m on each axis (about the Earth's radius; map_server maps are local). Keeps every derived
// extent (origin + size × resolution) far from overflow in the evaluation and rendering code.
inline constexpr double kMinMapResolutionM = 1e-4;
inline constexpr double kMaxMapResolutionM = 1e3;
inline constexpr double kMaxMapOriginM = 1e7;

// Reads a map_server yaml (through core/config: unknown/duplicate keys and bad values, such as a
// resolution or origin outside the bounds above, are errors naming file:line and the key) and its image. Trinary/scale mode give cells 1.0 (occupied), 0.0 (free) or
// kUnknown; scale mode gives p itself for the in-between pixels; raw mode gives v/100 for
// v <= 100 and unknown above. origin yaw must be 0.
OccupancyGrid LoadMap(const std::string& yaml_path, MapMetadata* metadata = nullptr);

// Writes an OctoMap binary tree (.bt) of the grid: one layer of voxels (edge = the grid's
// resolution) at height z_m; occupied cells (p >= occupied_thresh) as occupied voxels, free cells
// (0 <= p <= free_thresh) as free voxels, unknown cells left out. Throws ExportError on failure.
void SaveOctomap(const OccupancyGrid& grid, const std::string& path, double occupied_thresh = 0.65,
                 double free_thresh = 0.196, double z_m = 0.0);

}  // namespace mwf::exporter
