#include "sensors_sim/Survey.h"

#include <set>

#include "config/ConfigNode.h"

namespace slamsim::sensors {
namespace {

Eigen::Vector3d readPoint(const config::ConfigNode& node) {
  return {node.requireDouble("x"), node.requireDouble("y"), node.requireDouble("z")};
}

}  // namespace

Survey Survey::load(const std::string& path) {
  const config::ConfigNode root = config::ConfigNode::loadFile(path, {});
  Survey survey;
  std::set<std::string> names;
  for (const config::ConfigNode& cp : root.requireSectionList("control_points")) {
    ControlPoint p{cp.requireString("name"), readPoint(cp)};
    if (!names.insert(p.name).second) cp.fail("name", "duplicate name '" + p.name + "'");
    cp.done();
    survey.control_points.push_back(p);
  }
  for (const config::ConfigNode& st : root.requireSectionList("stations")) {
    Station s{st.requireString("name"), readPoint(st), 0.0};
    s.zero_azimuth = st.getDouble("zero_azimuth", 0.0, config::Range::closed(-M_PI, 2 * M_PI));
    if (!names.insert(s.name).second) st.fail("name", "duplicate name '" + s.name + "'");
    st.done();
    survey.stations.push_back(s);
  }
  root.done();
  return survey;
}

const Survey::Station* Survey::station(const std::string& name) const {
  for (const Station& s : stations) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

}  // namespace slamsim::sensors
