#include "sim/ContactPruning.h"

namespace slamsim::sim {
namespace {

bool canTouch(const mjModel* m, int g1, int g2) {
  return (m->geom_contype[g1] & m->geom_conaffinity[g2]) ||
         (m->geom_contype[g2] & m->geom_conaffinity[g1]);
}

bool bodiesCanTouch(const mjModel* m, int b1, int b2) {
  const int a0 = m->body_geomadr[b1], an = a0 + m->body_geomnum[b1];
  const int c0 = m->body_geomadr[b2], cn = c0 + m->body_geomnum[b2];
  for (int a = a0; a < an; ++a) {
    for (int c = c0; c < cn; ++c) {
      if (canTouch(m, a, c)) return true;
    }
  }
  return false;
}

std::string bodyName(const mjModel* m, int body) {
  if (body == 0) return "world";
  const char* name = mj_id2name(m, mjOBJ_BODY, body);
  return name ? name : "";
}

}  // namespace

std::vector<std::pair<std::string, std::string>> neverTouchingBodyPairs(const mjModel* m) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (int b1 = 0; b1 < m->nbody; ++b1) {
    if (m->body_geomnum[b1] == 0) continue;
    const std::string n1 = bodyName(m, b1);
    if (n1.empty()) continue;
    for (int b2 = b1 + 1; b2 < m->nbody; ++b2) {
      if (m->body_geomnum[b2] == 0) continue;
      // Both welded to the world: MuJoCo never tests them against each other.
      if (m->body_weldid[b1] == 0 && m->body_weldid[b2] == 0) continue;
      if (bodiesCanTouch(m, b1, b2)) continue;
      const std::string n2 = bodyName(m, b2);
      if (!n2.empty()) pairs.emplace_back(n1, n2);
    }
  }
  return pairs;
}

std::string contactExclusionXml(const std::vector<std::pair<std::string, std::string>>& pairs) {
  if (pairs.empty()) return "";
  std::string xml = "  <contact>\n";
  for (const auto& [a, b] : pairs) {
    xml += "    <exclude body1=\"" + a + "\" body2=\"" + b + "\"/>\n";
  }
  return xml + "  </contact>\n";
}

}  // namespace slamsim::sim
