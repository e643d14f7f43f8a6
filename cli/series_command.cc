// seaprop series / seaprop plot: stored samples out of the server.
//
// `series --format csv` writes the same bytes as the local `seaprop run`'s
// series.csv for the same samples (engine/io/series_csv.h).
#if defined(SEAPROP_WITH_CLIENT)
#include <fstream>
#include <iostream>
#include <optional>

#include "cli/command_registry.h"
#include "cli/plot_svg.h"
#include "cli/remote_common.h"
#include "engine/io/series_csv.h"

namespace seaprop::cli {
void print_metric_table(const v1::MetricTable& table);
namespace {

struct SeriesArgs {
  RemoteOptions remote;
  std::int64_t run_id = 0, study_id = 0;
  std::string format = "csv", output;
  std::vector<std::string> channels, metrics;
  std::optional<double> t_start_s, t_end_s;
  int max_points = 0;
};

bool fetch(client::SeapropClient& client, const SeriesArgs& args, v1::GetSeriesResponse* out) {
  v1::GetSeriesRequest request;
  request.set_run_id(args.run_id);
  for (const auto& c : args.channels) request.add_channels(c);
  if (args.t_start_s) request.set_t_start_s(*args.t_start_s);
  if (args.t_end_s) request.set_t_end_s(*args.t_end_s);
  request.set_max_points(args.max_points);
  const grpc::Status status =
      args.max_points > 0 ? client.get_series_page(request, out) : client.get_series_all(request, out);
  if (!status.ok()) report_failure("series", status);
  return status.ok();
}

void write_csv(const v1::GetSeriesResponse& series, std::ostream& out) {
  std::vector<ChannelInfo> channels;
  for (const auto& c : series.channels()) channels.push_back({c.name(), c.unit(), c.description()});
  write_series_csv_header(out, channels);
  SampleBatch batch;
  batch.channel_count = channels.size();
  batch.times_s.assign(series.times_s().begin(), series.times_s().end());
  batch.steps.resize(batch.times_s.size());
  batch.values.assign(series.values().begin(), series.values().end());
  write_series_csv_rows(out, batch);
}

void write_json(const v1::GetSeriesResponse& series, std::ostream& out) {
  std::string text = "{\"channels\":[";
  for (int c = 0; c < series.channels_size(); ++c)
    text += std::string(c ? "," : "") + "{\"name\":\"" + series.channels(c).name() + "\",\"unit\":\"" +
            series.channels(c).unit() + "\"}";
  text += "],\"decimated\":" + std::string(series.decimated() ? "true" : "false") + ",\"t_s\":[";
  for (int i = 0; i < series.times_s_size(); ++i) {
    if (i) text += ',';
    append_double(text, series.times_s(i));
  }
  text += "],\"values\":[";
  const int n = series.channels_size();
  for (int i = 0; i < series.times_s_size(); ++i) {
    text += i ? ",[" : "[";
    for (int c = 0; c < n; ++c) {
      if (c) text += ',';
      append_double(text, series.values(i * n + c));
    }
    text += ']';
  }
  out << text << "]}\n";
}

void series(SeriesArgs& args) {
  auto client = connect(args.remote);
  if (!client) return;
  v1::GetSeriesResponse response;
  if (!fetch(*client, args, &response)) return;
  std::ofstream file;
  if (!args.output.empty()) file.open(args.output, std::ios::binary);
  std::ostream& out = args.output.empty() ? std::cout : file;
  if (args.format == "json") write_json(response, out);
  else write_csv(response, out);
  if (!out) {
    std::cerr << "seaprop series: cannot write " << args.output << "\n";
    set_exit_code(kExitFailure);
  }
}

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
    if (!fetch(*client, args, &response)) return;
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

void add_series_commands(CLI::App& app) {
  auto args = std::make_shared<SeriesArgs>();
  auto* cmd = app.add_subcommand("series", "export a run's stored samples as CSV (default) or JSON");
  cmd->add_option("run", args->run_id, "run id")->required();
  cmd->add_option("--format", args->format, "csv|json")->check(CLI::IsMember({"csv", "json"}));
  cmd->add_option("--channels", args->channels, "channel names (default all)")->delimiter(',');
  cmd->add_option("--from", args->t_start_s, "start time [s]");
  cmd->add_option("--to", args->t_end_s, "end time [s]");
  cmd->add_option("--max-points", args->max_points, "decimate (min/max preserving) to this many rows; 0 = raw");
  cmd->add_option("-o,--output", args->output, "write to this file instead of stdout");
  add_remote_options(*cmd, args->remote, false);
  cmd->callback([args] { series(*args); });

  auto plot_args = std::make_shared<SeriesArgs>();
  auto* plot_cmd = app.add_subcommand("plot", "write an SVG: channels of a run against time, or a study's metric "
                                              "against the swept value");
  plot_cmd->add_option("run", plot_args->run_id, "run id");
  plot_cmd->add_option("--study", plot_args->study_id, "study id (plots --metric against the swept value)");
  plot_cmd->add_option("--channels", plot_args->channels, "channels to plot (default all)")->delimiter(',');
  plot_cmd->add_option("--metric", plot_args->metrics, "study table column(s), e.g. channels.thrust.mean")
      ->delimiter(',');
  plot_cmd->add_option("--from", plot_args->t_start_s, "start time [s]");
  plot_cmd->add_option("--to", plot_args->t_end_s, "end time [s]");
  plot_cmd->add_option("--max-points", plot_args->max_points, "point budget (default 2000)");
  plot_cmd->add_option("-o,--output", plot_args->output, "SVG file to write")->required();
  add_remote_options(*plot_cmd, plot_args->remote, false);
  plot_cmd->callback([plot_args] {
    if (plot_args->run_id == 0 && plot_args->study_id == 0) {
      std::cerr << "seaprop plot: give a run id or --study\n";
      return set_exit_code(kExitUsage);
    }
    plot(*plot_args);
  });
}

const bool registered = CommandRegistry::add("series", add_series_commands);

}  // namespace
}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
