#include "cli/report_files.h"

#include <filesystem>
#include <fstream>

#include "cli/plot_svg.h"
#include "engine/report/validation_report.h"

namespace seaprop::cli {
namespace {

std::string render_figure(const report::ReportFigure& figure) {
  std::vector<PlotPanel> panels;
  for (const auto& p : figure.panels) {
    PlotPanel panel{p.title, p.x_label, p.y_label, {}, p.markers};
    for (const auto& l : p.lines) panel.lines.push_back({l.label, l.x, l.y});
    panels.push_back(std::move(panel));
  }
  PlotOptions options;
  options.title = figure.title;
  options.panel_height_px = 260;
  return render_svg(panels, options);
}

Status write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  return out ? Status::ok() : Status::internal(path + ": cannot write");
}

}  // namespace

Status write_report_files(const report::ValidationReport& report, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Status::internal(dir + ": cannot create: " + ec.message());
  for (const auto& figure : report.figures)
    RETURN_IF_ERROR(write_text(dir + "/" + figure.file, render_figure(figure)));
  return write_text(dir + "/README.md", report::render_markdown(report));
}

}  // namespace seaprop::cli
