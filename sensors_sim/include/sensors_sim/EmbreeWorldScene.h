#pragma once

#include <embree3/rtcore.h>
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

namespace slamsim::sensors {

// The world's geoms in an Intel Embree 3 scene, so a ray meets only the few geoms whose boxes
// it crosses instead of every geom, as mj_ray does. Each static geom is one Embree user
// primitive: Embree's bounding volume hierarchy (in single precision, boxes padded outwards)
// only selects candidates, and the distance itself comes from MuJoCo's own double-precision
// test of that geom (mju_rayGeom, mj_rayMesh, mj_rayHfield). The result therefore equals
// mj_ray's to the last bit. Planes (often infinite) and geoms of moving bodies (the moving
// obstacles' mocap bodies among them) are tested on every ray at their current pose, so motion
// never needs the static scene rebuilt; a moving body's geoms are only tested when the ray
// crosses the sphere around them all, so a person of four geoms costs most rays one test.
//
// Which geoms take part follows mj_ray with flg_static = 1 and no excluded body: geoms whose
// colour or material is fully transparent are left out, planes and height fields are always
// in, and other geoms are in when `groups[geom_group]` is set.
class EmbreeWorldScene {
 public:
  // Builds the static scene from the geoms' poses in `data` (after mj_forward or a step).
  EmbreeWorldScene(const mjModel* model, const mjData* data, const mjtByte groups[mjNGROUP]);
  ~EmbreeWorldScene();
  EmbreeWorldScene(const EmbreeWorldScene&) = delete;
  EmbreeWorldScene& operator=(const EmbreeWorldScene&) = delete;

  // Distance along `direction` (mj_ray's units: multiples of its length) to the first hit, or
  // -1 for none.
  double cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;
  // out[i] = cast(origin, directions[i]) for i in [0, n), as one Embree ray stream.
  void castRange(const Eigen::Vector3d& origin, const Eigen::Vector3d* directions, size_t n,
                 double* out) const;

  size_t staticGeomCount() const { return static_geoms_.size(); }
  // Planes and the geoms of moving bodies.
  size_t testedOnEveryRay() const;

 private:
  // The ray-visible geoms of one moving body, within `radius` of the body's origin.
  struct MovingBody {
    int body = -1;
    double radius = 0.0;  // padded: a ray that misses this sphere misses every geom in it
    std::vector<int> geoms;
  };

  // The double-precision test of one geom at its pose in data_ (mj_ray's dispatch).
  double hitDistance(int geom, const double* origin, const double* direction) const;
  // Whether the ray can meet a geom of `body` nearer than `nearest` (-1: no hit yet).
  bool mayHit(const MovingBody& body, const double* origin, const double* direction,
              double nearest) const;
  // The nearest hit among planes and moving geoms, or -1.
  double alwaysTestedDistance(const double* origin, const double* direction) const;

  static void bounds(const RTCBoundsFunctionArguments* args);
  static void intersect(const RTCIntersectFunctionNArguments* args);

  const mjModel* model_;
  const mjData* data_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::vector<int> static_geoms_;            // Embree primitive id -> geom id
  std::vector<int> planes_;                  // tested on every ray
  std::vector<MovingBody> moving_;           // tested when the ray crosses their sphere
  std::vector<std::array<float, 6>> boxes_;  // per primitive: padded lower and upper corners
};

}  // namespace slamsim::sensors
