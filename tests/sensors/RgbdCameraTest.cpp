#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "SensorTestSupport.h"
#include "sensors_sim/RgbdCamera.h"

namespace slamsim::sensors {
namespace {

// The camera's optical centre x in the world (it looks along +x at the wall x = 2.64).
double cameraX(const sim::Scene& scene) {
  const int cam = mj_name2id(scene.model(), mjOBJ_CAMERA, "rgbd");
  return scene.data()->cam_xpos[3 * cam];
}

// Metric depth statistics over the upper half of the image (the wall, never the floor).
void upperHalfStats(const core::RgbdFrame& f, double* mean_m, double* sigma_m, size_t* n) {
  std::vector<double> z;
  for (int r = 0; r < f.intrinsics.height / 2; ++r) {
    for (int c = 0; c < f.intrinsics.width; ++c) {
      const std::uint16_t mm = f.depth[r * f.intrinsics.width + c];
      if (mm > 0) z.push_back(mm / 1000.0);
    }
  }
  *mean_m = test::mean(z);
  *sigma_m = test::stddev(z);
  *n = z.size();
}

TEST(RgbdCameraTest, CentreDepthOfAWallAt2_5mIsExactWithinOneMillimetre) {
  sim::Scene scene = test::makeScene("wall");
  RgbdCamera camera({}, scene, 1);
  const core::RgbdFrame frame = camera.capture(0.0);
  const double expected = 2.64 - cameraX(scene);
  EXPECT_NEAR(expected, 2.5, 0.01);
  const int w = frame.intrinsics.width;
  const double centre = frame.depth[(frame.intrinsics.height / 2) * w + w / 2] / 1000.0;
  std::printf("centre depth %.4f m, geometry %.6f m\n", centre, expected);
  EXPECT_NEAR(centre, expected, 0.001);
  EXPECT_NEAR(camera.trueDepth()[(frame.intrinsics.height / 2) * w + w / 2], expected, 1e-4);
  // fx = fy = (H/2) / tan(fovy/2) with the robot camera's 45 degrees.
  EXPECT_NEAR(frame.intrinsics.fy, 240.0 / std::tan(22.5 * M_PI / 180.0), 1e-9);
  EXPECT_EQ(frame.rgb.size(), 640u * 480u * 3u);
}

TEST(RgbdCameraTest, DepthOnlyCameraCastsTheRenderedDepthWithoutOpenGl) {
  // From a corner of the wall world, so the image holds the wall, its edge, the floor and sky.
  sim::Scene scene = test::makeScene("wall", {0.5, 0.8, 0.5});
  RgbdCamera rendered({}, scene, 1);
  RgbdConfig depth_only;
  depth_only.color = false;
  RgbdCamera cast(depth_only, scene, 1);
  EXPECT_NE(cast.backend().find("ray casting"), std::string::npos);
  const core::RgbdFrame a = rendered.capture(0.0), b = cast.capture(0.0);
  EXPECT_TRUE(b.rgb.empty());
  ASSERT_EQ(a.depth.size(), b.depth.size());
  const std::vector<float>& za = rendered.trueDepth();
  const std::vector<float>& zb = cast.trueDepth();
  size_t both = 0, agree = 0, only_one = 0;
  for (size_t i = 0; i < za.size(); ++i) {
    if ((za[i] > 0.0f) != (zb[i] > 0.0f)) {
      ++only_one;
      continue;
    }
    if (za[i] <= 0.0f) continue;
    ++both;
    // Both are the depth of the pixel centre's ray (a multisampled render would be 3/8 px
    // off on the floor); the 24-bit depth buffer quantises z by about z^2 / (znear * 2^24).
    agree += std::abs(za[i] - zb[i]) <= 2e-4;
  }
  EXPECT_GT(both, za.size() / 2);
  EXPECT_GE(agree, both * 999 / 1000);
  // Pixels valid in one image only lie on silhouettes and the range limits.
  EXPECT_LT(only_one, za.size() / 200);
}

TEST(RgbdCameraTest, DepthSigmaGrowsWithTheSquareOfDepth) {
  for (const double start_x : {0.0, -1.5}) {  // wall at 2.5 m and 4.0 m
    sim::Scene scene = test::makeScene("wall", {start_x, 0.0, 0.0});
    RgbdConfig config;
    config.depth_sigma_b = 1.425e-3;
    RgbdCamera camera(config, scene, 7);
    const double z = 2.64 - cameraX(scene);
    double mean = 0, sigma = 0;
    size_t n = 0;
    upperHalfStats(camera.capture(0.0), &mean, &sigma, &n);
    const double expected = 1.425e-3 * z * z;
    // The uint16 millimetre rounding adds a uniform 1 mm step: variance 1/12 mm^2.
    const double with_rounding = std::sqrt(expected * expected + 1e-6 / 12.0);
    std::printf(
        "depth at z = %.4f m: sigma %.5f m (configured %.5f, with 1 mm rounding %.5f), "
        "mean error %.5f m, n = %zu\n",
        z, sigma, expected, with_rounding, mean - z, n);
    EXPECT_GT(n, 10000u);
    EXPECT_NEAR(sigma, with_rounding, 0.05 * with_rounding) << "at z = " << z;
    EXPECT_NEAR(mean, z, 0.002);
  }
}

TEST(RgbdCameraTest, HolesAtDepthEdgesAndGrazingAngles) {
  // Looking along the wall from its end: the floor is seen at grazing angles far away.
  sim::Scene scene = test::makeScene("wall");
  RgbdConfig config;
  config.grazing_angle_deg = 80.0;
  RgbdCamera camera(config, scene, 1);
  const core::RgbdFrame f = camera.capture(0.0);
  RgbdCamera plain({}, scene, 1);
  const core::RgbdFrame g = plain.capture(0.0);
  size_t holes = 0, valid_plain = 0;
  for (size_t i = 0; i < f.depth.size(); ++i) {
    holes += f.depth[i] == 0 && g.depth[i] > 0;
    valid_plain += g.depth[i] > 0;
  }
  EXPECT_GT(holes, 0u);               // the far floor near the horizon is grazing
  EXPECT_LT(holes, valid_plain / 4);  // the wall facing the camera is not
}

}  // namespace
}  // namespace slamsim::sensors
