// seaprop plot: an SVG of a run's channels against time, or of a study's
// metric against the swept value.
#if defined(SEAPROP_WITH_CLIENT)
#include <algorithm>
#include <fstream>
#include <iostream>

#include "cli/command_help.h"
#include "cli/command_registry.h"
#include "cli/plot_svg.h"
#include "cli/remote_common.h"
#include "cli/series_request.h"

namespace seaprop::cli {
namespace {

std::vector<PlotPanel> series_panels(const v1::GetSeriesResponse& series) {
  std::vector<PlotPanel> panels;
  const int n = series.channels_size();
  for (int c = 0; c < n; ++c) {
    PlotPanel panel{series.channels(c).name(), "t [s]", series.channels(c).unit(), {}, false};
    PlotLine line{series.channels(c).name(), {series.times_s().begin(), series.times_s().end()}, {}};
    for (int i = 0; i < series.times_s_size(); ++i) line.y.push_back(series.values(i * n + c));
    panel.lines.push_back(std::move(line));
    panels.push_back(std::move(panel));
  }
  return panels;
}

// One panel per metric: the study's summary value against the swept value.
std::vector<PlotPanel> study_panels(const v1::GetStudyResponse& study, const std::vector<std::string>& metrics) {
  std::vector<PlotPanel> panels;
  for (const auto& metric : metrics) {
    const auto& names = study.table().metric_names();
    const auto it = std::find(names.begin(), names.end(), metric);
    PlotPanel panel{metric, study.study().field_path().empty() ? "run" : study.study().field_path(), "", {}, true};
    PlotLine line{metric, {}, {}};
    for (int r = 0; r < study.table().rows_size() && it != names.end(); ++r) {
      const auto& row = study.table().rows(r);
      char* end = nullptr;
      const double x = std::strtod(row.label().c_str(), &end);
      line.x.push_back(end != row.label().c_str() ? x : double(r));
      line.y.push_back(row.values(static_cast<int>(it - names.begin())));
    }
    if (it == names.end()) std::cerr << "seaprop plot: study has no metric \"" << metric << "\"\n";
    panel.lines.push_back(std::move(line));
    panels.push_back(std::move(panel));
  }
  return panels;
}

void plot(SeriesArgs& args) {
  auto client = connect(args.remote);
  if (!client) return;
  std::vector<PlotPanel> panels;
  PlotOptions options;
  if (args.study_id != 0) {
    v1::GetStudyResponse study;
    if (auto s = client->get_study(args.study_id, &study); !s.ok()) return report_failure("plot", s);
    if (args.metrics.empty()) {
      std::cerr << "seaprop plot: --study needs --metric NAME (one of the study table's columns)\n";
      return set_exit_code(kExitUsage);
    }
    panels = study_panels(study, args.metrics);
    options.title = "study " + std::to_string(args.study_id);
  } else {
    if (args.max_points == 0) args.max_points = 2000;
    v1::GetSeriesResponse response;
    if (!fetch_series(*client, args, &response)) return;
    panels = series_panels(response);
    options.title = "run " + std::to_string(args.run_id);
  }
  std::ofstream out(args.output, std::ios::binary);
  out << render_svg(panels, options);
  if (!out) {
    std::cerr << "seaprop plot: cannot write " << args.output << "\n";
    return set_exit_code(kExitFailure);
  }
  std::cerr << "wrote " << args.output << "\n";
}

void add_plot_command(CLI::App& app) {
  auto args = std::make_shared<SeriesArgs>();
  auto* plot_cmd = app.add_subcommand("plot", "write an SVG: channels of a run against time, or a study's metric "
                                              "against the swept value");
  plot_cmd->add_option("run", args->run_id, "run id");
  plot_cmd->add_option("--study", args->study_id, "study id (plots --metric against the swept value)");
  plot_cmd->add_option("--channels", args->channels, "channels to plot (default all)")->delimiter(',');
  plot_cmd->add_option("--metric", args->metrics, "study table column(s), e.g. channels.thrust.mean")
      ->delimiter(',');
  plot_cmd->add_option("--from", args->t_start_s, "start time [s]");
  plot_cmd->add_option("--to", args->t_end_s, "end time [s]");
  plot_cmd->add_option("--max-points", args->max_points, "point budget (default 2000)");
  plot_cmd->add_option("-o,--output", args->output, "SVG file to write")->required();
  add_remote_options(*plot_cmd, args->remote, false);
  set_examples(*plot_cmd, {"seaprop plot 17 --channels thrust,torque -o thrust.svg",
                           "seaprop plot --study 3 --metric channels.thrust.mean -o study.svg"});
  plot_cmd->callback([args] {
    if (args->run_id == 0 && args->study_id == 0) {
      std::cerr << "seaprop plot: give a run id or --study\n";
      return set_exit_code(kExitUsage);
    }
    plot(*args);
  });
}

const bool registered = CommandRegistry::add("plot", add_plot_command);

}  // namespace
}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
