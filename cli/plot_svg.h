// SVG charts for `seaprop plot`: small, dependency-free, deterministic text.
//
// A chart is a column of panels sharing the page width; each panel has its
// own axes (channels with different units do not share a y axis). A time
// series plot is one panel per channel with y against t; a study chart is one
// panel per metric with the summary value against the swept value, drawn
// with markers.
#pragma once

#include <string>
#include <vector>

namespace seaprop::cli {

struct PlotLine {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;   // same length as x; NaN values leave a gap
};

struct PlotPanel {
  std::string title;       // e.g. "thrust"
  std::string x_label;     // e.g. "t [s]"
  std::string y_label;     // e.g. "N"
  std::vector<PlotLine> lines;
  bool markers = false;    // draw a dot at every point (study charts)
};

struct PlotOptions {
  std::string title;
  int width_px = 900;
  int panel_height_px = 240;
};

// Renders the panels as one SVG document. Empty panels get a "no data" note.
std::string render_svg(const std::vector<PlotPanel>& panels, const PlotOptions& options);

// "Nice" axis ticks covering [lo, hi]: about `target` round values (1, 2, 5 × 10^k).
std::vector<double> nice_ticks(double lo, double hi, int target);

}  // namespace seaprop::cli
