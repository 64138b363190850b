#include "sensors_sim/RayVisibleGeoms.h"

#include <algorithm>
#include <cmath>

#include "sim/Scene.h"

namespace slamsim::sensors {

bool rayVisible(const mjModel* m, int geom, const mjtByte groups[mjNGROUP]) {
  const int material = m->geom_matid[geom];
  if (material < 0 && m->geom_rgba[4 * geom + 3] == 0.0f) return false;
  if (material >= 0 && m->mat_rgba[4 * material + 3] == 0.0f) return false;
  const int type = m->geom_type[geom];
  if (type == mjGEOM_PLANE || type == mjGEOM_HFIELD) return true;
  const int group = std::clamp(m->geom_group[geom], 0, mjNGROUP - 1);
  return groups[group] != 0;
}

bool onMovingBody(const mjModel* m, int geom) {
  for (int b = m->geom_bodyid[geom]; b > 0; b = m->body_parentid[b]) {
    if (m->body_jntnum[b] > 0 || m->body_mocapid[b] >= 0) return true;
  }
  return false;
}

void rayCasterGroups(mjtByte groups[mjNGROUP]) {
  for (int g = 0; g < mjNGROUP; ++g) groups[g] = g == sim::kRobotGeomGroup ? 0 : 1;
}

Eigen::Vector3d worldHalfExtents(const mjModel* m, const mjData* d, int geom) {
  const double* s = m->geom_size + 3 * geom;
  const double* r = d->geom_xmat + 9 * geom;  // row-major: world = R * local
  Eigen::Vector3d h;
  for (int i = 0; i < 3; ++i) {
    const double ax = std::abs(r[3 * i + 2]);  // the geom's z axis along world axis i
    switch (m->geom_type[geom]) {
      case mjGEOM_SPHERE:
        h[i] = s[0];
        break;
      case mjGEOM_BOX:
        h[i] = std::abs(r[3 * i]) * s[0] + std::abs(r[3 * i + 1]) * s[1] + ax * s[2];
        break;
      case mjGEOM_CYLINDER:
        h[i] = s[0] * std::sqrt(std::max(0.0, 1.0 - ax * ax)) + ax * s[1];
        break;
      case mjGEOM_CAPSULE:
        h[i] = s[0] + ax * s[1];
        break;
      case mjGEOM_ELLIPSOID:
        h[i] = std::hypot(r[3 * i] * s[0], r[3 * i + 1] * s[1], r[3 * i + 2] * s[2]);
        break;
      default:
        h[i] = m->geom_rbound[geom];
    }
  }
  return h;
}

}  // namespace slamsim::sensors
