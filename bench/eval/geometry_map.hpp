// The exact ground-truth map of a simulated world: the surfaces a 2-D laser can see (wall
// segments, solid outlines, post circles) rasterised as occupied cells.
#pragma once

#include "core/types/occupancy_grid.hpp"
#include "sim/scenario/geometry.hpp"

namespace mwf::eval {

// Largest ground-truth grid RasterizeGeometry makes (cells; 1.6 GB of floats).
inline constexpr double kMaxRasterCells = 4e8;

// Where RasterizeGeometry's grid lies and how many cells it has.
struct RasterExtent {
  double origin_x_m = 0.0, origin_y_m = 0.0;
  int width = 0, height = 0;
};
// The grid RasterizeGeometry(geometry, resolution_m, margin_m) would make, without making it: a
// cheap check before a long run. Throws std::invalid_argument for an empty geometry, a resolution
// that is not positive and finite, or a grid above kMaxRasterCells (naming the geometry's file,
// name, extent and resolution); never overflows, whatever the coordinates.
RasterExtent GeometryRasterExtent(const world::Geometry& geometry, double resolution_m = 0.02, double margin_m = 0.5);

// A grid of resolution_m covering the geometry plus margin_m, with its origin on a multiple of
// the resolution. Cells touched by a wall segment, a solid's outline or a post's circle are 1.0;
// cells inside a solid are unknown (never seen); all others are 0.0 (free). Throws
// std::invalid_argument as GeometryRasterExtent does.
OccupancyGrid RasterizeGeometry(const world::Geometry& geometry, double resolution_m = 0.02,
                                double margin_m = 0.5);

// The surfaces a laser in the free space around `seed_world` can ever see: free cells are flood-
// filled (4-connected) from the seed; occupied cells with no reached cell among their 8 neighbours
// (a wall behind a cabinet, the back of a solid against a wall) become unknown. The seed must be in
// a free cell (throws std::invalid_argument otherwise).
OccupancyGrid VisibleSurfaces(const OccupancyGrid& exact, const Eigen::Vector2d& seed_world);

}  // namespace mwf::eval
