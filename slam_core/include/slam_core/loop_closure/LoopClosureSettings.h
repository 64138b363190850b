#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "config/ConfigNode.h"

namespace slamsim::core {

// Loop-closure search (slam.loop_closure of the graph pipeline). `threshold` and
// `search_radius` are the two parameters the loop-closure research studies.
struct LoopClosureSettings {
  double threshold = 0.55;  // minimum branch-and-bound score (mean point likelihood)
  // A submap is tried when its centre lies within search_radius (what a scan sees of it) plus
  // window_sigmas times the position uncertainty of its anchor relative to the query's node
  // (PathUncertainty: along the graph's least uncertain path); the search window is that many
  // sigmas of the same uncertainty in position and heading, between the floors and the caps.
  double search_radius = 6.0;  // m
  double window_sigmas = 3.0;
  double linear_window = 1.0;       // m, the smallest half-width of the translation search
  double angular_window = 0.3;      // rad, of the rotation search
  double max_linear_window = 4.0;   // m
  double max_angular_window = 1.2;  // rad
  // A search wider than the floors needs a clear winner: the best pose of the window with the
  // match's neighbourhood left out (ambiguity_linear in x and y, ambiguity_angular in yaw) must
  // score at least ambiguity_margin below it, or the place is ambiguous (a corridor of
  // look-alike doors, or one without features along its axis) and nothing is accepted.
  double ambiguity_margin = 0.03;
  double ambiguity_linear = 0.3;    // m
  double ambiguity_angular = 0.15;  // rad
  double max_range = 15.0;          // m, scan points farther away are left out of the search
  int every_keyframes = 1;          // a search at every n-th keyframe
  int max_candidates = 3;           // nearest submaps tried per search
  int min_keyframe_gap = 40;        // submaps this recent are the front end's, not loops
  bool verify = true;               // ICP refinement as a check (off: the search's pose stands)
  double max_refinement = 0.3;      // m, ICP may move the search's pose by at most this
  double sigma_translation = 0.05;  // m, a closure's measurement noise
  double sigma_rotation = 0.01;     // rad
  std::string loss = "cauchy";      // robust loss on closures only: cauchy | huber | none
  double loss_scale = 2.7955;       // in sigmas (the 95 % chi-square bound of 3 dof)

  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f("threshold", threshold, Range::closed(0.0, 1.0));
    f("search_radius", search_radius, Range::positive());
    f("window_sigmas", window_sigmas, Range::positive());
    f("linear_window", linear_window, Range::positive());
    f("angular_window", angular_window, Range::closed(0.0, M_PI));
    f("max_linear_window", max_linear_window, Range::positive());
    f("max_angular_window", max_angular_window, Range::closed(0.0, M_PI));
    f("ambiguity_margin", ambiguity_margin, Range::closed(0.0, 1.0));
    f("ambiguity_linear", ambiguity_linear, Range::nonNegative());
    f("ambiguity_angular", ambiguity_angular, Range::closed(0.0, M_PI));
    f("max_range", max_range, Range::positive());
    f("every_keyframes", every_keyframes, Range::closed(1, 1000));
    f("max_candidates", max_candidates, Range::closed(1, 100));
    f("min_keyframe_gap", min_keyframe_gap, Range::closed(1, 100000));
    f("verify", verify);
    f("max_refinement", max_refinement, Range::positive());
    f("sigma_translation", sigma_translation, Range::positive());
    f("sigma_rotation", sigma_rotation, Range::positive());
    f("loss", loss, std::vector<std::string>{"cauchy", "huber", "none"});
    f("loss_scale", loss_scale, Range::positive());
  }
};

}  // namespace slamsim::core
