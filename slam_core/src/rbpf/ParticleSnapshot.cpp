#include "slam_core/rbpf/ParticleSnapshot.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "slam_core/io/MapImage.h"
#include "slam_core/io/PngImage.h"

namespace slamsim::core {
namespace {

constexpr int kMaxSide = 800;         // px, the whole map's longest side at most
constexpr int kInsetSide = 400;       // px
constexpr double kInsetMetres = 2.0;  // m shown across the inset
constexpr int kTitleHeight = 24;      // px

const cv::Scalar kParticle(220, 30, 30), kBest(30, 60, 230), kFrame(60, 60, 60);

// Paints the map's cells that fall into the view: pixel (u, v) shows the world point
// `to_world(u, v)`.
template <class ToWorld>
void paintMap(cv::Mat& image, const cv::Rect& view, const OccupancyRaster& map, ToWorld to_world) {
  for (int v = 0; v < view.height; ++v) {
    for (int u = 0; u < view.width; ++u) {
      const auto [x, y] = to_world(u, v);
      const std::uint8_t g = mapCellShade(map.atPoint(x, y));
      image.at<cv::Vec3b>(view.y + v, view.x + u) = cv::Vec3b(g, g, g);
    }
  }
}

}  // namespace

std::string encodeParticleSnapshotPng(const OccupancyRaster& map,
                                      const std::vector<Pose2>& particles, size_t best,
                                      const std::string& caption) {
  const double width_m = std::max(1, map.width()) * map.resolution();
  const double height_m = std::max(1, map.height()) * map.resolution();
  const double scale = std::min(kMaxSide / width_m, kMaxSide / height_m);  // px per m
  const int map_w = std::max(kInsetSide, static_cast<int>(std::ceil(width_m * scale)));
  const int map_h = std::max(kInsetSide, static_cast<int>(std::ceil(height_m * scale)));
  cv::Mat image(map_h + kTitleHeight, map_w, CV_8UC3, cv::Scalar(205, 205, 205));
  const double x0 = map.originX(), y1 = map.originY() + height_m;
  const cv::Rect whole(0, kTitleHeight, map_w, map_h);
  paintMap(image, whole, map, [&](int u, int v) {
    return std::pair<double, double>{x0 + (u + 0.5) / scale, y1 - (v + 0.5) / scale};
  });
  const auto draw = [&](const cv::Rect& view, double px_per_m, double wx0, double wy1,
                        double tick) {
    for (size_t i = 0; i <= particles.size(); ++i) {
      // The best particle last, so that it is drawn on top.
      const size_t k = i < particles.size() ? (i == best ? particles.size() : i) : best;
      if (k >= particles.size()) continue;
      const Pose2& p = particles[k];
      const cv::Point2d at(view.x + (p.x - wx0) * px_per_m, view.y + (wy1 - p.y) * px_per_m);
      const cv::Point2d head(at.x + tick * std::cos(p.yaw), at.y - tick * std::sin(p.yaw));
      const cv::Scalar colour = k == best ? kBest : kParticle;
      cv::line(image, at, head, colour, 1, cv::LINE_AA);
      cv::circle(image, at, k == best ? 3 : 2, colour, cv::FILLED, cv::LINE_AA);
    }
  };
  draw(whole, scale, x0, y1, 8.0);

  double mx = 0.0, my = 0.0;
  for (const Pose2& p : particles) {
    mx += p.x / std::max<size_t>(1, particles.size());
    my += p.y / std::max<size_t>(1, particles.size());
  }
  const double inset_scale = kInsetSide / kInsetMetres;
  const double ix0 = mx - kInsetMetres / 2, iy1 = my + kInsetMetres / 2;
  const cv::Rect inset(0, kTitleHeight, kInsetSide, kInsetSide);
  paintMap(image, inset, map, [&](int u, int v) {
    return std::pair<double, double>{ix0 + (u + 0.5) / inset_scale, iy1 - (v + 0.5) / inset_scale};
  });
  draw(inset, inset_scale, ix0, iy1, 20.0);
  cv::rectangle(image, inset, kFrame, 2);
  cv::putText(image, "2 m x 2 m", cv::Point(6, kTitleHeight + kInsetSide - 8),
              cv::FONT_HERSHEY_SIMPLEX, 0.45, kFrame, 1, cv::LINE_AA);
  cv::rectangle(image, cv::Rect(0, 0, map_w, kTitleHeight), cv::Scalar(255, 255, 255), cv::FILLED);
  cv::putText(image, caption, cv::Point(6, 17), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0),
              1, cv::LINE_AA);

  std::vector<std::uint8_t> rgb(image.total() * 3);
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      const cv::Vec3b& px = image.at<cv::Vec3b>(r, c);  // drawn as RGB, not BGR
      std::copy(px.val, px.val + 3, &rgb[(static_cast<size_t>(r) * image.cols + c) * 3]);
    }
  }
  return encodePngRgb8(image.cols, image.rows, rgb);
}

}  // namespace slamsim::core
