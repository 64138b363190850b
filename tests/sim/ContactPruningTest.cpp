// Body pairs whose geoms can never touch, on a fixture with a known answer, and the promise
// behind excluding them: the robot moves exactly as without the exclusions.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "TestPaths.h"
#include "sim/ContactPruning.h"
#include "sim/MecanumDrive.h"
#include "sim/MujocoModel.h"
#include "sim/Scene.h"

namespace slamsim::sim {
namespace {

using Pairs = std::vector<std::pair<std::string, std::string>>;

// The world's floor carries rollers (bit 1); walls meet chassis (bit 2); the chassis and its
// wheel never meet each other; an unnamed static body and a geom-less body are ignored.
const char* kFixtureXml = R"(<mujoco>
  <worldbody>
    <geom type="plane" size="5 5 0.1" contype="1" conaffinity="1"/>
    <body name="walls">
      <geom type="box" pos="2 0 0.5" size="0.1 2 0.5" contype="2" conaffinity="2"/>
      <geom type="box" pos="-2 0 0.5" size="0.1 2 0.5" contype="2" conaffinity="2"/>
    </body>
    <body pos="0 3 0.5">
      <geom type="box" size="0.2 0.2 0.2" contype="2" conaffinity="2"/>
    </body>
    <body name="chassis" pos="0 0 0.3">
      <freejoint/>
      <geom type="box" size="0.2 0.1 0.05" contype="2" conaffinity="0"/>
      <body name="wheel" pos="0.1 0.12 -0.1">
        <joint type="hinge" axis="0 1 0"/>
        <geom type="sphere" size="0.05" contype="1" conaffinity="0"/>
      </body>
      <body name="marker" pos="0 0 0.1"/>
    </body>
  </worldbody>
</mujoco>)";

TEST(ContactPruningTest, ListsExactlyThePairsNoGeomPairCanJoin) {
  const MujocoModel model = MujocoModel::fromXmlString(kFixtureXml);
  Pairs pairs = neverTouchingBodyPairs(model.model());
  std::sort(pairs.begin(), pairs.end());
  // world-wheel (floor and roller) and walls-chassis can touch; walls-world are both static.
  const Pairs expected{{"chassis", "wheel"}, {"walls", "wheel"}, {"world", "chassis"}};
  EXPECT_EQ(pairs, expected);
}

TEST(ContactPruningTest, ExclusionXmlNamesEachPairOnce) {
  EXPECT_EQ(contactExclusionXml({}), "");
  EXPECT_EQ(contactExclusionXml({{"a", "b"}, {"c", "d"}}),
            "  <contact>\n    <exclude body1=\"a\" body2=\"b\"/>\n"
            "    <exclude body1=\"c\" body2=\"d\"/>\n  </contact>\n");
}

// The robot's trajectory over 2 s of driving in the living room, step by step.
std::vector<double> drive(bool prune) {
  const RobotDescription robot = RobotDescription::load(test::robotYaml());
  PhysicsSettings physics;
  physics.prune_contact_pairs = prune;
  Scene scene = Scene::create(test::worldXml("living_room"), robot, {1.0, 1.2, 0.3}, physics);
  MecanumDrive drive(scene);
  std::vector<double> trajectory;
  for (int step = 0; step < 1000; ++step) {
    drive.command({0.3, step < 500 ? 0.1 : -0.1, 0.2});
    scene.step();
    const mjData* d = scene.data();
    trajectory.insert(trajectory.end(), d->qpos, d->qpos + scene.model()->nq);
    trajectory.push_back(d->ncon);
  }
  return trajectory;
}

TEST(ContactPruningTest, PruningChangesNoContactAndNoMotion) {
  const RobotDescription robot = RobotDescription::load(test::robotYaml());
  PhysicsSettings physics;
  const Scene pruned =
      Scene::create(test::worldXml("living_room"), robot, {1.0, 1.2, 0.3}, physics);
  // Every roller body is kept from the walls, the chassis is not.
  EXPECT_GT(pruned.model()->nexclude, 36);
  EXPECT_EQ(drive(true), drive(false));
}

}  // namespace
}  // namespace slamsim::sim
