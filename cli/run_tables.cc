#if defined(SEAPROP_WITH_CLIENT)
#include "cli/run_tables.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli/remote_common.h"
#include "cli/run_request_options.h"
#include "cli/text_grid.h"
#include "cli/value_format.h"

namespace seaprop::cli {
namespace {

void add_channel_units(const v1::Run& run, MetricTableText& table) {
  for (const auto& channel : run.channels()) table.channel_units.emplace(channel.name(), channel.unit());
}

std::vector<double> row_values(const v1::MetricRow& row) { return {row.values().begin(), row.values().end()}; }

const v1::Run* find_run(const google::protobuf::RepeatedPtrField<v1::Run>& runs, std::int64_t id) {
  for (const auto& run : runs)
    if (run.id() == id) return &run;
  return nullptr;
}

}  // namespace

std::string case_label(const v1::Run& run) {
  const std::string name = run.case_name().empty() ? "#" + std::to_string(run.case_id()) : run.case_name();
  return name + " r" + std::to_string(run.case_revision());
}

void print_run_line(const v1::Run& run) {
  char progress[64];
  std::snprintf(progress, sizeof progress, "%lld steps, t=%.3g s", static_cast<long long>(run.stored_steps()),
                run.last_time_s());
  std::cout << run.id() << "\t" << state_name(run.state()) << "\t" << case_label(run) << "\t" << run.model() << "\t"
            << backend_text(run.backend()) << "\tattempt " << run.attempt() << "\t" << progress << "\t"
            << format_time(run.created_at());
  if (!run.waiting_for().empty()) std::cout << "\twaiting for " << run.waiting_for();
  std::cout << "\n";
}

MetricTableText study_table_text(const v1::GetStudyResponse& study) {
  MetricTableText table;
  const std::string& field = study.study().field_path();
  table.heading_names = {field.empty() ? "model" : field, "run", "state"};
  table.metric_names = {study.table().metric_names().begin(), study.table().metric_names().end()};
  for (const auto& run : study.runs()) add_channel_units(run, table);
  for (const auto& row : study.table().rows())
    table.runs.push_back({{row.label(), std::to_string(row.run_id()), state_name(row.state())}, row_values(row)});
  return table;
}

MetricTableText compare_table_text(const v1::CompareRunsResponse& compared) {
  MetricTableText table;
  table.heading_names = {"run", "case", "model", "state"};
  table.metric_names = {compared.table().metric_names().begin(), compared.table().metric_names().end()};
  for (const auto& run : compared.runs()) add_channel_units(run, table);
  for (const auto& row : compared.table().rows()) {
    const v1::Run* run = find_run(compared.runs(), row.run_id());
    table.runs.push_back({{std::to_string(row.run_id()), run ? case_label(*run) : "-", run ? run->model() : "-",
                           state_name(row.state())},
                          row_values(row)});
  }
  return table;
}

std::string render_verification(const v1::GetStudyResponse& study, std::size_t width) {
  if (study.verification().empty()) return "";
  auto optional_cell = [](bool has, double v) { return has ? format_value(v) : std::string("-"); };
  TextGrid grid;
  grid.rows = {{"metric"},
               {"values fine/medium/coarse"},
               {"fine S1"},
               {"medium S2"},
               {"coarse S3"},
               {"refinement ratio r"},
               {"convergence ratio R"},
               {"convergence"},
               {"observed order p"},
               {"extrapolated"},
               {"GCI fine"},
               {"U range (Eq. 56)"}};
  std::vector<std::pair<std::string, std::string>> notes;  // note, the metrics it is about
  for (const auto& v : study.verification()) {
    std::string values;
    for (const auto& value : v.values()) values += (values.empty() ? "" : "/") + value;
    const std::string cells[] = {v.metric(),
                                 values.empty() ? "-" : values,
                                 format_value(v.fine()),
                                 format_value(v.medium()),
                                 format_value(v.coarse()),
                                 format_value(v.refinement_ratio()),
                                 format_value(v.convergence_ratio()),
                                 v.convergence_type().empty() ? "-" : v.convergence_type(),
                                 optional_cell(v.has_observed_order(), v.observed_order()),
                                 optional_cell(v.has_extrapolated(), v.extrapolated()),
                                 v.has_gci_fine() ? format_value(100 * v.gci_fine()) + " %" : "-",
                                 format_value(v.range_uncertainty())};
    for (std::size_t r = 0; r < grid.rows.size(); ++r) grid.rows[r].push_back(cells[r]);
    if (v.note().empty()) continue;
    auto same = std::find_if(notes.begin(), notes.end(), [&](const auto& n) { return n.first == v.note(); });
    if (same == notes.end())
      notes.emplace_back(v.note(), v.metric());
    else
      same->second += ", " + v.metric();
  }
  std::string text = "\nverification (thesis Eqs. 51-56; the three finest runs)\n" + render_grid(grid, width);
  for (const auto& [note, metrics] : notes) text += wrap_text("note: " + metrics + ": " + note, width, 6);
  return text;
}

std::size_t output_width() {
  winsize size{};
  if (isatty(STDOUT_FILENO) && ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col >= 40) return size.ws_col;
  return 120;
}

}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
