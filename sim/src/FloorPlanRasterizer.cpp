#include "sim/FloorPlanRasterizer.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <vector>

namespace slamsim::sim {
namespace {

constexpr double kMaxCells = 4.0e8;  // 400 MB of cells

struct SliceGeom {
  int type;
  Eigen::Vector3d center;
  Eigen::Matrix3d rotation;  // geom frame -> world
  Eigen::Vector3d size;
  double min_x, max_x, min_y, max_y;  // bounding box of the geom in the plane
};

// Half extents of the geom's box hull in its own frame.
Eigen::Vector3d localHalfExtents(const SliceGeom& g) {
  switch (g.type) {
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID:
      return g.size;
    case mjGEOM_SPHERE:
      return Eigen::Vector3d::Constant(g.size.x());
    case mjGEOM_CYLINDER:
      return {g.size.x(), g.size.x(), g.size.y()};
    case mjGEOM_CAPSULE:
      return {g.size.x(), g.size.x(), g.size.y() + g.size.x()};
    default:
      return Eigen::Vector3d::Zero();
  }
}

bool inside(const SliceGeom& g, const Eigen::Vector3d& world_point) {
  const Eigen::Vector3d p = g.rotation.transpose() * (world_point - g.center);
  switch (g.type) {
    case mjGEOM_BOX:
      return std::abs(p.x()) <= g.size.x() && std::abs(p.y()) <= g.size.y() &&
             std::abs(p.z()) <= g.size.z();
    case mjGEOM_SPHERE:
      return p.norm() <= g.size.x();
    case mjGEOM_CYLINDER:
      return std::hypot(p.x(), p.y()) <= g.size.x() && std::abs(p.z()) <= g.size.y();
    case mjGEOM_CAPSULE: {
      const double z = std::clamp(p.z(), -g.size.y(), g.size.y());
      return Eigen::Vector3d(p.x(), p.y(), p.z() - z).norm() <= g.size.x();
    }
    case mjGEOM_ELLIPSOID:
      return p.cwiseQuotient(g.size).squaredNorm() <= 1.0;
    default:
      return false;
  }
}

[[noreturn]] void rejectGeom(const mjModel* m, int i, const char* why) {
  const char* name = mj_id2name(m, mjOBJ_GEOM, i);
  throw SimError(std::string("floor plan: geom ") + (name ? name : std::to_string(i)) + why);
}

// Geom i as the slice sees it, or nothing when it is left out or does not cross the slice.
std::optional<SliceGeom> sliceGeom(const mjModel* m, const mjData* d, int i, double height) {
  const int type = m->geom_type[i];
  if (type == mjGEOM_PLANE || m->geom_rgba[4 * i + 3] == 0.0f) return std::nullopt;
  if (type == mjGEOM_MESH || type == mjGEOM_HFIELD) {
    rejectGeom(m, i, " is a mesh or height field; only primitive geoms are supported");
  }
  SliceGeom g;
  g.type = type;
  g.center = Eigen::Vector3d(d->geom_xpos[3 * i], d->geom_xpos[3 * i + 1], d->geom_xpos[3 * i + 2]);
  g.rotation = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * i);
  g.size = Eigen::Vector3d(m->geom_size[3 * i], m->geom_size[3 * i + 1], m->geom_size[3 * i + 2]);
  const Eigen::Vector3d extent = g.rotation.cwiseAbs() * localHalfExtents(g);
  if (!g.center.allFinite() || !extent.allFinite()) {
    rejectGeom(m, i, " has a position or size that is not a finite number");
  }
  if (std::abs(g.center.z() - height) > extent.z()) return std::nullopt;
  g.min_x = g.center.x() - extent.x();
  g.max_x = g.center.x() + extent.x();
  g.min_y = g.center.y() - extent.y();
  g.max_y = g.center.y() + extent.y();
  return g;
}

struct Slice {
  std::vector<SliceGeom> geoms;
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
};

Slice sliceWorld(const mjModel* m, const mjData* d, double height) {
  Slice slice;
  for (int i = 0; i < m->ngeom; ++i) {
    const std::optional<SliceGeom> g = sliceGeom(m, d, i, height);
    if (!g) continue;
    slice.geoms.push_back(*g);
    slice.min_x = std::min(slice.min_x, g->min_x);
    slice.max_x = std::max(slice.max_x, g->max_x);
    slice.min_y = std::min(slice.min_y, g->min_y);
    slice.max_y = std::max(slice.max_y, g->max_y);
  }
  if (slice.geoms.empty()) throw SimError("floor plan: no geometry crosses the slice height");
  return slice;
}

struct Grid {
  double origin_x, origin_y;
  double res;
  int width, height;
};

Grid gridAround(const Slice& s, const FloorPlanSettings& settings) {
  const double res = settings.resolution;
  // Origin on the resolution grid (with a guard against 50.99999 becoming 50), so regenerating
  // after small edits keeps cells aligned.
  const double origin_x = std::floor((s.min_x - settings.margin) / res + 1e-9) * res;
  const double origin_y = std::floor((s.min_y - settings.margin) / res + 1e-9) * res;
  const double columns = std::ceil((s.max_x + settings.margin - origin_x) / res - 1e-9);
  const double rows = std::ceil((s.max_y + settings.margin - origin_y) / res - 1e-9);
  // A geom of absurd size (or a resolution far too fine) would ask for more cells than memory
  // holds; say so instead of failing the allocation or overflowing the cell count.
  if (!(columns * rows <= kMaxCells)) {
    char text[160];
    std::snprintf(text, sizeof(text),
                  "floor plan: the geometry spans %g x %g m, more than %g cells of %g m",
                  s.max_x - s.min_x, s.max_y - s.min_y, kMaxCells, res);
    throw SimError(text);
  }
  return {origin_x, origin_y, res, static_cast<int>(columns), static_cast<int>(rows)};
}

// Occupied when at least half of the cell's area (sampled on a 5 x 5 sub-grid) lies inside:
// the raster boundary is then unbiased for round and rotated obstacles.
bool mostlyInside(const SliceGeom& g, const Grid& grid, int col, int row, double height) {
  const double res = grid.res;
  int inside_count = 0;
  for (int a = 0; a < 5; ++a) {
    for (int b = 0; b < 5; ++b) {
      inside_count +=
          inside(g, Eigen::Vector3d(grid.origin_x + (col + (a + 0.5) / 5) * res,
                                    grid.origin_y + (row + (b + 0.5) / 5) * res, height));
    }
  }
  return inside_count >= 13;
}

void markGeom(const SliceGeom& g, const Grid& grid, double height, core::OccupancyRaster& raster) {
  const int c0 = std::max(0, raster.colOf(g.min_x)),
            c1 = std::min(grid.width - 1, raster.colOf(g.max_x));
  const int r0 = std::max(0, raster.rowOf(g.min_y)),
            r1 = std::min(grid.height - 1, raster.rowOf(g.max_y));
  bool marked_any = false;
  for (int row = r0; row <= r1; ++row) {
    for (int col = c0; col <= c1; ++col) {
      const bool hit = mostlyInside(g, grid, col, row, height);
      marked_any = marked_any || hit;
      if (hit) raster.set(col, row, core::OccupancyRaster::Cell::kOccupied);
    }
  }
  // An obstacle thinner than a cell (a table leg) covers no cell centre; it still marks the
  // cell that holds its own centre, so thin things are never lost from the plan.
  if (!marked_any) {
    const int col = raster.colOf(g.center.x()), row = raster.rowOf(g.center.y());
    if (raster.contains(col, row)) raster.set(col, row, core::OccupancyRaster::Cell::kOccupied);
  }
}

}  // namespace

core::OccupancyRaster FloorPlanRasterizer::rasterize(const MujocoModel& world) const {
  const Slice slice = sliceWorld(world.model(), world.data(), settings_.height);
  const Grid grid = gridAround(slice, settings_);
  core::OccupancyRaster raster(grid.width, grid.height, grid.res, grid.origin_x, grid.origin_y,
                               core::OccupancyRaster::Cell::kFree);
  for (const SliceGeom& g : slice.geoms) markGeom(g, grid, settings_.height, raster);
  return raster;
}

}  // namespace slamsim::sim
