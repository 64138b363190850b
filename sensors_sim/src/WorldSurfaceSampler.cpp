#include "sensors_sim/WorldSurfaceSampler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "sensors_sim/RayVisibleGeoms.h"
#include "sim/Scene.h"

namespace slamsim::sensors {
namespace {

using Eigen::Vector3d;

// Beyond this many cells on one face the caller has asked for far more points than a scoring
// cloud needs (a typo in the spacing or the region); refuse rather than exhaust memory.
constexpr double kMaxCellsPerFace = 1e8;

// Cells of at most `spacing` covering `extent`. The small slack keeps an extent that is an
// exact multiple of the spacing (1.0 / 0.1) from getting an extra cell through rounding.
std::int64_t cellCount(double extent, double spacing) {
  const double n = std::ceil(extent / spacing - 1e-9);
  if (!(n <= kMaxCellsPerFace)) {
    throw std::invalid_argument("sampleWorldSurfaces: " + std::to_string(extent) +
                                " m at a spacing of " + std::to_string(spacing) +
                                " m needs too many points");
  }
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(n));
}

// Cell centres start + (i + 1/2) cell for i in [0, n).
struct AxisGrid {
  double start;
  double cell;
  std::int64_t n;
};

AxisGrid spanGrid(double half, double spacing) {
  const std::int64_t n = cellCount(2.0 * half, spacing);
  return {-half, 2.0 * half / static_cast<double>(n), n};
}

// Collects points, keeping those inside the region (all when it is empty).
class Sink {
 public:
  Sink(const Eigen::AlignedBox3d& region, std::vector<Eigen::Vector3f>& out)
      : region_(region), clip_(!region.isEmpty()), out_(out) {}

  // The region test is on the stored (single-precision) point, so every output point passes
  // region.contains(point.cast<double>()).
  void add(const Vector3d& p) {
    const Eigen::Vector3f f = p.cast<float>();
    if (!clip_ || region_.contains(f.cast<double>())) out_.push_back(f);
  }

  bool clips() const { return clip_; }

  // The range of (p - origin) . axis over the region's points, for a unit axis.
  void range(const Vector3d& origin, const Vector3d& axis, double& lo, double& hi) const {
    const double mid = (region_.center() - origin).dot(axis);
    const double half = axis.cwiseAbs().dot(0.5 * region_.sizes());
    lo = mid - half;
    hi = mid + half;
  }

  // Whether the box centre +- half (world axes) meets the region.
  bool meets(const Vector3d& centre, const Vector3d& half) const {
    if (!clip_) return true;
    return region_.intersects(Eigen::AlignedBox3d(centre - half, centre + half));
  }

 private:
  const Eigen::AlignedBox3d& region_;
  bool clip_;
  std::vector<Eigen::Vector3f>& out_;
};

// The indices [first, last] of an axis grid's centres that can lie in [lo, hi] (a superset:
// the sink's exact test decides); first > last when none can.
void indexRange(const AxisGrid& g, double lo, double hi, std::int64_t& first, std::int64_t& last) {
  const double n = static_cast<double>(g.n);
  const double a = std::clamp(std::floor((lo - g.start) / g.cell - 0.5) - 1.0, -1.0, n);
  const double b = std::clamp(std::ceil((hi - g.start) / g.cell - 0.5) + 1.0, -1.0, n);
  first = std::max<std::int64_t>(0, static_cast<std::int64_t>(a));
  last = std::min<std::int64_t>(g.n - 1, static_cast<std::int64_t>(b));
}

// The cell centres of a planar grid: origin + s u + t v, s over gu and t over gv, in row order
// (t outer, s inner). Only the rows and columns that can meet the region are visited.
void sampleGrid(const Vector3d& origin, const Vector3d& u, const Vector3d& v, const AxisGrid& gu,
                const AxisGrid& gv, Sink& sink) {
  std::int64_t i0 = 0, i1 = gu.n - 1, j0 = 0, j1 = gv.n - 1;
  if (sink.clips()) {
    double lo, hi;
    sink.range(origin, u, lo, hi);
    indexRange(gu, lo, hi, i0, i1);
    sink.range(origin, v, lo, hi);
    indexRange(gv, lo, hi, j0, j1);
  }
  if (i1 < i0 || j1 < j0) return;
  if (static_cast<double>(i1 - i0 + 1) * static_cast<double>(j1 - j0 + 1) > kMaxCellsPerFace) {
    throw std::invalid_argument(
        "sampleWorldSurfaces: a face needs more than 10^8 points; use a "
        "larger spacing or a smaller region");
  }
  for (std::int64_t j = j0; j <= j1; ++j) {
    const Vector3d row = origin + (gv.start + (static_cast<double>(j) + 0.5) * gv.cell) * v;
    for (std::int64_t i = i0; i <= i1; ++i) {
      sink.add(row + (gu.start + (static_cast<double>(i) + 0.5) * gu.cell) * u);
    }
  }
}

// A geom's pose: world = centre + R local.
struct Pose {
  Vector3d centre;
  Eigen::Matrix3d rotation;
  Vector3d toWorld(const Vector3d& local) const { return centre + rotation * local; }
  Vector3d axis(int k) const { return rotation.col(k); }
};

Pose geomPose(const mjData* d, int geom) {
  Pose p;
  p.centre = Eigen::Map<const Vector3d>(d->geom_xpos + 3 * geom);
  // geom_xmat is row-major.
  p.rotation =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * geom);
  return p;
}

std::string geomLabel(const mjModel* m, int geom) {
  const char* name = mj_id2name(m, mjOBJ_GEOM, geom);
  return name != nullptr && name[0] != '\0'
             ? "geom '" + std::string(name) + "' (index " + std::to_string(geom) + ")"
             : "geom " + std::to_string(geom);
}

std::string typeName(int type) {
  switch (type) {
    case mjGEOM_MESH:
      return "a mesh";
    case mjGEOM_HFIELD:
      return "a height field";
    default:
      return "of geom type " + std::to_string(type);
  }
}

void sampleBox(const Pose& pose, const double* size, double spacing, Sink& sink) {
  for (int k = 0; k < 3; ++k) {
    const int ku = (k + 1) % 3, kv = (k + 2) % 3;
    const AxisGrid gu = spanGrid(size[ku], spacing), gv = spanGrid(size[kv], spacing);
    for (const double sign : {1.0, -1.0}) {
      sampleGrid(pose.centre + sign * size[k] * pose.axis(k), pose.axis(ku), pose.axis(kv), gu, gv,
                 sink);
    }
  }
}

// The cells of one plane axis: its whole span when finite (half > 0), else cells of exactly
// `spacing` anchored at the plane's origin over the region's range [lo, hi].
AxisGrid planeAxis(double half, double lo, double hi, double spacing) {
  if (half > 0.0) return spanGrid(half, spacing);
  const double k0 = std::floor(lo / spacing), k1 = std::ceil(hi / spacing);
  const std::int64_t n = cellCount((k1 - k0) * spacing, spacing);
  return {k0 * spacing, spacing, n};
}

// mj_ray sees a plane's front (+z) side inside its rectangle |x| <= size[0], |y| <= size[1],
// a half size of 0 meaning infinite along that axis.
void samplePlane(const Pose& pose, const double* size, double spacing, Sink& sink) {
  double lo, hi;
  sink.range(pose.centre, pose.axis(2), lo, hi);
  if (lo > 0.0 || hi < 0.0) return;  // the region lies wholly on one side
  sink.range(pose.centre, pose.axis(0), lo, hi);
  const AxisGrid gu = planeAxis(size[0], lo, hi, spacing);
  sink.range(pose.centre, pose.axis(1), lo, hi);
  const AxisGrid gv = planeAxis(size[1], lo, hi, spacing);
  sampleGrid(pose.centre, pose.axis(0), pose.axis(1), gu, gv, sink);
}

// Rings of constant polar angle over theta in [theta0, theta0 + span] of the surface
// (a sin(theta) cos(phi), b sin(theta) sin(phi), z0 + c cos(theta)); every step along the surface
// is at most `spacing` (the parametric speeds are bounded by the largest semi-axis involved).
void sampleRings(const Pose& pose, double a, double b, double c, double z0, double theta0,
                 double span, double spacing, Sink& sink) {
  const std::int64_t n_theta = cellCount(span * std::max({a, b, c}), spacing);
  for (std::int64_t i = 0; i < n_theta; ++i) {
    const double theta =
        theta0 + (static_cast<double>(i) + 0.5) * span / static_cast<double>(n_theta);
    const double st = std::sin(theta), ct = std::cos(theta);
    const std::int64_t n_phi = cellCount(2.0 * M_PI * st * std::max(a, b), spacing);
    for (std::int64_t j = 0; j < n_phi; ++j) {
      const double phi = (static_cast<double>(j) + 0.5) * 2.0 * M_PI / static_cast<double>(n_phi);
      sink.add(pose.toWorld({a * st * std::cos(phi), b * st * std::sin(phi), z0 + c * ct}));
    }
  }
}

// The side of a cylinder of radius r along z in [-h, h].
void sampleTube(const Pose& pose, double r, double h, double spacing, Sink& sink) {
  const std::int64_t n_phi = cellCount(2.0 * M_PI * r, spacing);
  const AxisGrid gz = spanGrid(h, spacing);
  for (std::int64_t i = 0; i < gz.n; ++i) {
    const double z = gz.start + (static_cast<double>(i) + 0.5) * gz.cell;
    for (std::int64_t j = 0; j < n_phi; ++j) {
      const double phi = (static_cast<double>(j) + 0.5) * 2.0 * M_PI / static_cast<double>(n_phi);
      sink.add(pose.toWorld({r * std::cos(phi), r * std::sin(phi), z}));
    }
  }
}

// A disc of radius r at height z: rings at radii (k + 1/2) r / n, each with steps <= spacing.
void sampleDisc(const Pose& pose, double r, double z, double spacing, Sink& sink) {
  const std::int64_t n_rho = cellCount(r, spacing);
  for (std::int64_t k = 0; k < n_rho; ++k) {
    const double rho = (static_cast<double>(k) + 0.5) * r / static_cast<double>(n_rho);
    const std::int64_t n_phi = cellCount(2.0 * M_PI * rho, spacing);
    for (std::int64_t j = 0; j < n_phi; ++j) {
      const double phi = (static_cast<double>(j) + 0.5) * 2.0 * M_PI / static_cast<double>(n_phi);
      sink.add(pose.toWorld({rho * std::cos(phi), rho * std::sin(phi), z}));
    }
  }
}

}  // namespace

Eigen::AlignedBox3d worldSurfaceBounds(const mjModel* model, const mjData* data) {
  mjtByte groups[mjNGROUP];
  rayCasterGroups(groups);
  Eigen::AlignedBox3d bounds;
  for (int g = 0; g < model->ngeom; ++g) {
    if (!rayVisible(model, g, groups) || onMovingBody(model, g)) continue;
    if (model->geom_type[g] == mjGEOM_PLANE) continue;
    const Pose pose = geomPose(data, g);
    const Vector3d half = worldHalfExtents(model, data, g);
    bounds.extend(pose.centre - half);
    bounds.extend(pose.centre + half);
  }
  return bounds;
}

std::vector<Eigen::Vector3f> sampleWorldSurfaces(const mjModel* model, const mjData* data,
                                                 const SurfaceSampling& sampling) {
  const double spacing = sampling.spacing;
  if (!(spacing > 0.0) || !std::isfinite(spacing)) {
    throw std::invalid_argument("sampleWorldSurfaces: spacing must be positive and finite, not " +
                                std::to_string(spacing));
  }
  mjtByte groups[mjNGROUP];
  rayCasterGroups(groups);

  std::vector<Eigen::Vector3f> out;
  Sink sink(sampling.region, out);
  for (int g = 0; g < model->ngeom; ++g) {
    if (!rayVisible(model, g, groups) || onMovingBody(model, g)) continue;
    const int type = model->geom_type[g];
    const double* size = model->geom_size + 3 * g;
    const Pose pose = geomPose(data, g);
    if (type == mjGEOM_PLANE) {
      if (!sink.clips()) {
        throw std::invalid_argument("sampleWorldSurfaces: " + geomLabel(model, g) +
                                    " is a plane, which needs a non-empty sampling region");
      }
      samplePlane(pose, size, spacing, sink);
      continue;
    }
    if (!sink.meets(pose.centre, worldHalfExtents(model, data, g))) continue;
    switch (type) {
      case mjGEOM_BOX:
        sampleBox(pose, size, spacing, sink);
        break;
      case mjGEOM_SPHERE:
        sampleRings(pose, size[0], size[0], size[0], 0.0, 0.0, M_PI, spacing, sink);
        break;
      case mjGEOM_ELLIPSOID:
        sampleRings(pose, size[0], size[1], size[2], 0.0, 0.0, M_PI, spacing, sink);
        break;
      case mjGEOM_CYLINDER:
        sampleTube(pose, size[0], size[1], spacing, sink);
        sampleDisc(pose, size[0], size[1], spacing, sink);
        sampleDisc(pose, size[0], -size[1], spacing, sink);
        break;
      case mjGEOM_CAPSULE:
        sampleTube(pose, size[0], size[1], spacing, sink);
        sampleRings(pose, size[0], size[0], size[0], size[1], 0.0, 0.5 * M_PI, spacing, sink);
        sampleRings(pose, size[0], size[0], size[0], -size[1], 0.5 * M_PI, 0.5 * M_PI, spacing,
                    sink);
        break;
      default:
        throw std::invalid_argument("sampleWorldSurfaces: " + geomLabel(model, g) + " is " +
                                    typeName(type) +
                                    ", which cannot be sampled (only box, plane, " +
                                    "sphere, capsule, cylinder and ellipsoid)");
    }
  }
  return out;
}

}  // namespace slamsim::sensors
