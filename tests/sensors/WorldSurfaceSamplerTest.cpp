// The ground-truth surface cloud: grid counts and exact placement on every supported geom type,
// spacing and coverage, region clipping, the geoms left out (moving, transparent, robot group),
// the errors (meshes, planes without a region), and on the living room: every sample on a
// geom's surface and every lidar hit near a sample.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "SplitMix64.h"
#include "TestPaths.h"
#include "sensors_sim/RayCaster.h"
#include "sensors_sim/RayVisibleGeoms.h"
#include "sensors_sim/WorldSurfaceSampler.h"
#include "sim/MujocoModel.h"
#include "sim/Scene.h"
#include "slam_core/io/MapServerFormat.h"

namespace slamsim::sensors {
namespace {

using Eigen::Vector3d;

std::string worldXml(const std::string& geoms) {
  return "<mujoco><asset><mesh name=\"wedge\" vertex=\"0 0 0  1 0 0  0 1 0  0 0 1\"/>"
         "<material name=\"invisible\" rgba=\"1 1 1 0\"/></asset><worldbody>" +
         geoms + "</worldbody></mujoco>";
}

sim::MujocoModel load(const std::string& geoms) {
  return sim::MujocoModel::fromXmlString(worldXml(geoms));
}

std::vector<Eigen::Vector3f> sample(const sim::MujocoModel& world, double spacing,
                                    const Eigen::AlignedBox3d& region = {}) {
  SurfaceSampling s;
  s.spacing = spacing;
  s.region = region;
  return sampleWorldSurfaces(world.model(), world.data(), s);
}

Eigen::AlignedBox3d box(const Vector3d& lo, const Vector3d& hi) { return {lo, hi}; }

// The point in the geom's frame.
Vector3d toLocal(const mjData* d, int g, const Vector3d& p) {
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(d->geom_xmat + 9 * g);
  return r.transpose() * (p - Eigen::Map<const Vector3d>(d->geom_xpos + 3 * g));
}

// Distance from a point to the geom's surface (written independently of the sampler). Planes:
// to their rectangle (infinite along an axis of half size 0).
double surfaceDistance(const mjModel* m, const mjData* d, int g, const Vector3d& p) {
  const Vector3d q = toLocal(d, g, p);
  const double* s = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX: {
      const Vector3d excess = q.cwiseAbs() - Vector3d(s[0], s[1], s[2]);
      if ((excess.array() > 0.0).any()) return excess.cwiseMax(0.0).norm();
      return -excess.maxCoeff();
    }
    case mjGEOM_PLANE: {
      const double ex = s[0] > 0.0 ? std::max(0.0, std::abs(q.x()) - s[0]) : 0.0;
      const double ey = s[1] > 0.0 ? std::max(0.0, std::abs(q.y()) - s[1]) : 0.0;
      return std::sqrt(q.z() * q.z() + ex * ex + ey * ey);
    }
    case mjGEOM_SPHERE:
      return std::abs(q.norm() - s[0]);
    case mjGEOM_CYLINDER: {
      const double dr = std::hypot(q.x(), q.y()) - s[0], dz = std::abs(q.z()) - s[1];
      if (dr <= 0.0 && dz <= 0.0) return std::min(-dr, -dz);
      return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
    }
    case mjGEOM_CAPSULE: {
      const double z = std::clamp(q.z(), -s[1], s[1]);
      return std::abs((q - Vector3d(0.0, 0.0, z)).norm() - s[0]);
    }
    default:
      ADD_FAILURE() << "no distance for geom type " << m->geom_type[g];
      return std::numeric_limits<double>::infinity();
  }
}

int geomId(const sim::MujocoModel& world, const char* name) {
  const int g = mj_name2id(world.model(), mjOBJ_GEOM, name);
  EXPECT_GE(g, 0) << name;
  return g;
}

// Nearest-sample queries on a hash grid of cell `cell`; answers only distances up to `cell`
// (farther ones come back as infinity).
class NearestSample {
 public:
  NearestSample(const std::vector<Eigen::Vector3f>& points, double cell)
      : points_(points), cell_(cell) {
    for (size_t i = 0; i < points.size(); ++i) cells_[key(points[i].cast<double>())].push_back(i);
  }

  double distance(const Vector3d& p, size_t skip = std::numeric_limits<size_t>::max()) const {
    double best = std::numeric_limits<double>::infinity();
    const Eigen::Vector3i c = (p / cell_).array().floor().cast<int>();
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(pack(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (size_t i : it->second) {
            if (i != skip) best = std::min(best, (points_[i].cast<double>() - p).norm());
          }
        }
      }
    }
    return best <= cell_ ? best : std::numeric_limits<double>::infinity();
  }

 private:
  static std::int64_t pack(const Eigen::Vector3i& c) {
    return (static_cast<std::int64_t>(c.x() + (1 << 20)) << 42) |
           (static_cast<std::int64_t>(c.y() + (1 << 20)) << 21) |
           static_cast<std::int64_t>(c.z() + (1 << 20));
  }
  std::int64_t key(const Vector3d& p) const {
    return pack((p / cell_).array().floor().cast<int>());
  }

  const std::vector<Eigen::Vector3f>& points_;
  double cell_;
  std::unordered_map<std::int64_t, std::vector<size_t>> cells_;
};

// A uniformly distributed unit vector.
Vector3d randomDirection(slamsim::test::SplitMix64& rng) {
  const double z = 2.0 * rng.uniform() - 1.0, a = 2.0 * M_PI * rng.uniform();
  const double r = std::sqrt(1.0 - z * z);
  return {r * std::cos(a), r * std::sin(a), z};
}

// Points spread over a geom's surface: rays cast at it from outside, from all around it.
std::vector<Vector3d> surfacePointsByRays(const sim::MujocoModel& world, int g, int n) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const Vector3d centre = Eigen::Map<const Vector3d>(d->geom_xpos + 3 * g);
  slamsim::test::SplitMix64 rng{static_cast<std::uint64_t>(100 + g)};
  std::vector<Vector3d> out;
  while (static_cast<int>(out.size()) < n) {
    // From a point 3 m out towards a random point near the centre.
    const Vector3d from = centre + 3.0 * randomDirection(rng);
    const Vector3d to = centre + 0.3 * rng.uniform() * randomDirection(rng);
    const Vector3d dir = (to - from).normalized();
    const double t = mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_size + 3 * g,
                                 from.data(), dir.data(), m->geom_type[g]);
    if (t >= 0.0) out.push_back(from + t * dir);
  }
  return out;
}

TEST(WorldSurfaceSamplerTest, BoxGivesItsGridCellCentresOnItsSurface) {
  // Faces of 1 x 0.5, 0.5 x 0.25 and 1 x 0.25 m at a spacing of 0.1: 10, 5 and 3 cells along
  // x, y and z (0.25 / 0.1 rounds up to 3 cells of 0.0833 m).
  const sim::MujocoModel world =
      load(R"(<geom name="b" type="box" pos="1 2 3" size="0.5 0.25 0.125"/>)");
  const std::vector<Eigen::Vector3f> points = sample(world, 0.1);
  const int per_x_face = 5 * 3, per_y_face = 3 * 10, per_z_face = 10 * 5;
  ASSERT_EQ(points.size(), 2u * (per_x_face + per_y_face + per_z_face));
  const int g = geomId(world, "b");
  for (const Eigen::Vector3f& p : points) {
    EXPECT_LT(surfaceDistance(world.model(), world.data(), g, p.cast<double>()), 1e-5)
        << p.transpose();
  }
  // Face order +x, -x, +y, -y, +z, -z; the first point is the +x face's first cell centre.
  const std::vector<int> sizes = {per_x_face, per_x_face, per_y_face,
                                  per_y_face, per_z_face, per_z_face};
  const Vector3d normals[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const Vector3d half(0.5, 0.25, 0.125), centre(1, 2, 3);
  size_t i = 0;
  for (int face = 0; face < 6; ++face) {
    const double level = normals[face].cwiseAbs().dot(half);
    for (int k = 0; k < sizes[face]; ++k, ++i) {
      EXPECT_NEAR((points[i].cast<double>() - centre).dot(normals[face]), level, 1e-6)
          << "face " << face << " point " << k;
    }
  }
  EXPECT_LT(
      (points[0].cast<double>() - Vector3d(1.5, 2.0 - 0.25 + 0.05, 3.0 - 0.125 + 0.25 / 6)).norm(),
      1e-6);
  // Every cell centre once: no two samples coincide.
  const NearestSample nearest(points, 0.1);
  for (size_t k = 0; k < points.size(); ++k) {
    EXPECT_GT(nearest.distance(points[k].cast<double>(), k), 0.04) << k;
  }
}

TEST(WorldSurfaceSamplerTest, RotatedBoxFollowsItsPose) {
  const sim::MujocoModel world =
      load(R"(<geom name="b" type="box" pos="-2 1 0.7" size="0.3 0.2 0.1" euler="30 40 50"/>)");
  const std::vector<Eigen::Vector3f> points = sample(world, 0.05);
  // 12, 8 and 4 cells along the box's own x, y, z.
  EXPECT_EQ(points.size(), 2u * (8 * 4 + 4 * 12 + 12 * 8));
  const int g = geomId(world, "b");
  int on_plus_x = 0;
  for (const Eigen::Vector3f& p : points) {
    EXPECT_LT(surfaceDistance(world.model(), world.data(), g, p.cast<double>()), 1e-5)
        << p.transpose();
    on_plus_x += std::abs(toLocal(world.data(), g, p.cast<double>()).x() - 0.3) < 1e-5;
  }
  EXPECT_EQ(on_plus_x, 8 * 4);
  // The world z of the rotated box's points varies: it is not sampled axis-aligned.
  float zmin = points[0].z(), zmax = zmin;
  for (const Eigen::Vector3f& p : points)
    zmin = std::min(zmin, p.z()), zmax = std::max(zmax, p.z());
  EXPECT_GT(zmax - zmin, 0.25);
}

TEST(WorldSurfaceSamplerTest, SpacingBoundsNeighboursAndCoverage) {
  const double spacing = 0.05;
  const sim::MujocoModel world = load(R"(
    <geom name="box" type="box" pos="0 0 1" size="0.37 0.23 0.11" euler="10 20 30"/>
    <geom name="cyl" type="cylinder" pos="2 0 1" size="0.21 0.33" euler="0 50 20"/>
    <geom name="cap" type="capsule" pos="0 2 1" size="0.17 0.4" euler="70 0 10"/>
    <geom name="ball" type="sphere" pos="2 2 1" size="0.26"/>
    <geom name="egg" type="ellipsoid" pos="-2 2 1" size="0.3 0.15 0.45" euler="20 30 40"/>)");
  const std::vector<Eigen::Vector3f> points = sample(world, spacing);
  const NearestSample nearest(points, spacing * 1.001);
  // Every sample has a neighbour within the spacing (steps along the surface are at most the
  // spacing, and chords are shorter than arcs).
  for (size_t k = 0; k < points.size(); ++k) {
    EXPECT_LE(nearest.distance(points[k].cast<double>(), k), spacing * 1.0001) << k;
  }
  // Every surface point has a sample within about half a cell's diagonal (a flat face's worst
  // case is spacing * sqrt(2) / 2; curved surfaces and disc rings add a little).
  for (const char* name : {"box", "cyl", "cap", "ball", "egg"}) {
    const int g = geomId(world, name);
    double worst = 0.0;
    for (const Vector3d& p : surfacePointsByRays(world, g, 4000)) {
      worst = std::max(worst, nearest.distance(p));
    }
    EXPECT_LT(worst, 0.75 * spacing) << name;
    if (std::string(name) == "box") {
      EXPECT_LT(worst, std::sqrt(0.5) * spacing + 1e-6) << name;
    }
  }
}

TEST(WorldSurfaceSamplerTest, PlaneIsClippedToItsRectangleAndTheRegion) {
  const sim::MujocoModel world = load(R"(
    <geom name="floor" type="plane" size="0 0 1"/>
    <geom name="mat" type="plane" pos="5 5 1" size="0.3 0.2 0.1"/>)");
  // The infinite floor: cells of exactly the spacing centred at (k + 1/2) 0.1, x in
  // [-1.02, 1] (20 centres, -0.95 .. 0.95) and y in [-0.5, 0.5] (10 centres).
  std::vector<Eigen::Vector3f> points =
      sample(world, 0.1, box({-1.02, -0.5, -0.1}, {1.0, 0.5, 0.1}));
  ASSERT_EQ(points.size(), 200u);
  for (const Eigen::Vector3f& p : points) {
    EXPECT_EQ(p.z(), 0.0f);
    EXPECT_GE(p.x(), -0.951f);
    EXPECT_LE(p.x(), 0.951f);
    const double cells = p.x() / 0.1 - 0.5;
    EXPECT_NEAR(cells, std::round(cells), 1e-5) << p.transpose();
  }
  // The finite mat in a region around it: its whole 0.6 x 0.4 rectangle, 6 x 4 cells.
  points = sample(world, 0.1, box({3, 3, 0.5}, {7, 7, 1.5}));
  ASSERT_EQ(points.size(), 24u);
  const int mat = geomId(world, "mat");
  for (const Eigen::Vector3f& p : points) {
    EXPECT_LT(surfaceDistance(world.model(), world.data(), mat, p.cast<double>()), 1e-6);
    EXPECT_LT(std::abs(p.x() - 5.0f), 0.3f);
    EXPECT_LT(std::abs(p.y() - 5.0f), 0.2f);
  }
  // A region that does not reach the plane's height holds none of it.
  EXPECT_TRUE(sample(world, 0.1, box({-1, -1, 0.2}, {1, 1, 0.8})).empty());
}

TEST(WorldSurfaceSamplerTest, CylinderAndCapsulePointsLieAtTheirRadius) {
  const sim::MujocoModel world = load(R"(
    <geom name="cyl" type="cylinder" pos="1 0 0.5" size="0.2 0.3" euler="20 0 0"/>
    <geom name="cap" type="capsule" pos="-1 0 0.5" size="0.15 0.25" euler="0 0 0"/>)");
  const double spacing = 0.05;
  const std::vector<Eigen::Vector3f> points = sample(world, spacing);
  const int cyl = geomId(world, "cyl"), cap = geomId(world, "cap");
  // Cylinder: side 26 columns (2 pi 0.2 / 0.05 = 25.1) x 12 rows, caps rings of 4, 10, 16 and 22
  // points at radii 0.025 .. 0.175. Capsule: side 19 x 10, each end 5 rings (pi/2 0.15 / 0.05
  // = 4.7).
  const size_t cylinder_points = 26 * 12 + 2 * (4 + 10 + 16 + 22);
  ASSERT_GT(points.size(), cylinder_points);
  int side = 0, caps = 0, ends = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const Vector3d p = points[i].cast<double>();
    if (i < cylinder_points) {  // geom order: the cylinder's points come first
      const Vector3d q = toLocal(world.data(), cyl, p);
      const double rho = std::hypot(q.x(), q.y());
      if (std::abs(rho - 0.2) < 1e-5 && std::abs(q.z()) < 0.3) {
        ++side;
      } else if (std::abs(std::abs(q.z()) - 0.3) < 1e-5 && rho < 0.2) {
        ++caps;
      } else {
        ADD_FAILURE() << "cylinder point off its surface " << q.transpose();
      }
    } else {
      const Vector3d q = toLocal(world.data(), cap, p);
      const double z = std::clamp(q.z(), -0.25, 0.25);
      EXPECT_NEAR((q - Vector3d(0, 0, z)).norm(), 0.15, 1e-5) << q.transpose();
      ends += std::abs(q.z()) > 0.25;
    }
  }
  EXPECT_EQ(side, 26 * 12);
  EXPECT_EQ(caps, 2 * (4 + 10 + 16 + 22));
  EXPECT_EQ(points.size() - cylinder_points - ends, 19u * 10u);
  EXPECT_GT(ends, 2 * 5 * 3);
}

TEST(WorldSurfaceSamplerTest, SphereAndEllipsoidPointsLieOnThem) {
  const sim::MujocoModel world = load(R"(
    <geom name="ball" type="sphere" pos="0 0 1" size="0.3"/>
    <geom name="egg" type="ellipsoid" pos="1 0 1" size="0.3 0.1 0.2" euler="10 20 30"/>)");
  const std::vector<Eigen::Vector3f> points = sample(world, 0.04);
  const int ball = geomId(world, "ball"), egg = geomId(world, "egg");
  int on_ball = 0, on_egg = 0;
  for (const Eigen::Vector3f& p : points) {
    const Vector3d q = p.cast<double>();
    if (surfaceDistance(world.model(), world.data(), ball, q) < 1e-5) {
      ++on_ball;
      continue;
    }
    const Vector3d e = toLocal(world.data(), egg, q).cwiseQuotient(Vector3d(0.3, 0.1, 0.2));
    EXPECT_NEAR(e.norm(), 1.0, 1e-5) << q.transpose();
    ++on_egg;
  }
  // About the area over the spacing squared (4 pi 0.09 / 0.0016 = 707), somewhat more.
  EXPECT_GT(on_ball, 707);
  EXPECT_LT(on_ball, 1.3 * 707);
  EXPECT_GT(on_egg, 100);
}

TEST(WorldSurfaceSamplerTest, LeavesOutWhatRaysCannotSeeOrWhatMoves) {
  const sim::MujocoModel world = load(R"(
    <geom name="kept" type="box" pos="0 0 1" size="0.1 0.1 0.1"/>
    <geom name="clear" type="box" pos="1 0 1" size="0.1 0.1 0.1" rgba="1 0 0 0"/>
    <geom name="clear_material" type="box" pos="2 0 1" size="0.1 0.1 0.1" material="invisible"/>
    <geom name="robot_group" type="box" pos="3 0 1" size="0.1 0.1 0.1" group="3"/>
    <geom name="robot_group_plane" type="plane" pos="0 0 -1" size="0.2 0.2 0.1" group="3"/>
    <body name="crate" pos="0 2 1">
      <freejoint/>
      <geom name="free" type="box" size="0.1 0.1 0.1"/>
      <body name="lid" pos="0 0 0.2"><geom name="child_of_free" type="box" size="0.1 0.1 0.1"/></body>
    </body>
    <body name="target" pos="0 3 1" mocap="true"><geom name="mocap" type="box" size="0.1 0.1 0.1"/></body>
    <body name="fixed" pos="0 -2 1" euler="0 0 30"><geom name="fixed_body" type="box" size="0.1 0.1 0.1"/></body>)");
  ASSERT_EQ(sim::kRobotGeomGroup, 3);
  // Each 0.2 m box face at 0.05: 16 cells; the group-3 plane is in (planes ignore groups):
  // 0.4 x 0.4 m, 64 cells.
  const std::vector<Eigen::Vector3f> points =
      sample(world, 0.05, box({-10, -10, -10}, {10, 10, 10}));
  ASSERT_EQ(points.size(), 2u * 6u * 16u + 64u);
  const int kept = geomId(world, "kept"), fixed = geomId(world, "fixed_body");
  const int plane = geomId(world, "robot_group_plane");
  for (size_t i = 0; i < points.size(); ++i) {
    const Vector3d p = points[i].cast<double>();
    // Geom order: kept, then the plane, then the fixed body's box.
    const int g = i < 96 ? kept : i < 160 ? plane : fixed;
    EXPECT_LT(surfaceDistance(world.model(), world.data(), g, p), 1e-5) << i;
  }
  // The rule is the ray casters' own.
  const mjtByte groups[mjNGROUP] = {1, 1, 1, 0, 1, 1};
  EXPECT_TRUE(rayVisible(world.model(), kept, groups));
  EXPECT_FALSE(rayVisible(world.model(), geomId(world, "clear"), groups));
  EXPECT_FALSE(rayVisible(world.model(), geomId(world, "clear_material"), groups));
  EXPECT_FALSE(rayVisible(world.model(), geomId(world, "robot_group"), groups));
  EXPECT_TRUE(rayVisible(world.model(), plane, groups));
  EXPECT_TRUE(onMovingBody(world.model(), geomId(world, "free")));
  EXPECT_TRUE(onMovingBody(world.model(), geomId(world, "child_of_free")));
  EXPECT_TRUE(onMovingBody(world.model(), geomId(world, "mocap")));
  EXPECT_FALSE(onMovingBody(world.model(), fixed));
}

// The message of the std::invalid_argument `f` throws ("" and a failure if none).
template <typename F>
std::string invalidArgument(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument";
  return "";
}

TEST(WorldSurfaceSamplerTest, MeshesAndHeightlessRegionsForPlanesAreRefused) {
  const sim::MujocoModel mesh = load(R"(
    <geom name="ok" type="box" size="0.1 0.1 0.1"/>
    <geom name="wedge_geom" type="mesh" mesh="wedge" pos="5 0 0"/>)");
  std::string message = invalidArgument([&] { sample(mesh, 0.05); });
  EXPECT_NE(message.find("wedge_geom"), std::string::npos) << message;
  EXPECT_NE(message.find("mesh"), std::string::npos) << message;
  // Unnamed: its index.
  const sim::MujocoModel unnamed = load(R"(<geom type="box" size="0.1 0.1 0.1"/>
    <geom type="mesh" mesh="wedge"/>)");
  message = invalidArgument([&] { sample(unnamed, 0.05); });
  EXPECT_NE(message.find("geom 1"), std::string::npos) << message;
  // A mesh wholly outside the region does not matter.
  EXPECT_EQ(sample(mesh, 0.05, box({-1, -1, -1}, {1, 1, 1})).size(), 6u * 16u);

  const sim::MujocoModel plane = load(R"(<geom name="floor" type="plane" size="0 0 1"/>)");
  message = invalidArgument([&] { sample(plane, 0.05); });
  EXPECT_NE(message.find("floor"), std::string::npos) << message;
  EXPECT_NE(message.find("region"), std::string::npos) << message;

  for (const double spacing : {0.0, -0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    invalidArgument([&] { sample(plane, spacing, box({-1, -1, -1}, {1, 1, 1})); });
  }
}

TEST(WorldSurfaceSamplerTest, RegionKeepsExactlyTheUnclippedPointsInsideIt) {
  const sim::MujocoModel world = load(R"(
    <geom type="box" pos="0 0 0.5" size="1 0.5 0.5" euler="0 0 25"/>
    <geom type="cylinder" pos="2 0 0.5" size="0.3 0.5"/>
    <geom type="capsule" pos="0 2 0.5" size="0.2 0.3" euler="90 0 0"/>
    <geom type="box" pos="20 20 0.5" size="0.5 0.5 0.5"/>)");
  const std::vector<Eigen::Vector3f> all = sample(world, 0.05);
  const Eigen::AlignedBox3d region = box({-0.4, -3, 0.2}, {2.1, 0.3, 2});
  const std::vector<Eigen::Vector3f> clipped = sample(world, 0.05, region);
  std::vector<Eigen::Vector3f> expected;
  for (const Eigen::Vector3f& p : all) {
    if (region.contains(p.cast<double>())) expected.push_back(p);
  }
  ASSERT_GT(expected.size(), 500u);
  ASSERT_LT(expected.size(), all.size() / 2);
  ASSERT_EQ(clipped.size(), expected.size());
  for (size_t i = 0; i < clipped.size(); ++i) EXPECT_EQ(clipped[i], expected[i]) << i;
}

TEST(WorldSurfaceSamplerTest, LivingRoomSamplesLieOnItsGeomsAndCoverEveryLidarHit) {
  const std::string name = "living_room";
  const sim::MujocoModel world = sim::MujocoModel::fromFile(slamsim::test::worldXml(name));
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const double spacing = 0.05;
  const Eigen::AlignedBox3d region = box({-3, -3, -1}, {13, 11, 4});
  const std::vector<Eigen::Vector3f> points = sample(world, spacing, region);
  // Deterministic to the bit.
  EXPECT_TRUE(sample(world, spacing, region) == points);

  // The geoms sampled and their area: a grid's cells are at most spacing^2, so the count is at
  // least area / spacing^2; faces not a multiple of the spacing add a little (0.1 % here).
  const mjtByte groups[mjNGROUP] = {1, 1, 1, 0, 1, 1};
  std::vector<int> geoms;
  double area = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!rayVisible(m, g, groups) || onMovingBody(m, g)) continue;
    geoms.push_back(g);
    const double* s = m->geom_size + 3 * g;
    switch (m->geom_type[g]) {
      case mjGEOM_BOX:
        area += 8.0 * (s[0] * s[1] + s[1] * s[2] + s[2] * s[0]);
        break;
      case mjGEOM_CYLINDER:
        area += 4.0 * M_PI * s[0] * s[1] + 2.0 * M_PI * s[0] * s[0];
        break;
      case mjGEOM_CAPSULE:
        area += 4.0 * M_PI * s[0] * s[1] + 4.0 * M_PI * s[0] * s[0];
        break;
      case mjGEOM_PLANE: {  // level; its rectangle within the region
        const Vector3d c = Eigen::Map<const Vector3d>(d->geom_xpos + 3 * g);
        const double x = std::min(c.x() + s[0], 13.0) - std::max(c.x() - s[0], -3.0);
        const double y = std::min(c.y() + s[1], 11.0) - std::max(c.y() - s[1], -3.0);
        area += x * y;
        break;
      }
      default:
        FAIL() << "living room geom " << g << " of type " << m->geom_type[g];
    }
  }
  ASSERT_GT(geoms.size(), 40u);
  const double cells = static_cast<double>(points.size()) * spacing * spacing;
  EXPECT_GE(cells, area * (1.0 - 1e-6));
  EXPECT_LT(cells, area * 1.05);

  // Every sample is inside the region and on some geom's surface.
  for (const Eigen::Vector3f& p : points) {
    ASSERT_TRUE(region.contains(p.cast<double>())) << p.transpose();
    double best = std::numeric_limits<double>::infinity();
    for (int g : geoms) best = std::min(best, surfaceDistance(m, d, g, p.cast<double>()));
    ASSERT_LT(best, 1e-5) << p.transpose();
  }

  // Every lidar hit from free places of the floor plan has a sample within about half a cell's
  // diagonal: the cloud misses no surface the sensors see.
  const core::OccupancyRaster plan =
      core::readMapServer(slamsim::test::sourceDir() + "/worlds/" + name + "/floorplan.yaml");
  const RayCaster rays(m, d);
  const NearestSample nearest(points, spacing);
  slamsim::test::SplitMix64 rng{21};
  std::vector<Vector3d> directions(4000);
  for (Vector3d& v : directions) v = randomDirection(rng);
  int origins = 0, hits = 0;
  double worst = 0.0;
  while (origins < 10) {
    const int col = static_cast<int>(rng.uniform() * plan.width());
    const int row = static_cast<int>(rng.uniform() * plan.height());
    if (plan.at(col, row) != core::OccupancyRaster::Cell::kFree) continue;
    const Vector3d origin(plan.cellCenterX(col), plan.cellCenterY(row), 0.2 + 1.5 * rng.uniform());
    std::vector<double> ranges;
    rays.castAll(origin, directions, ranges);
    for (size_t i = 0; i < directions.size(); ++i) {
      if (ranges[i] < 0.0) continue;
      ++hits;
      worst = std::max(worst, nearest.distance(origin + ranges[i] * directions[i]));
    }
    ++origins;
  }
  EXPECT_GT(hits, 10 * 2000);
  EXPECT_LT(worst, 0.75 * spacing);
}

}  // namespace
}  // namespace slamsim::sensors
