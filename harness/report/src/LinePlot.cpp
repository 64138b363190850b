#include "harness/report/LinePlot.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "slam_core/io/PngImage.h"

namespace slamsim::harness {
namespace {

// RGB, as the canvas goes to encodePngRgb8 unconverted. Matplotlib's tab10 without its grey
// (reads as grid or axes) and olive (too pale on white).
const cv::Scalar kColours[] = {{31, 119, 180},  {255, 127, 14}, {44, 160, 44},   {214, 39, 40},
                               {148, 103, 189}, {140, 86, 75},  {227, 119, 194}, {23, 190, 207}};
constexpr int kColourCount = 8;
const cv::Scalar kBlack(0, 0, 0), kWhite(255, 255, 255), kGrid(228, 228, 228),
    kLegendBorder(160, 160, 160);

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTickFont = 0.4, kLabelFont = 0.45, kTitleFont = 0.55;
// Margins around the plot box, px: the left one holds the rotated y label and tick labels of
// up to about eight characters.
constexpr int kLeft = 90, kRight = 16, kTopTitled = 36, kTopUntitled = 14, kBottom = 46;
constexpr int kXTickSpacing = 90, kYTickSpacing = 45;  // px per tick at most
constexpr double kMarkerRadius = 4.0;                  // px
constexpr int kCapHalfWidth = 4;                       // px
constexpr int kShift = 4;  // OpenCV fractional bits: data lines and markers at 1/16 px

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  bool empty() const { return lo > hi; }
  void include(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

struct Tick {
  double value;
  std::string label;  // empty: a tick mark alone (crowded categories)
};

bool finitePoint(const PlotSeries& s, size_t i) {
  return std::isfinite(s.x[i]) && std::isfinite(s.y[i]);
}

// The finite points' extent; error bars count only where their point is drawn.
std::pair<Range, Range> dataRanges(const std::vector<PlotSeries>& series) {
  Range x, y;
  for (const PlotSeries& s : series) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!finitePoint(s, i)) continue;
      x.include(s.x[i]);
      y.include(s.y[i]);
      if (!s.y_low.empty()) y.include(s.y_low[i]);
      if (!s.y_high.empty()) y.include(s.y_high[i]);
    }
  }
  return {x, y};
}

// A 5 % margin keeps markers off the box. A single value gets a span around it. With
// from_zero the zero side is not padded, so a bar-like plot starts at its axis.
Range paddedRange(const Range& data, bool from_zero) {
  if (data.empty()) return {0.0, 1.0};
  Range r = data;
  if (from_zero) r.include(0.0);
  const double span = r.hi - r.lo;
  const double pad = span > 0.0 ? 0.05 * span : (r.lo != 0.0 ? 0.1 * std::abs(r.lo) : 1.0);
  r.lo -= pad;
  r.hi += pad;
  if (from_zero && data.lo >= 0.0) r.lo = 0.0;
  if (from_zero && data.hi <= 0.0 && r.lo < 0.0) r.hi = 0.0;
  return r;
}

// Widens the range with more data units per pixel kept, the other grows around its centre.
void equaliseScales(Range& x, Range& y, int width_px, int height_px) {
  const double sx = (x.hi - x.lo) / width_px, sy = (y.hi - y.lo) / height_px;
  Range& narrow = sx < sy ? x : y;
  const double half = 0.5 * std::max(sx, sy) * (sx < sy ? width_px : height_px);
  const double centre = 0.5 * (narrow.lo + narrow.hi);
  narrow = {centre - half, centre + half};
}

// A step as mantissa (1, 2, 5) times a power of ten, so a tick k * step can be computed from
// integers and one exact power of ten: 3 * 0.2 becomes 6 / 10 = 0.6, not 0.6000000000000001.
struct TickStep {
  int mantissa = 1;
  int exponent = 0;
  double value() const { return tick(1.0); }
  double tick(double k) const {
    return exponent >= 0 ? k * mantissa * std::pow(10.0, exponent)
                         : k * mantissa / std::pow(10.0, -exponent);
  }
  void grow() {
    if (mantissa == 5) ++exponent;
    mantissa = mantissa == 1 ? 2 : mantissa == 2 ? 5 : 1;
  }
};

constexpr double kSlack = 1e-9;  // in steps: ticks at the range's ends survive rounding

double firstMultiple(double lo, double step) { return std::ceil(lo / step - kSlack); }
double lastMultiple(double hi, double step) { return std::floor(hi / step + kSlack); }

TickStep tickStep(double lo, double hi, int max_ticks) {
  max_ticks = std::max(max_ticks, 2);
  const double raw = (hi - lo) / (max_ticks - 1);
  TickStep s{1, static_cast<int>(std::floor(std::log10(raw)))};
  while (s.value() < raw * (1.0 - kSlack) ||
         lastMultiple(hi, s.value()) - firstMultiple(lo, s.value()) + 1 > max_ticks) {
    s.grow();
  }
  return s;
}

std::vector<Tick> numericTicks(double lo, double hi, int max_ticks) {
  const std::vector<double> values = niceTicks(lo, hi, max_ticks);
  const double step = values.size() > 1 ? values[1] - values[0] : hi - lo;
  std::vector<Tick> ticks;
  for (double v : values) ticks.push_back({v, tickLabel(v, step)});
  return ticks;
}

// Every category gets a mark; names are thinned to every k-th so they do not overlap.
std::vector<Tick> categoryTicks(const std::vector<std::string>& names, const PlotFrame& f) {
  int widest = 0;
  for (const std::string& n : names) {
    widest = std::max(widest, cv::getTextSize(n, kFont, kTickFont, 1, nullptr).width);
  }
  const double spacing = std::max(1e-9, f.pixelX(1.0) - f.pixelX(0.0));
  const int every = std::max(1, static_cast<int>(std::ceil((widest + 8) / spacing)));
  std::vector<Tick> ticks;
  for (size_t i = 0; i < names.size(); ++i) {
    ticks.push_back({static_cast<double>(i), i % every == 0 ? names[i] : std::string()});
  }
  return ticks;
}

cv::Point subpixel(double x, double y) {
  return {static_cast<int>(std::lround(x * (1 << kShift))),
          static_cast<int>(std::lround(y * (1 << kShift)))};
}

// Text with its anchor at x (align 0 = left end, 0.5 = centre, 1 = right end) and its
// vertical centre at y.
void drawText(cv::Mat& img, const std::string& text, double x, double y, double scale,
              double align) {
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, nullptr);
  const cv::Point origin(static_cast<int>(std::lround(x - align * size.width)),
                         static_cast<int>(std::lround(y + 0.5 * size.height)));
  cv::putText(img, text, origin, kFont, scale, kBlack, 1, cv::LINE_AA);
}

// OpenCV draws text horizontally only: draw into a strip, turn it, copy it in.
void drawVerticalText(cv::Mat& img, const std::string& text, int cx, int cy, double scale) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &baseline);
  cv::Mat strip(size.height + baseline + 4, size.width + 4, img.type(), kWhite);
  cv::putText(strip, text, {2, 2 + size.height}, kFont, scale, kBlack, 1, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Point corner(cx - turned.cols / 2, cy - turned.rows / 2);
  const cv::Rect dst = cv::Rect(corner, turned.size()) & cv::Rect(0, 0, img.cols, img.rows);
  if (!dst.empty()) turned(dst - corner).copyTo(img(dst));
}

// Shapes cycle within each round of colours so series stay apart in grey print, and shift by one
// per round so a reused colour comes with another shape.
int markerShape(int index) { return (index + index / kColourCount) % 4; }

void drawMarker(cv::Mat& img, double x, double y, int shape, const cv::Scalar& colour) {
  const double r = kMarkerRadius;
  if (shape == 0) {
    cv::circle(img, subpixel(x, y), static_cast<int>(r * (1 << kShift)), colour, cv::FILLED,
               cv::LINE_AA, kShift);
    return;
  }
  static const std::vector<std::vector<cv::Point2d>> kShapes = {
      {{-0.85, -0.85}, {0.85, -0.85}, {0.85, 0.85}, {-0.85, 0.85}},  // square
      {{0.0, -1.15}, {1.1, 0.8}, {-1.1, 0.8}},                       // triangle
      {{0.0, -1.25}, {1.25, 0.0}, {0.0, 1.25}, {-1.25, 0.0}}};       // diamond
  std::vector<cv::Point> corners;
  for (const cv::Point2d& p : kShapes[shape - 1])
    corners.push_back(subpixel(x + r * p.x, y + r * p.y));
  cv::fillConvexPoly(img, corners, colour, cv::LINE_AA, kShift);
}

// Into `inside`, the canvas within the axes box, so OpenCV clips data at the box and never
// paints over it. Error bars are axis-aligned and drawn on whole pixels without anti-aliasing,
// so they stay sharp.
void drawSeries(cv::Mat& inside, const PlotFrame& f, const PlotSeries& s, int index) {
  const cv::Scalar& colour = kColours[index % kColourCount];
  auto px = [&](size_t i) { return f.pixelX(s.x[i]) - (f.left + 1); };
  auto py = [&](double y) { return f.pixelY(y) - (f.top + 1); };
  for (size_t i = 0; i < s.x.size(); ++i) {
    if (!finitePoint(s, i)) continue;
    const int col = static_cast<int>(std::lround(px(i)));
    for (const std::vector<double>* end : {&s.y_low, &s.y_high}) {
      if (end->empty() || !std::isfinite((*end)[i])) continue;
      const int from = static_cast<int>(std::lround(py(s.y[i])));
      const int to = static_cast<int>(std::lround(py((*end)[i])));
      cv::line(inside, {col, from}, {col, to}, colour, 1, cv::LINE_8);
      cv::line(inside, {col - kCapHalfWidth, to}, {col + kCapHalfWidth, to}, colour, 1, cv::LINE_8);
    }
  }
  for (size_t i = 1; s.lines && i < s.x.size(); ++i) {
    if (!finitePoint(s, i - 1) || !finitePoint(s, i)) continue;  // a gap breaks the line
    cv::line(inside, subpixel(px(i - 1), py(s.y[i - 1])), subpixel(px(i), py(s.y[i])), colour, 2,
             cv::LINE_AA, kShift);
  }
  for (size_t i = 0; s.markers && i < s.x.size(); ++i) {
    if (finitePoint(s, i)) drawMarker(inside, px(i), py(s.y[i]), markerShape(index), colour);
  }
}

// Grid, box, ticks and text; before the series, which draw over the grid.
void drawAxes(cv::Mat& canvas, const PlotFrame& f, const PlotAxes& axes,
              const std::vector<Tick>& xt, const std::vector<Tick>& yt) {
  for (const Tick& t : xt) {
    const int px = static_cast<int>(std::lround(f.pixelX(t.value)));
    cv::line(canvas, {px, f.top}, {px, f.bottom}, kGrid, 1, cv::LINE_8);
    cv::line(canvas, {px, f.bottom}, {px, f.bottom + 5}, kBlack, 1, cv::LINE_8);
    drawText(canvas, t.label, px, f.bottom + 15, kTickFont, 0.5);
  }
  for (const Tick& t : yt) {
    const int py = static_cast<int>(std::lround(f.pixelY(t.value)));
    cv::line(canvas, {f.left, py}, {f.right, py}, kGrid, 1, cv::LINE_8);
    cv::line(canvas, {f.left - 5, py}, {f.left, py}, kBlack, 1, cv::LINE_8);
    drawText(canvas, t.label, f.left - 8, py, kTickFont, 1.0);
  }
  cv::rectangle(canvas, cv::Point(f.left, f.top), cv::Point(f.right, f.bottom), kBlack, 1,
                cv::LINE_8);
  drawText(canvas, axes.x_label, 0.5 * (f.left + f.right), canvas.rows - 12, kLabelFont, 0.5);
  drawVerticalText(canvas, axes.y_label, 14, (f.top + f.bottom) / 2, kLabelFont);
  // A long title shrinks to fit rather than run off the image.
  const int title_width = cv::getTextSize(axes.title, kFont, kTitleFont, 1, nullptr).width;
  const double title_scale =
      std::min(kTitleFont, kTitleFont * (canvas.cols - 16) / std::max(title_width, 1));
  drawText(canvas, axes.title, 0.5 * canvas.cols, 17, title_scale, 0.5);
}

// In the corner of the plot box that hides the fewest points (top right on a tie).
void drawLegend(cv::Mat& canvas, const PlotFrame& f, const std::vector<PlotSeries>& series) {
  constexpr int kRow = 18, kPad = 6, kSwatch = 26, kInset = 8;
  std::vector<int> entries;
  int text_w = 0;
  for (size_t i = 0; i < series.size(); ++i) {
    if (series[i].label.empty()) continue;
    entries.push_back(static_cast<int>(i));
    text_w = std::max(text_w, cv::getTextSize(series[i].label, kFont, kTickFont, 1, nullptr).width);
  }
  if (entries.empty()) return;
  const cv::Size size(2 * kPad + kSwatch + 6 + text_w,
                      2 * kPad + kRow * static_cast<int>(entries.size()));
  cv::Rect box;
  size_t fewest = std::numeric_limits<size_t>::max();
  for (int corner = 0; corner < 4; ++corner) {  // top right, top left, bottom right, bottom left
    const cv::Rect c({corner % 2 ? f.left + kInset : f.right - kInset - size.width,
                      corner < 2 ? f.top + kInset : f.bottom - kInset - size.height},
                     size);
    size_t hidden = 0;
    for (const PlotSeries& s : series) {
      for (size_t i = 0; i < s.x.size(); ++i) {
        hidden += finitePoint(s, i) && cv::Rect2d(c).contains({f.pixelX(s.x[i]), f.pixelY(s.y[i])});
      }
    }
    if (hidden < fewest) std::tie(fewest, box) = std::tie(hidden, c);
  }
  cv::rectangle(canvas, box, kWhite, cv::FILLED);
  cv::rectangle(canvas, box, kLegendBorder, 1, cv::LINE_8);
  for (size_t row = 0; row < entries.size(); ++row) {
    const PlotSeries& s = series[entries[row]];
    const cv::Scalar& colour = kColours[entries[row] % kColourCount];
    const double x0 = box.x + kPad, yc = box.y + kPad + kRow * (row + 0.5);
    if (s.lines) {
      cv::line(canvas, subpixel(x0, yc), subpixel(x0 + kSwatch, yc), colour, 2, cv::LINE_AA,
               kShift);
    }
    if (s.markers) drawMarker(canvas, x0 + 0.5 * kSwatch, yc, markerShape(entries[row]), colour);
    drawText(canvas, s.label, x0 + kSwatch + 6, yc, kTickFont, 0.0);
  }
}

}  // namespace

double PlotFrame::pixelX(double x) const {
  return left + (x - x_min) / (x_max - x_min) * (right - left);
}

double PlotFrame::pixelY(double y) const {
  return bottom - (y - y_min) / (y_max - y_min) * (bottom - top);
}

std::vector<double> niceTicks(double lo, double hi, int max_ticks) {
  if (lo > hi) std::swap(lo, hi);
  if (!std::isfinite(hi - lo)) return {};
  if (lo == hi) return {lo};
  const TickStep step = tickStep(lo, hi, max_ticks);
  std::vector<double> ticks;
  const double last = lastMultiple(hi, step.value());
  for (double k = firstMultiple(lo, step.value()); k <= last; ++k) ticks.push_back(step.tick(k));
  return ticks;
}

std::string tickLabel(double value, double step) {
  step = std::abs(step);
  if (!std::isfinite(value) || !std::isfinite(step) || step == 0.0) return std::to_string(value);
  if (std::abs(value) < 1e-6 * step) return "0";  // no "-0" or "1e-17" for a zero tick
  const int step_digit = static_cast<int>(std::floor(std::log10(step) + kSlack));
  char text[64];
  if (step_digit >= -6 && std::abs(value) < 1e7) {
    std::snprintf(text, sizeof text, "%.*f", std::max(0, -step_digit), value);
  } else {
    const int lead = static_cast<int>(std::floor(std::log10(std::max(std::abs(value), step))));
    std::snprintf(text, sizeof text, "%.*g", std::max(1, lead - step_digit + 1), value);
  }
  return text;
}

LinePlot::LinePlot(PlotAxes axes) : axes_(std::move(axes)) {}

void LinePlot::add(PlotSeries series) {
  const size_t n = series.y.size();
  if (series.x.size() != n || (!series.y_low.empty() && series.y_low.size() != n) ||
      (!series.y_high.empty() && series.y_high.size() != n)) {
    throw std::invalid_argument("plot series '" + series.label +
                                "': x, y, y_low and y_high differ in length");
  }
  series_.push_back(std::move(series));
}

PlotFrame LinePlot::frame(int width, int height) const {
  if (width < 200 || height < 150) {
    throw std::invalid_argument("plot size " + std::to_string(width) + " x " +
                                std::to_string(height) + " px is below 200 x 150");
  }
  const int top = axes_.title.empty() ? kTopUntitled : kTopTitled;
  const int right = width - 1 - kRight, bottom = height - 1 - kBottom;
  const auto [data_x, data_y] = dataRanges(series_);
  const double categories = static_cast<double>(axes_.x_categories.size());
  Range x = categories > 0 ? Range{-0.5, categories - 0.5} : paddedRange(data_x, false);
  Range y = paddedRange(data_y, axes_.y_from_zero);
  if (axes_.equal_aspect) equaliseScales(x, y, right - kLeft, bottom - top);
  return {x.lo, x.hi, y.lo, y.hi, kLeft, top, right, bottom};
}

std::string LinePlot::renderPng(int width, int height) const {
  const PlotFrame f = frame(width, height);
  const std::vector<Tick> xt =
      axes_.x_categories.empty()
          ? numericTicks(f.x_min, f.x_max, std::max(2, (f.right - f.left) / kXTickSpacing))
          : categoryTicks(axes_.x_categories, f);
  const std::vector<Tick> yt =
      numericTicks(f.y_min, f.y_max, std::max(2, (f.bottom - f.top) / kYTickSpacing));
  cv::Mat canvas(height, width, CV_8UC3, kWhite);
  drawAxes(canvas, f, axes_, xt, yt);
  cv::Mat inside =
      canvas(cv::Rect(f.left + 1, f.top + 1, f.right - f.left - 1, f.bottom - f.top - 1));
  for (size_t i = 0; i < series_.size(); ++i)
    drawSeries(inside, f, series_[i], static_cast<int>(i));
  drawLegend(canvas, f, series_);
  return core::encodePngRgb8(
      width, height, std::vector<std::uint8_t>(canvas.data, canvas.data + canvas.total() * 3));
}

}  // namespace slamsim::harness
