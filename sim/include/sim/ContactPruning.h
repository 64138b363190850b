#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <utility>
#include <vector>

namespace slamsim::sim {

// Body pairs of a compiled model whose geoms can never touch: MuJoCo's contype/conaffinity
// test fails for every pair of their geoms. MuJoCo 2.2.2 nevertheless walks every geom pair of
// two bodies whose bounding volumes overlap, and the bounding volume of a body that holds a
// room's walls spans the room: each roller would be paired with each wall on every step.
// Excluding these body pairs (<contact><exclude>) skips that work and changes no contact.
//
// Pairs are listed only when at least one body can move (static pairs are never tested) and
// both are named (an exclusion names its bodies); the world body is "world".
std::vector<std::pair<std::string, std::string>> neverTouchingBodyPairs(const mjModel* m);

// The pairs as an MJCF <contact> section of <exclude> elements (empty for no pairs).
std::string contactExclusionXml(const std::vector<std::pair<std::string, std::string>>& pairs);

}  // namespace slamsim::sim
