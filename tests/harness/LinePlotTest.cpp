// Line plots: tick values and labels, where data lands in the image, error bars, skipped
// points, categorical and equal-aspect axes, byte-stable output. Needs slam_core only.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/report/LinePlot.h"
#include "slam_core/io/PngImage.h"

namespace slamsim::harness {
namespace {

using Rgb = std::array<int, 3>;

// The first two colours of the cycle, as the .cpp defines them.
constexpr Rgb kFirstColour{31, 119, 180};
constexpr Rgb kSecondColour{255, 127, 14};
constexpr Rgb kWhite{255, 255, 255};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Rgb rgbAt(const core::DecodedPng& png, int x, int y) {
  const size_t at = (static_cast<size_t>(y) * png.width + x) * 3;
  return {png.samples[at], png.samples[at + 1], png.samples[at + 2]};
}

Rgb rgbAtData(const core::DecodedPng& png, const PlotFrame& f, double x, double y) {
  return rgbAt(png, static_cast<int>(std::lround(f.pixelX(x))),
               static_cast<int>(std::lround(f.pixelY(y))));
}

// Pixels of exactly `colour`; their mean position in `mean_x`, `mean_y`.
int countColour(const core::DecodedPng& png, const Rgb& colour, double* mean_x = nullptr,
                double* mean_y = nullptr) {
  int n = 0;
  double sx = 0.0, sy = 0.0;
  for (int y = 0; y < png.height; ++y) {
    for (int x = 0; x < png.width; ++x) {
      if (rgbAt(png, x, y) != colour) continue;
      ++n;
      sx += x;
      sy += y;
    }
  }
  if (mean_x != nullptr && n > 0) *mean_x = sx / n;
  if (mean_y != nullptr && n > 0) *mean_y = sy / n;
  return n;
}

PlotAxes titled(std::string title, std::string x_label, std::string y_label) {
  PlotAxes axes;
  axes.title = std::move(title);
  axes.x_label = std::move(x_label);
  axes.y_label = std::move(y_label);
  return axes;
}

PlotSeries series(std::vector<double> x, std::vector<double> y, std::string label = "") {
  PlotSeries s;
  s.label = std::move(label);
  s.x = std::move(x);
  s.y = std::move(y);
  return s;
}

TEST(NiceTicksTest, StepsOfOneTwoFiveAtExactDecimals) {
  EXPECT_EQ(niceTicks(0.0, 1.0, 6), (std::vector<double>{0.0, 0.2, 0.4, 0.6, 0.8, 1.0}));
  EXPECT_EQ(niceTicks(0.0, 10.0, 5), (std::vector<double>{0.0, 5.0, 10.0}));  // 2 gives 6
  EXPECT_EQ(niceTicks(-0.03, 0.97, 6), (std::vector<double>{0.0, 0.2, 0.4, 0.6, 0.8}));
  EXPECT_EQ(niceTicks(-250.0, 250.0, 6), (std::vector<double>{-200, -100, 0, 100, 200}));
  EXPECT_EQ(niceTicks(0.1, 0.3, 3), (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(niceTicks(1.0, 0.0, 3), (std::vector<double>{0.0, 0.5, 1.0}));  // ends swapped
}

TEST(NiceTicksTest, DegenerateAndNonFiniteRanges) {
  EXPECT_EQ(niceTicks(2.5, 2.5, 5), (std::vector<double>{2.5}));
  EXPECT_TRUE(niceTicks(0.0, kNaN, 5).empty());
  EXPECT_TRUE(niceTicks(-kInf, 1.0, 5).empty());
  EXPECT_EQ(niceTicks(0.0, 1.0, 0).size(), 2u);  // at least two ticks
}

TEST(NiceTicksTest, LabelsAreCompact) {
  EXPECT_EQ(tickLabel(0.1 + 0.2, 0.1), "0.3");
  EXPECT_EQ(tickLabel(-1e-17, 0.2), "0");
  EXPECT_EQ(tickLabel(2000.0, 500.0), "2000");
  EXPECT_EQ(tickLabel(-0.25, 0.05), "-0.25");
  EXPECT_EQ(tickLabel(3e-8, 1e-8), "3e-08");
  EXPECT_EQ(tickLabel(1.2e9, 1e8), "1.2e+09");
}

TEST(LinePlotTest, PngHasTheRequestedSizeAndAWhiteBackground) {
  LinePlot plot(titled("title", "x (m)", "y (m)"));
  plot.add(series({0, 1, 2}, {0, 1, 4}, "a"));
  const core::DecodedPng png = core::decodePng(plot.renderPng(640, 360));
  EXPECT_EQ(png.width, 640);
  EXPECT_EQ(png.height, 360);
  EXPECT_EQ(png.channels, 3);
  EXPECT_EQ(png.bit_depth, 8);
  EXPECT_EQ(rgbAt(png, 0, 0), kWhite);
  EXPECT_EQ(rgbAt(png, 639, 359), kWhite);
  EXPECT_THROW(plot.renderPng(100, 100), std::invalid_argument);
}

TEST(LinePlotTest, FrameShowsAllDataInsideThePlotBox) {
  LinePlot plot({});
  plot.add(series({-1, 3}, {10, 20}));
  const PlotFrame f = plot.frame(800, 500);
  EXPECT_LT(f.x_min, -1.0);
  EXPECT_GT(f.x_max, 3.0);
  EXPECT_LT(f.y_min, 10.0);
  EXPECT_GT(f.y_max, 20.0);
  EXPECT_DOUBLE_EQ(f.pixelX(f.x_min), f.left);
  EXPECT_DOUBLE_EQ(f.pixelX(f.x_max), f.right);
  EXPECT_DOUBLE_EQ(f.pixelY(f.y_min), f.bottom);  // rows downwards: y_max at the top
  EXPECT_DOUBLE_EQ(f.pixelY(f.y_max), f.top);
  EXPECT_GT(f.left, 0);
  EXPECT_LT(f.right, 799);
}

TEST(LinePlotTest, PointsLandWhereTheFrameSays) {
  LinePlot plot({});
  PlotSeries s = series({0, 1, 2, 3}, {0, 1, 4, 9});
  plot.add(s);
  const PlotFrame f = plot.frame(800, 500);
  const core::DecodedPng png = core::decodePng(plot.renderPng(800, 500));
  for (size_t i = 0; i < s.x.size(); ++i)
    EXPECT_EQ(rgbAtData(png, f, s.x[i], s.y[i]), kFirstColour);
  EXPECT_NE(rgbAtData(png, f, 3, 0), kFirstColour);  // far from the curve

  // One marker alone (the other series has the second colour): its pixels centre on the point,
  // which sits 5 % of the span inside the box's bottom left corner.
  LinePlot two({});
  s = series({2.0}, {1.0});
  s.lines = false;
  two.add(s);
  two.add(series({5.0}, {3.0}));
  const PlotFrame g = two.frame(800, 500);
  const core::DecodedPng png2 = core::decodePng(two.renderPng(800, 500));
  double mx = 0.0, my = 0.0;
  ASSERT_GT(countColour(png2, kFirstColour, &mx, &my), 0);
  EXPECT_NEAR(mx, g.left + (g.right - g.left) * 0.05 / 1.1, 1.0);
  EXPECT_NEAR(my, g.bottom - (g.bottom - g.top) * 0.05 / 1.1, 1.0);
}

TEST(LinePlotTest, ErrorBarsSpanLowToHighWithCaps) {
  auto render = [](bool with_bars, PlotFrame* f) {
    LinePlot plot({});
    PlotSeries s = series({1.0}, {1.0});
    if (with_bars) {
      s.y_low = {0.5};
      s.y_high = {1.5};
    }
    plot.add(s);
    PlotSeries range = series({1.0}, {0.5});  // same y range with and without bars
    range.markers = false;
    PlotSeries top = series({1.0}, {1.5});
    top.markers = false;
    plot.add(range);
    plot.add(top);
    *f = plot.frame(400, 300);
    return core::decodePng(plot.renderPng(400, 300));
  };
  PlotFrame f;
  const core::DecodedPng bars = render(true, &f);
  PlotFrame g;
  const core::DecodedPng none = render(false, &g);
  const int col = static_cast<int>(std::lround(f.pixelX(1.0)));
  for (double y : {0.6, 0.8, 1.2, 1.4}) {
    const int row = static_cast<int>(std::lround(f.pixelY(y)));
    EXPECT_EQ(rgbAt(bars, col, row), kFirstColour) << "y " << y;
    EXPECT_NE(rgbAt(none, col, row), kFirstColour) << "y " << y;
  }
  for (double end : {0.5, 1.5}) {  // caps
    const int row = static_cast<int>(std::lround(f.pixelY(end)));
    EXPECT_EQ(rgbAt(bars, col - 3, row), kFirstColour);
    EXPECT_EQ(rgbAt(bars, col + 3, row), kFirstColour);
    EXPECT_NE(rgbAt(bars, col - 10, row), kFirstColour);
  }
  const int beyond = static_cast<int>(std::lround(f.pixelY(1.5))) - 4;
  EXPECT_NE(rgbAt(bars, col, beyond), kFirstColour);
}

TEST(LinePlotTest, SameInputsGiveTheSameBytes) {
  auto make = [] {
    PlotAxes axes = titled("sweep", "range sigma (m)", "ATE (m)");
    axes.y_from_zero = true;
    LinePlot plot(axes);
    PlotSeries a = series({0.01, 0.02, 0.05}, {0.11, 0.13, 0.31}, "graph_slam");
    a.y_low = {0.1, 0.12, 0.25};
    a.y_high = {0.12, 0.15, 0.4};
    plot.add(a);
    plot.add(series({0.01, 0.02, 0.05}, {0.2, 0.22, 0.5}, "ekf_odometry"));
    return plot;
  };
  const LinePlot plot = make();
  const std::string first = plot.renderPng();
  EXPECT_EQ(first, plot.renderPng());
  EXPECT_EQ(first, make().renderPng());
  EXPECT_NE(first, make().renderPng(801, 500));
}

TEST(LinePlotTest, MismatchedLengthsThrow) {
  LinePlot plot({});
  EXPECT_THROW(plot.add(series({0, 1, 2}, {0, 1})), std::invalid_argument);
  PlotSeries s = series({0, 1}, {0, 1});
  s.y_low = {0};
  EXPECT_THROW(plot.add(s), std::invalid_argument);
  s.y_low = {};
  s.y_high = {0, 1, 2};
  EXPECT_THROW(plot.add(s), std::invalid_argument);
  s.y_high = {1, 2};
  EXPECT_NO_THROW(plot.add(s));
}

TEST(LinePlotTest, NonFinitePointsAreSkipped) {
  LinePlot plot(titled("gaps", "x", "y"));
  PlotSeries s = series({0, 1, 2, kNaN, 4}, {0, kNaN, 2, 3, kInf}, "some");
  s.y_high = {1, 2, kNaN, 4, 5};
  plot.add(s);
  plot.add(series({kNaN, kNaN}, {1e300, kNaN}, "none"));  // in the legend only
  const PlotFrame f = plot.frame(800, 500);
  EXPECT_LT(f.x_min, 0.0);  // from the finite points 0 and 2 alone
  EXPECT_GT(f.x_max, 2.0);
  EXPECT_LT(f.x_max, 2.5);
  EXPECT_GT(f.y_max, 2.0);
  EXPECT_LT(f.y_max, 2.5);
  core::DecodedPng png;
  ASSERT_NO_THROW(png = core::decodePng(plot.renderPng(800, 500)));
  EXPECT_EQ(rgbAtData(png, f, 2, 2), kFirstColour);
  EXPECT_GT(countColour(png, kSecondColour), 0);  // its legend swatch

  LinePlot empty({});
  empty.add(series({kNaN}, {kNaN}));
  EXPECT_NO_THROW(core::decodePng(empty.renderPng(300, 200)));
}

TEST(LinePlotTest, DegenerateRangesStillGiveAnAxis) {
  LinePlot plot({});
  plot.add(series({3.0}, {7.0}));
  const PlotFrame f = plot.frame(800, 500);
  EXPECT_LT(f.x_min, 3.0);
  EXPECT_GT(f.x_max, 3.0);
  EXPECT_LT(f.y_min, 7.0);
  EXPECT_GT(f.y_max, 7.0);
  EXPECT_GE(niceTicks(f.y_min, f.y_max, 8).size(), 2u);
  const core::DecodedPng png = core::decodePng(plot.renderPng(800, 500));
  EXPECT_EQ(rgbAtData(png, f, 3.0, 7.0), kFirstColour);

  PlotAxes from_zero;
  from_zero.y_from_zero = true;
  LinePlot zeros(from_zero);
  zeros.add(series({0, 1}, {0, 0}));
  const PlotFrame z = zeros.frame(800, 500);
  EXPECT_EQ(z.y_min, 0.0);
  EXPECT_GT(z.y_max, 0.0);
}

TEST(LinePlotTest, YFromZeroStartsTheAxisAtZero) {
  PlotAxes axes;
  axes.y_from_zero = true;
  LinePlot plot(axes);
  plot.add(series({0, 1}, {5, 6}));
  EXPECT_EQ(plot.frame(800, 500).y_min, 0.0);
  LinePlot negative(axes);
  negative.add(series({0, 1}, {-5, -6}));
  EXPECT_EQ(negative.frame(800, 500).y_max, 0.0);
}

TEST(LinePlotTest, CategoricalAxisPlacesIndicesAndNamesThem) {
  PlotAxes axes;
  axes.x_categories = {"ekf_odometry", "lidar_odometry", "graph_slam"};
  LinePlot plot(axes);
  PlotSeries s = series({0, 1, 2}, {0.3, 0.2, 0.1});
  s.lines = false;
  plot.add(s);
  const PlotFrame f = plot.frame(800, 500);
  EXPECT_DOUBLE_EQ(f.x_min, -0.5);
  EXPECT_DOUBLE_EQ(f.x_max, 2.5);
  const core::DecodedPng png = core::decodePng(plot.renderPng(800, 500));
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(rgbAtData(png, f, i, s.y[i]), kFirstColour);
    // Some dark text in the tick label band below each category.
    int dark = 0;
    const int cx = static_cast<int>(std::lround(f.pixelX(i)));
    for (int y = f.bottom + 8; y < f.bottom + 24; ++y) {
      for (int x = cx - 20; x <= cx + 20; ++x) dark += rgbAt(png, x, y)[0] < 128;
    }
    EXPECT_GT(dark, 10) << "category " << i;
  }
}

TEST(LinePlotTest, EqualAspectGivesBothAxesOneScale) {
  PlotAxes axes;
  axes.equal_aspect = true;
  LinePlot plot(axes);
  plot.add(series({0, 10}, {0, 1}));  // wide data: y range grows
  const PlotFrame f = plot.frame(800, 500);
  const double x_scale = (f.x_max - f.x_min) / (f.right - f.left);
  const double y_scale = (f.y_max - f.y_min) / (f.bottom - f.top);
  EXPECT_NEAR(x_scale, y_scale, 1e-12 * x_scale);
  EXPECT_NEAR(f.pixelX(1.0) - f.pixelX(0.0), f.pixelY(0.0) - f.pixelY(1.0), 1e-9);
  EXPECT_LT(f.x_min, 0.0);
  EXPECT_GT(f.x_max, 10.0);
  EXPECT_NEAR(0.5 * (f.y_min + f.y_max), 0.5, 1e-12);  // grown about its centre

  LinePlot tall(axes);
  tall.add(series({0, 1}, {0, 10}));  // tall data: x range grows
  const PlotFrame t = tall.frame(800, 500);
  EXPECT_NEAR((t.x_max - t.x_min) / (t.right - t.left), (t.y_max - t.y_min) / (t.bottom - t.top),
              1e-12);
  EXPECT_GT(t.x_max - t.x_min, 10.0);

  LinePlot free({});
  free.add(series({0, 10}, {0, 1}));
  const PlotFrame u = free.frame(800, 500);
  EXPECT_GT((u.x_max - u.x_min) / (u.right - u.left), 2 * (u.y_max - u.y_min) / (u.bottom - u.top));
}

}  // namespace
}  // namespace slamsim::harness
