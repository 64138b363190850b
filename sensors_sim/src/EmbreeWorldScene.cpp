#include "sensors_sim/EmbreeWorldScene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sensors_sim/RayVisibleGeoms.h"

namespace slamsim::sensors {
namespace {

float roundedDown(double v) {
  float f = static_cast<float>(v);
  return f > v ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}

float roundedUp(double v) {
  float f = static_cast<float>(v);
  return f < v ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

// Embree's context with what the intersection callbacks need to test in double precision:
// the ray's exact origin and direction, and the nearest distance found so far per ray.
struct StreamContext {
  RTCIntersectContext embree;  // first member: Embree hands back a pointer to it
  const double* origin;
  const Eigen::Vector3d* directions;  // indexed by the ray's id
  double* nearest;                    // indexed by the ray's id; -1 until a hit
};

// A body's geoms are consecutive in MuJoCo's model, so a geom joins the last entry or starts one.
template <class MovingBody>
void addMovingGeom(const mjModel* m, int geom, std::vector<MovingBody>& bodies) {
  const int body = m->geom_bodyid[geom];
  if (bodies.empty() || bodies.back().body != body) bodies.push_back({body, 0.0, {}});
  MovingBody& b = bodies.back();
  b.geoms.push_back(geom);
  // geom_pos is in the body's frame, geom_rbound the geom's bounding sphere about its centre;
  // the pad covers rounding in the test of the sphere, which must never reject a hit.
  const double reach =
      Eigen::Map<const Eigen::Vector3d>(m->geom_pos + 3 * geom).norm() + m->geom_rbound[geom];
  b.radius = std::max(b.radius, reach * (1.0 + 1e-9) + 1e-6);
}

}  // namespace

EmbreeWorldScene::EmbreeWorldScene(const mjModel* model, const mjData* data,
                                   const mjtByte groups[mjNGROUP])
    : model_(model), data_(data) {
  for (int g = 0; g < model->ngeom; ++g) {
    if (!rayVisible(model, g, groups)) continue;
    if (model->geom_type[g] == mjGEOM_PLANE) {
      planes_.push_back(g);
    } else if (onMovingBody(model, g)) {
      addMovingGeom(model, g, moving_);
    } else {
      static_geoms_.push_back(g);
    }
  }
  // One thread: the scene is built once per run and the simulator keeps to its core.
  device_ = rtcNewDevice("threads=1");
  if (device_ == nullptr) throw std::runtime_error("Embree: cannot create a device");
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);

  for (int g : static_geoms_) {
    const Eigen::Vector3d c = Eigen::Map<const Eigen::Vector3d>(data->geom_xpos + 3 * g);
    const Eigen::Vector3d h = worldHalfExtents(model, data, g);
    std::array<float, 6> box{};
    for (int i = 0; i < 3; ++i) {
      // The pad covers single-precision rays: Embree only ever culls boxes, so a box a little
      // too large costs one extra exact test, never a missed hit.
      const double pad = 1e-4 + 1e-6 * (std::abs(c[i]) + h[i]);
      box[i] = roundedDown(c[i] - h[i] - pad);
      box[3 + i] = roundedUp(c[i] + h[i] + pad);
    }
    boxes_.push_back(box);
  }
  if (!static_geoms_.empty()) {
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(static_geoms_.size()));
    rtcSetGeometryUserData(geometry, this);
    rtcSetGeometryBoundsFunction(geometry, &EmbreeWorldScene::bounds, this);
    rtcSetGeometryIntersectFunction(geometry, &EmbreeWorldScene::intersect);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(scene_);
  const RTCError error = rtcGetDeviceError(device_);
  if (error != RTC_ERROR_NONE) {
    throw std::runtime_error("Embree: building the world's scene failed (error " +
                             std::to_string(static_cast<int>(error)) + ")");
  }
}

EmbreeWorldScene::~EmbreeWorldScene() {
  if (scene_ != nullptr) rtcReleaseScene(scene_);
  if (device_ != nullptr) rtcReleaseDevice(device_);
}

void EmbreeWorldScene::bounds(const RTCBoundsFunctionArguments* args) {
  const auto* self = static_cast<const EmbreeWorldScene*>(args->geometryUserPtr);
  const std::array<float, 6>& b = self->boxes_[args->primID];
  RTCBounds* out = args->bounds_o;
  out->lower_x = b[0];
  out->lower_y = b[1];
  out->lower_z = b[2];
  out->upper_x = b[3];
  out->upper_y = b[4];
  out->upper_z = b[5];
}

void EmbreeWorldScene::intersect(const RTCIntersectFunctionNArguments* args) {
  const auto* self = static_cast<const EmbreeWorldScene*>(args->geometryUserPtr);
  const auto* context = reinterpret_cast<const StreamContext*>(args->context);
  RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
  const int geom = self->static_geoms_[args->primID];
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned id = RTCRayN_id(rays, args->N, i);
    const double distance =
        self->hitDistance(geom, context->origin, context->directions[id].data());
    double& nearest = context->nearest[id];
    if (distance < 0.0 || (nearest >= 0.0 && distance >= nearest)) continue;
    nearest = distance;
    // Rounded up, so Embree never culls a box whose exact hit could still be nearer.
    float& tfar = RTCRayN_tfar(rays, args->N, i);
    tfar = std::min(tfar, roundedUp(distance));
    RTCHitN_geomID(hits, args->N, i) = args->geomID;
    RTCHitN_primID(hits, args->N, i) = args->primID;
    RTCHitN_instID(hits, args->N, i, 0) = context->embree.instID[0];
  }
}

double EmbreeWorldScene::hitDistance(int geom, const double* origin,
                                     const double* direction) const {
  switch (model_->geom_type[geom]) {
    case mjGEOM_MESH:
      return mj_rayMesh(model_, data_, geom, origin, direction);
    case mjGEOM_HFIELD:
      return mj_rayHfield(model_, data_, geom, origin, direction);
    default:
      return mju_rayGeom(data_->geom_xpos + 3 * geom, data_->geom_xmat + 9 * geom,
                         model_->geom_size + 3 * geom, origin, direction, model_->geom_type[geom]);
  }
}

size_t EmbreeWorldScene::testedOnEveryRay() const {
  size_t n = planes_.size();
  for (const MovingBody& b : moving_) n += b.geoms.size();
  return n;
}

bool EmbreeWorldScene::mayHit(const MovingBody& body, const double* origin, const double* direction,
                              double nearest) const {
  // |o + t v - c|^2 = r^2 for t: a t^2 + 2 b t + cc = 0.
  const Eigen::Map<const Eigen::Vector3d> o(origin), v(direction);
  const Eigen::Vector3d oc = o - Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * body.body);
  const double a = v.squaredNorm();
  const double b = v.dot(oc);
  const double cc = oc.squaredNorm() - body.radius * body.radius;
  const double discriminant = b * b - a * cc;
  if (discriminant < 0.0 || a <= 0.0) return false;
  const double root = std::sqrt(discriminant);
  if ((-b + root) / a < 0.0) return false;  // the sphere lies behind the origin
  return nearest < 0.0 || (-b - root) / a <= nearest;
}

double EmbreeWorldScene::alwaysTestedDistance(const double* origin, const double* direction) const {
  double nearest = -1.0;
  auto test = [&](int g) {
    const double d = hitDistance(g, origin, direction);
    if (d >= 0.0 && (nearest < 0.0 || d < nearest)) nearest = d;
  };
  for (int g : planes_) test(g);
  for (const MovingBody& body : moving_) {
    if (!mayHit(body, origin, direction, nearest)) continue;
    for (int g : body.geoms) test(g);
  }
  return nearest;
}

double EmbreeWorldScene::cast(const Eigen::Vector3d& origin,
                              const Eigen::Vector3d& direction) const {
  double out = -1.0;
  castRange(origin, &direction, 1, &out);
  return out;
}

void EmbreeWorldScene::castRange(const Eigen::Vector3d& origin, const Eigen::Vector3d* directions,
                                 size_t n, double* out) const {
  if (n == 0) return;
  for (size_t k = 0; k < n; ++k) {
    out[k] = alwaysTestedDistance(origin.data(), directions[k].data());
  }
  if (static_geoms_.empty()) return;
  std::vector<RTCRayHit> stream(n);
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d& v = directions[k];
    RTCRayHit& r = stream[k];
    r.ray.org_x = static_cast<float>(origin.x());
    r.ray.org_y = static_cast<float>(origin.y());
    r.ray.org_z = static_cast<float>(origin.z());
    r.ray.dir_x = static_cast<float>(v.x());
    r.ray.dir_y = static_cast<float>(v.y());
    r.ray.dir_z = static_cast<float>(v.z());
    r.ray.tnear = 0.0f;
    // A plane already hit bounds the search: nothing beyond it can be the first hit.
    r.ray.tfar = out[k] >= 0.0 ? roundedUp(out[k]) : std::numeric_limits<float>::infinity();
    r.ray.time = 0.0f;
    r.ray.mask = 0xFFFFFFFFu;
    r.ray.id = static_cast<unsigned>(k);
    r.ray.flags = 0;
    r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    r.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  }
  StreamContext context;
  rtcInitIntersectContext(&context.embree);
  // Incoherent (the default): the coherent mode culls a packet by the frustum of its rays,
  // which misses hits when direction components straddle zero (a level ring looking along
  // an axis).
  context.embree.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  context.origin = origin.data();
  context.directions = directions;
  context.nearest = out;
  rtcIntersect1M(scene_, &context.embree, stream.data(), static_cast<unsigned>(n),
                 sizeof(RTCRayHit));
}

}  // namespace slamsim::sensors
