#pragma once

#include <string>
#include <vector>

namespace slamsim::harness {

// PNG line and scatter plots for sweep plots and run reports. Same inputs, same bytes.
// Text is drawn with OpenCV's Hershey font, which knows ASCII only: write "sigma", not "σ".

struct PlotSeries {
  std::string label;                  // legend entry; empty = no legend entry
  std::vector<double> x, y;           // same length; points with a NaN or inf are skipped
  std::vector<double> y_low, y_high;  // error bars: empty, or as long as y
  bool lines = true;                  // connect consecutive finite points
  bool markers = true;                // one marker per point
};

struct PlotAxes {
  std::string title;
  std::string x_label, y_label;           // with units, e.g. "range sigma (m)"
  bool equal_aspect = false;              // same data units per pixel on both axes
  std::vector<std::string> x_categories;  // non-empty: x are indices 0..n-1, ticks show names
  bool y_from_zero = false;               // include 0 in the y range
};

// Where a rendered plot puts its data: the data ranges shown and the plot box's pixel edges
// (pixel centres at whole numbers, rows downwards).
struct PlotFrame {
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  int left = 0, top = 0, right = 0, bottom = 0;
  double pixelX(double x) const;
  double pixelY(double y) const;
};

// The multiples of the smallest 1-2-5 step (..., 0.1, 0.2, 0.5, 1, 2, ...) that puts at most
// max_ticks (at least 2) of them in [lo, hi], computed so that they are the doubles nearest
// their decimal values. niceTicks(0, 1, 6) = {0, 0.2, 0.4, 0.6, 0.8, 1}.
std::vector<double> niceTicks(double lo, double hi, int max_ticks);
// A tick value printed with the decimals its tick step needs: tickLabel(0.1 + 0.2, 0.1) = "0.3".
std::string tickLabel(double value, double step);

class LinePlot {
 public:
  explicit LinePlot(PlotAxes axes);
  // Throws std::invalid_argument when the series' vectors differ in length.
  void add(PlotSeries series);
  // The layout renderPng(width, height) uses. Throws std::invalid_argument below 200 x 150 px.
  PlotFrame frame(int width, int height) const;
  std::string renderPng(int width = 800, int height = 500) const;  // PNG bytes, RGB 8 bit

 private:
  PlotAxes axes_;
  std::vector<PlotSeries> series_;
};

}  // namespace slamsim::harness
