// The large worlds' surveys agree with their MJCF: every control point is the site of the
// same name, lies on a geom face, and at least one total-station setup sees it; no setup
// stands inside a geom.
#include <gtest/gtest.h>

#include <string>

#include "TestPaths.h"
#include "sensors_sim/RayCaster.h"
#include "sensors_sim/Survey.h"
#include "sim/MujocoModel.h"

namespace slamsim::sensors {
namespace {

class WorldSurveyTest : public ::testing::TestWithParam<std::string> {};

TEST_P(WorldSurveyTest, ControlPointsAreTheMjcfSitesAndVisibleOnASurface) {
  const std::string world = GetParam();
  const sim::MujocoModel model = sim::MujocoModel::fromFile(slamsim::test::worldXml(world));
  const Survey survey =
      Survey::load(slamsim::test::sourceDir() + "/worlds/" + world + "/survey.yaml");
  const RayCaster rays(model.model(), model.data());
  ASSERT_GE(survey.control_points.size(), 4u);
  ASSERT_GE(survey.stations.size(), 2u);
  for (const Survey::ControlPoint& cp : survey.control_points) {
    const int site = mj_name2id(model.model(), mjOBJ_SITE, cp.name.c_str());
    ASSERT_GE(site, 0) << world << ": no site " << cp.name;
    const Eigen::Vector3d mjcf =
        Eigen::Map<const Eigen::Vector3d>(model.data()->site_xpos + 3 * site);
    EXPECT_LT((mjcf - cp.position).norm(), 1e-9) << world << " " << cp.name;
    // Seen from some setup: the ray to it ends on it (within 1 mm), not on something before.
    int seen_from = 0;
    for (const Survey::Station& s : survey.stations) {
      const Eigen::Vector3d delta = cp.position - s.position;
      const double hit = rays.cast(s.position, delta.normalized());
      seen_from += hit >= 0.0 && std::abs(hit - delta.norm()) < 1e-3;
    }
    EXPECT_GE(seen_from, 1) << world << " " << cp.name << " is hidden from every setup";
  }
  for (const Survey::Station& s : survey.stations) {
    // A point inside a geom would see its inside at once in some direction: look both ways
    // along each axis and require every hit (if any) to be clear of the instrument.
    for (int axis = 0; axis < 3; ++axis) {
      for (const double sign : {-1.0, 1.0}) {
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        d[axis] = sign;
        const double hit = rays.cast(s.position, d);
        EXPECT_TRUE(hit < 0.0 || hit > 0.2) << world << " " << s.name << " axis " << axis;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(LargeWorlds, WorldSurveyTest,
                         ::testing::Values("building_parking", "underground_parking", "flyover"));

}  // namespace
}  // namespace slamsim::sensors
