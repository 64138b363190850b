#pragma once

#include <cstdint>
#include <vector>

namespace slamsim::core {

// Pinhole intrinsics of a camera image (pixels).
struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;

  template <class Self, class Visit>
  static void fields(Self& s, Visit& visit) {
    visit(s.width);
    visit(s.height);
    visit(s.fx);
    visit(s.fy);
    visit(s.cx);
    visit(s.cy);
  }
};

// One RGB-D frame, row 0 at the top. Depth is metric z along the optical axis in millimetres;
// 0 means no measurement (out of range or a hole).
struct RgbdFrame {
  // The kind's name in files and messages, its description, and its SLAM input log tag.
  static constexpr const char* kKindName = "rgbd";
  static constexpr const char* kKindDescription = "RGB-D frames";
  static constexpr char kLogTag = 'R';
  double time = 0.0;
  CameraIntrinsics intrinsics;
  std::vector<std::uint8_t> rgb;     // width * height * 3
  std::vector<std::uint16_t> depth;  // width * height, mm

  // When it was measured.
  double stamp() const { return time; }

  // Every member, in the order the SLAM input log stores them.
  template <class Self, class Visit>
  static void fields(Self& s, Visit& visit) {
    visit(s.time);
    visit(s.intrinsics);
    visit(s.rgb);
    visit(s.depth);
  }
};

}  // namespace slamsim::core
