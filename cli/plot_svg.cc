#include "cli/plot_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace seaprop::cli {
namespace {

// Okabe–Ito colour-blind safe palette.
constexpr const char* kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"};
constexpr int kMarginLeft = 70, kMarginRight = 20, kMarginTop = 28, kMarginBottom = 40, kTitleHeight = 30;

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string fmt(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) { lo = std::min(lo, v); hi = std::max(hi, v); }
  }
  bool empty() const { return !(lo <= hi); }
  void widen() {  // a flat signal still needs a visible axis
    if (empty()) { lo = 0; hi = 1; }
    else if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) { lo -= 0.5 * std::max(1.0, std::abs(lo)) * 0.1; hi += 0.5 * std::max(1.0, std::abs(hi)) * 0.1; }
  }
};

struct Frame {
  double x0, y0, w, h;   // plot area in px
  Range x, y;
  double px(double v) const { return x0 + (v - x.lo) / (x.hi - x.lo) * w; }
  double py(double v) const { return y0 + h - (v - y.lo) / (y.hi - y.lo) * h; }
};

void draw_axes(std::string& svg, const Frame& f, const PlotPanel& panel) {
  svg += "<rect x=\"" + fmt(f.x0) + "\" y=\"" + fmt(f.y0) + "\" width=\"" + fmt(f.w) + "\" height=\"" + fmt(f.h) +
         "\" fill=\"none\" stroke=\"#444\"/>\n";
  for (double t : nice_ticks(f.x.lo, f.x.hi, 8)) {
    const double x = f.px(t);
    svg += "<line x1=\"" + fmt(x) + "\" y1=\"" + fmt(f.y0) + "\" x2=\"" + fmt(x) + "\" y2=\"" + fmt(f.y0 + f.h) +
           "\" stroke=\"#ddd\"/><text x=\"" + fmt(x) + "\" y=\"" + fmt(f.y0 + f.h + 14) +
           "\" text-anchor=\"middle\">" + fmt(t) + "</text>\n";
  }
  for (double t : nice_ticks(f.y.lo, f.y.hi, 5)) {
    const double y = f.py(t);
    svg += "<line x1=\"" + fmt(f.x0) + "\" y1=\"" + fmt(y) + "\" x2=\"" + fmt(f.x0 + f.w) + "\" y2=\"" + fmt(y) +
           "\" stroke=\"#ddd\"/><text x=\"" + fmt(f.x0 - 6) + "\" y=\"" + fmt(y + 4) +
           "\" text-anchor=\"end\">" + fmt(t) + "</text>\n";
  }
  svg += "<text x=\"" + fmt(f.x0) + "\" y=\"" + fmt(f.y0 - 8) + "\" font-weight=\"bold\">" + escape(panel.title) +
         (panel.y_label.empty() ? "" : " [" + escape(panel.y_label) + "]") + "</text>\n";
  svg += "<text x=\"" + fmt(f.x0 + f.w / 2) + "\" y=\"" + fmt(f.y0 + f.h + 32) + "\" text-anchor=\"middle\">" +
         escape(panel.x_label) + "</text>\n";
}

void draw_line(std::string& svg, const Frame& f, const PlotLine& line, const char* colour, bool markers) {
  std::string path;
  bool pen_down = false;
  const std::size_t n = std::min(line.x.size(), line.y.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(line.x[i]) || !std::isfinite(line.y[i])) { pen_down = false; continue; }
    path += (pen_down ? "L" : "M") + fmt(f.px(line.x[i])) + "," + fmt(f.py(line.y[i]));
    pen_down = true;
    if (markers)
      svg += "<circle cx=\"" + fmt(f.px(line.x[i])) + "\" cy=\"" + fmt(f.py(line.y[i])) + "\" r=\"3.5\" fill=\"" +
             colour + "\"/>\n";
  }
  if (!path.empty())
    svg += "<path d=\"" + path + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.4\"/>\n";
}

void draw_panel(std::string& svg, const PlotPanel& panel, double top, const PlotOptions& options) {
  Frame f{kMarginLeft, top + kMarginTop, double(options.width_px - kMarginLeft - kMarginRight),
          double(options.panel_height_px - kMarginTop - kMarginBottom), {}, {}};
  for (const auto& line : panel.lines) {
    for (double v : line.x) f.x.add(v);
    for (double v : line.y) f.y.add(v);
  }
  const bool no_data = f.x.empty() || f.y.empty();
  f.x.widen();
  f.y.widen();
  draw_axes(svg, f, panel);
  if (no_data) {
    svg += "<text x=\"" + fmt(f.x0 + f.w / 2) + "\" y=\"" + fmt(f.y0 + f.h / 2) +
           "\" text-anchor=\"middle\" fill=\"#888\">no data</text>\n";
    return;
  }
  for (std::size_t i = 0; i < panel.lines.size(); ++i) {
    const char* colour = kColours[i % std::size(kColours)];
    draw_line(svg, f, panel.lines[i], colour, panel.markers);
    if (panel.lines.size() > 1)
      svg += "<text x=\"" + fmt(f.x0 + f.w - 4) + "\" y=\"" + fmt(f.y0 + 14 + 14 * double(i)) +
             "\" text-anchor=\"end\" fill=\"" + colour + "\">" + escape(panel.lines[i].label) + "</text>\n";
  }
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || target < 1 || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  for (double t = std::ceil(lo / step) * step; t <= hi + step * 1e-9; t += step)
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  return ticks;
}

std::string render_svg(const std::vector<PlotPanel>& panels, const PlotOptions& options) {
  const int height = kTitleHeight + options.panel_height_px * static_cast<int>(std::max<std::size_t>(1, panels.size()));
  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                    std::to_string(options.width_px) + "\" height=\"" + std::to_string(height) +
                    "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + std::to_string(options.width_px / 2) + "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">" +
         escape(options.title) + "</text>\n";
  for (std::size_t i = 0; i < panels.size(); ++i)
    draw_panel(svg, panels[i], kTitleHeight + double(i) * options.panel_height_px, options);
  return svg + "</svg>\n";
}

}  // namespace seaprop::cli
