#include "sim/FloorPlanRasterizer.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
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

}  // namespace

core::OccupancyRaster FloorPlanRasterizer::rasterize(const MujocoModel& world) const {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  std::vector<SliceGeom> geoms;
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  for (int i = 0; i < m->ngeom; ++i) {
    const int type = m->geom_type[i];
    if (type == mjGEOM_PLANE || m->geom_rgba[4 * i + 3] == 0.0f) continue;
    if (type == mjGEOM_MESH || type == mjGEOM_HFIELD) {
      const char* name = mj_id2name(m, mjOBJ_GEOM, i);
      throw SimError(std::string("floor plan: geom ") + (name ? name : std::to_string(i)) +
                     " is a mesh or height field; only primitive geoms are supported");
    }
    SliceGeom g;
    g.type = type;
    g.center =
        Eigen::Vector3d(d->geom_xpos[3 * i], d->geom_xpos[3 * i + 1], d->geom_xpos[3 * i + 2]);
    g.rotation =
        Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * i);
    g.size = Eigen::Vector3d(m->geom_size[3 * i], m->geom_size[3 * i + 1], m->geom_size[3 * i + 2]);
    const Eigen::Vector3d extent = g.rotation.cwiseAbs() * localHalfExtents(g);
    if (!g.center.allFinite() || !extent.allFinite()) {
      const char* name = mj_id2name(m, mjOBJ_GEOM, i);
      throw SimError(std::string("floor plan: geom ") + (name ? name : std::to_string(i)) +
                     " has a position or size that is not a finite number");
    }
    if (std::abs(g.center.z() - settings_.height) > extent.z()) continue;
    g.min_x = g.center.x() - extent.x();
    g.max_x = g.center.x() + extent.x();
    g.min_y = g.center.y() - extent.y();
    g.max_y = g.center.y() + extent.y();
    geoms.push_back(g);
    min_x = std::min(min_x, g.min_x);
    max_x = std::max(max_x, g.max_x);
    min_y = std::min(min_y, g.min_y);
    max_y = std::max(max_y, g.max_y);
  }
  if (geoms.empty()) throw SimError("floor plan: no geometry crosses the slice height");

  const double res = settings_.resolution;
  // Origin on the resolution grid (with a guard against 50.99999 becoming 50), so regenerating
  // after small edits keeps cells aligned.
  const double origin_x = std::floor((min_x - settings_.margin) / res + 1e-9) * res;
  const double origin_y = std::floor((min_y - settings_.margin) / res + 1e-9) * res;
  const double columns = std::ceil((max_x + settings_.margin - origin_x) / res - 1e-9);
  const double rows = std::ceil((max_y + settings_.margin - origin_y) / res - 1e-9);
  // A geom of absurd size (or a resolution far too fine) would ask for more cells than memory
  // holds; say so instead of failing the allocation or overflowing the cell count.
  if (!(columns * rows <= kMaxCells)) {
    char text[160];
    std::snprintf(text, sizeof(text),
                  "floor plan: the geometry spans %g x %g m, more than %g cells of %g m",
                  max_x - min_x, max_y - min_y, kMaxCells, res);
    throw SimError(text);
  }
  const int width = static_cast<int>(columns);
  const int height = static_cast<int>(rows);
  core::OccupancyRaster raster(width, height, res, origin_x, origin_y,
                               core::OccupancyRaster::Cell::kFree);
  for (const SliceGeom& g : geoms) {
    const int c0 = std::max(0, raster.colOf(g.min_x)),
              c1 = std::min(width - 1, raster.colOf(g.max_x));
    const int r0 = std::max(0, raster.rowOf(g.min_y)),
              r1 = std::min(height - 1, raster.rowOf(g.max_y));
    bool marked_any = false;
    for (int row = r0; row <= r1; ++row) {
      for (int col = c0; col <= c1; ++col) {
        // Occupied when at least half of the cell's area (sampled on a 5 x 5 sub-grid) lies
        // inside: the raster boundary is then unbiased for round and rotated obstacles.
        int inside_count = 0;
        for (int a = 0; a < 5; ++a) {
          for (int b = 0; b < 5; ++b) {
            inside_count += inside(
                g, Eigen::Vector3d(origin_x + (col + (a + 0.5) / 5) * res,
                                   origin_y + (row + (b + 0.5) / 5) * res, settings_.height));
          }
        }
        const bool hit = inside_count >= 13;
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
  return raster;
}

}  // namespace slamsim::sim
