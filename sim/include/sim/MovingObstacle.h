#pragma once

#include <array>
#include <string>
#include <vector>

#include "config/ConfigFields.h"

namespace slamsim::sim {

enum class ObstacleKind {
  kPerson,  // legs, torso and head: 0.5 m wide, 1.7 m tall
  kCart,    // one box of `size`
};

enum class PathMode {
  kLoop,         // after the last waypoint, straight back to the first and round again
  kBackAndForth  // after the last waypoint, back along the path to the first, and again
};

// A person or a cart that walks a path of waypoints at a constant speed, whatever the robot
// does: a kinematic (mocap) body that every sensor sees and nothing touches. Its pose is a
// function of simulated time alone (ObstaclePath), so runs stay deterministic.
struct MovingObstacle {
  std::string name;  // its key under `obstacles:`; the body is obstacle_<name>
  ObstacleKind kind = ObstacleKind::kPerson;
  std::vector<std::array<double, 2>> waypoints;  // m, world frame; at least two
  PathMode mode = PathMode::kBackAndForth;
  double speed = 1.0;                         // m/s along the path (a person walks at 1 to 1.5)
  double start_time = 0.0;                    // s; until then it stands at its start point
  double offset = 0.0;                        // m along the path where it stands at start_time
  double z = 0.0;                             // m, height of the floor it walks on
  std::array<double, 3> size{0.9, 0.6, 1.0};  // m, a cart's length, width and height

  // The keys of one entry of `obstacles:` after `kind`, which decides whether `size` exists.
  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f.choice("kind", kind, {{"person", ObstacleKind::kPerson}, {"cart", ObstacleKind::kCart}});
    f("waypoints", waypoints);
    f.choice("mode", mode,
             {{"loop", PathMode::kLoop}, {"back_and_forth", PathMode::kBackAndForth}});
    f("speed", speed, Range{0.0, 5.0, true, false});
    f("start_time", start_time, Range::closed(0.0, 86400.0));
    f("offset", offset, Range::closed(0.0, 1e6));
    f("z", z, Range::closed(-1e4, 1e4));
    if (kind == ObstacleKind::kCart) f("size", size, Range{0.0, 10.0, true, false});
  }
};

// What in the waypoints makes no path, or "": fewer than two, two in a row at the same place,
// or a loop whose last waypoint is its first (a loop closes by itself).
std::string pathProblem(const MovingObstacle& obstacle);

// Whether `name` can name an obstacle: letters, digits, '_' and '-' (it becomes MJCF names).
bool validObstacleName(const std::string& name);

// The name of the obstacle's mocap body in the composed scene.
std::string obstacleBodyName(const MovingObstacle& obstacle);

// A <worldbody> section with one mocap body per obstacle, placed at its pose at t = 0. Its geoms
// have contype and conaffinity 0, so no contact is ever made with them (the robot drives through
// a person's path unpushed), and sit in geom group 1, which the ray casters and cameras see.
std::string movingObstaclesXml(const std::vector<MovingObstacle>& obstacles);

// Geom group of every obstacle geom: seen by rays and renderers, apart from the world's (0).
constexpr int kObstacleGeomGroup = 1;

}  // namespace slamsim::sim
