#include "sensors_sim/RayVisibleGeoms.h"

#include <algorithm>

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

}  // namespace slamsim::sensors
