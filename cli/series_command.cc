// seaprop series: stored samples out of the server.
//
// `series --format csv` writes the same bytes as the local `seaprop run`'s
// series.csv for the same samples (engine/io/series_csv.h).
#if defined(SEAPROP_WITH_CLIENT)
#include <fstream>
#include <iostream>
#include <optional>

#include "cli/command_help.h"
#include "cli/command_registry.h"
#include "cli/remote_common.h"
#include "cli/series_request.h"
#include "engine/io/series_csv.h"

namespace seaprop::cli {
namespace {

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
  if (!fetch_series(*client, args, &response)) return;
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

void add_series_command(CLI::App& app) {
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
  set_examples(*cmd, {"seaprop series 17 --channels thrust,torque > thrust.csv",
                      "seaprop series 17 --format json --max-points 2000 -o series.json"});
  cmd->callback([args] { series(*args); });

}

const bool registered = CommandRegistry::add("series", add_series_command);

}  // namespace
}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
