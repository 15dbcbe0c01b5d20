// OctoMap (.bt) export of a 2-D grid: one layer of voxels (Hornung et al. 2013, "OctoMap").
#include <octomap/OcTree.h>

#include "bench/export/map_io.hpp"

namespace mwf::exporter {

void SaveOctomap(const OccupancyGrid& grid, const std::string& path, double occupied_thresh, double free_thresh,
                 double z_m) {
  if (!(grid.resolution_m > 0.0) || grid.cells.size() != static_cast<std::size_t>(grid.width) * grid.height)
    throw ExportError(path + ": grid is empty or inconsistent; nothing to export");
  octomap::OcTree tree(grid.resolution_m);
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      const float p = grid.at(ix, iy);
      const bool occupied = p >= static_cast<float>(occupied_thresh);
      if (!occupied && !(p >= 0.0f && p <= static_cast<float>(free_thresh))) continue;
      const Eigen::Vector2d c = grid.CellCenter(ix, iy);
      tree.updateNode(octomap::point3d(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(z_m)),
                      occupied, true);
    }
  }
  tree.updateInnerOccupancy();
  if (!tree.writeBinary(path)) throw ExportError(path + ": OctoMap writeBinary failed (cannot write the file?)");
}

}  // namespace mwf::exporter
