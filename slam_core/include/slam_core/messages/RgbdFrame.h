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
};

// One RGB-D frame, row 0 at the top. Depth is metric z along the optical axis in millimetres;
// 0 means no measurement (out of range or a hole).
struct RgbdFrame {
  double time = 0.0;
  CameraIntrinsics intrinsics;
  std::vector<std::uint8_t> rgb;     // width * height * 3
  std::vector<std::uint16_t> depth;  // width * height, mm
};

}  // namespace slamsim::core
