// The tables of `seaprop compare` and `compare --study` (issue 17 item 4):
// a study reads in 120 columns, a constant channel's round-off prints as 0,
// --fields chooses and --all shows every field.
#include "cli/metric_table_view.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/summary_table.h"
#include "cli/text_grid.h"
#include "cli/value_format.h"

namespace seaprop::cli {
namespace {

using nlohmann::json;

json reference_summary(const std::string& name) {
  std::ifstream in(std::string(SEAPROP_SOURCE_DIR) + "/tests/data/reference_summaries/" + name + ".json");
  EXPECT_TRUE(in.good()) << name;
  return json::parse(in);
}

// The summary's numeric leaves by dotted path, as the server's MetricTable
// names them (server/service/proto_convert.cc).
void flatten(const json& j, const std::string& prefix, std::map<std::string, double>& out) {
  if (j.is_number())
    out[prefix] = j.get<double>();
  else if (j.is_object())
    for (const auto& [key, value] : j.items()) flatten(value, prefix.empty() ? key : prefix + "." + key, out);
  else if (j.is_array() && j.size() <= 16)
    for (std::size_t i = 0; i < j.size(); ++i) flatten(j[i], prefix + "[" + std::to_string(i) + "]", out);
}

// A 3-run time-step study of DTC case 3: the reference summary three times,
// the thrust a little different per run, as a server would send it.
MetricTableText case3_study() {
  std::map<std::string, double> flat;
  flatten(reference_summary("dtc_waves_case3"), "", flat);
  MetricTableText table;
  table.heading_names = {"numerics.time_step_s", "run", "state"};
  for (const auto& [name, value] : flat) table.metric_names.push_back(name);
  const char* steps[] = {"0.004", "0.002", "0.001"};
  for (int r = 0; r < 3; ++r) {
    MetricTableRun run{{steps[r], std::to_string(12 + r), "SUCCEEDED"}, {}};
    for (const auto& [name, value] : flat)
      run.values.push_back(name == "channels.thrust.mean" ? value * (1 + 1e-3 * r) : value);
    table.runs.push_back(run);
  }
  table.channel_units = {{"thrust", "N"}, {"torque", "Nm"}, {"power", "W"}, {"speed", "mps"}};
  return table;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The line of the table whose first cell is `field`.
std::string row_of(const std::string& text, const std::string& field) {
  for (const auto& line : lines_of(text))
    if (line.rfind(field + " ", 0) == 0) return line;
  return "";
}

// The cells of a table line: columns are two or more blanks apart.
std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  for (std::size_t at = 0; at < line.size();) {
    const std::size_t end = std::min(line.find("  ", at), line.size());
    cells.push_back(line.substr(at, end - at));
    at = line.find_first_not_of(' ', end);
  }
  return cells;
}

// The last three cells of the row of `field`: the three runs' values.
std::vector<std::string> run_cells(const std::string& text, const std::string& field) {
  auto cells = cells_of(row_of(text, field));
  return cells.size() < 3 ? cells : std::vector<std::string>(cells.end() - 3, cells.end());
}

TEST(MetricTableView, ThreeRunStudyFitsIn120ColumnsByDefault) {
  const MetricTableText table = case3_study();
  ASSERT_GT(table.metric_names.size(), 300u);  // every summary field: ~400 columns per row before
  const auto chosen = choose_metrics(table.metric_names, {});
  ASSERT_TRUE(chosen.is_ok());
  const std::string text = render_metric_table(table, *chosen, 120);
  for (const auto& line : lines_of(text)) EXPECT_LE(display_width(line), 120u) << line;
  // One block: the three runs side by side, a row per default field.
  EXPECT_EQ(lines_of(text).size(), 3 + chosen->size()) << text;
  EXPECT_EQ(row_of(text, "numerics.time_step_s").find("0.004"), row_of(text, "run").find("12")) << text;
  for (const char* field :
       {"channels.thrust.mean", "channels.KT.first_harmonic.amplitude", "channels.power.mean", "channels.speed.mean",
        "propulsive_factors.t", "propulsive_factors.w", "propulsive_factors.etaD"})
    EXPECT_NE(row_of(text, field), "") << field << "\n" << text;
  EXPECT_EQ(row_of(text, "channels.heave.mean"), "");  // not a default field
  // The swept runs' own values, to 6 significant digits: 1 + 1e-3 r of the reference.
  const double thrust = reference_summary("dtc_waves_case3")["channels"]["thrust"]["mean"];
  EXPECT_EQ(run_cells(text, "channels.thrust.mean").back(), format_value(thrust * 1.002)) << text;
  EXPECT_NE(row_of(text, "channels.thrust.mean").find("  N  "), std::string::npos) << text;
}

TEST(MetricTableView, RunsBeyondTheWidthContinueInAnotherBlock) {
  MetricTableText table = case3_study();
  while (table.runs.size() < 12) table.runs.push_back(table.runs.back());
  const auto chosen = choose_metrics(table.metric_names, {});
  const std::string text = render_metric_table(table, *chosen, 120);
  std::size_t blocks = 0;
  for (const auto& line : lines_of(text)) {
    EXPECT_LE(display_width(line), 120u) << line;
    if (line.rfind("numerics.time_step_s", 0) == 0) ++blocks;
  }
  EXPECT_GE(blocks, 2u) << text;
}

// A constant channel (speed with surge fixed): the reference's std 6.0e-14
// m/s and first harmonic 5.7e-17 m/s of a speed of 1.028 m/s are round-off.
TEST(MetricTableView, RoundOffOfAConstantChannelPrintsAsZero) {
  const json speed = reference_summary("dtc_waves_case3")["channels"]["speed"];
  ASSERT_LT(double(speed["std"]), 1e-12);  // the fixture is what the test says
  ASSERT_GT(double(speed["std"]), 0.0);
  const MetricTableText table = case3_study();
  const auto chosen = choose_metrics(table.metric_names, {{"channels.speed.*"}, false});
  ASSERT_TRUE(chosen.is_ok());
  const std::string text = render_metric_table(table, *chosen, 120);
  using Cells = std::vector<std::string>;
  for (const char* stat : {"std", "p2p", "first_harmonic.amplitude"})
    EXPECT_EQ(run_cells(text, std::string("channels.speed.") + stat), Cells({"0", "0", "0"})) << stat << "\n" << text;
  // A harmonic of no amplitude has no phase.
  EXPECT_EQ(run_cells(text, "channels.speed.first_harmonic.phase_deg"), Cells({"-", "-", "-"})) << text;
  EXPECT_NE(row_of(text, "channels.speed.mean").find("1.02813"), std::string::npos) << text;
  EXPECT_EQ(text.find("e-1"), std::string::npos) << text;
  // A harmonic that is small but not round-off stays data: 1e-6 of the scale.
  EXPECT_EQ(format_value(1e-6 * 18.6, channel_scale(18.6, 18.6)), format_value(1.86e-5));
  EXPECT_EQ(format_value(1.86e-14, channel_scale(18.6, 18.6)), "0");
  EXPECT_EQ(format_value(8.15e-16, channel_scale(-18.6, 18.0)), "0");
  EXPECT_EQ(format_value(8.15e-16), "8.15e-16");  // no scale, no judgement
  EXPECT_EQ(format_value(std::nan("")), "-");
}

TEST(MetricTableView, TheRunSummaryTableShowsRoundOffAsZeroToo) {
  const std::string text = render_summary_table(reference_summary("dtc_waves_case3").dump());
  const std::string speed = row_of(text, "speed");
  ASSERT_NE(speed, "") << text;
  EXPECT_EQ(speed.find("e-1"), std::string::npos) << speed;
  EXPECT_NE(speed.find("1.02813"), std::string::npos) << speed;
}

TEST(MetricTableView, FieldsChooseByGlobOrSubstringAndAllShowsEveryField) {
  const MetricTableText table = case3_study();
  const auto& names = table.metric_names;
  const auto means = choose_metrics(names, {{"channels.*.mean"}, false});
  ASSERT_TRUE(means.is_ok());
  EXPECT_EQ(means->size(), 24u);  // the 24 channels of the case
  for (auto i : *means) EXPECT_TRUE(names[i].ends_with(".mean")) << names[i];
  const auto heave = choose_metrics(names, {{"heave", "propulsive_factors.eta*"}, false});
  ASSERT_TRUE(heave.is_ok());
  for (auto i : *heave)
    EXPECT_TRUE(names[i].find("heave") != std::string::npos || names[i].starts_with("propulsive_factors.eta"))
        << names[i];
  // A glob matches the path or its end after a dot.
  const auto probe = choose_metrics(names, {{"wave_probe.first*"}, false});
  ASSERT_TRUE(probe.is_ok()) << probe.status().message();
  EXPECT_EQ(probe->size(), 5u);  // amplitude, omega_radps, periods, phase_deg, window_start_s
  for (auto i : *probe) EXPECT_TRUE(names[i].starts_with("channels.wave_probe.first_harmonic.")) << names[i];
  EXPECT_FALSE(choose_metrics(names, {{"ave_probe.first*"}, false}).is_ok());  // not at a dot
  const auto all = choose_metrics(names, {{}, true});
  ASSERT_TRUE(all.is_ok());
  EXPECT_EQ(all->size(), names.size());
  const auto none = choose_metrics(names, {{"channels.*.mean", "trhust"}, false});
  ASSERT_FALSE(none.is_ok());
  EXPECT_EQ(none.status().message(),
            "--fields: 'trhust' matches no field of these summaries (--all lists every field)");
}

TEST(MetricTableView, DefaultFieldsAbsentFromTheSummariesAreSkipped) {
  // Calm water: no first harmonics.
  std::map<std::string, double> flat;
  flatten(reference_summary("dtc_calm"), "", flat);
  std::vector<std::string> names;
  for (const auto& [name, value] : flat) names.push_back(name);
  const auto chosen = choose_metrics(names, {});
  ASSERT_TRUE(chosen.is_ok());
  EXPECT_EQ(chosen->size(), 6u + 7u);  // six means, seven factors
  EXPECT_EQ(names[chosen->front()], "channels.thrust.mean");
  EXPECT_EQ(names[chosen->back()], "propulsive_factors.etaD");
}

TEST(MetricTableView, UnitsComeFromTheChannelOrTheFieldsSuffix) {
  const std::map<std::string, std::string> units = {{"thrust", "N"}, {"KT", "-"}};
  EXPECT_EQ(metric_unit("channels.thrust.first_harmonic.amplitude", units), "N");
  EXPECT_EQ(metric_unit("channels.thrust.first_harmonic.phase_deg", units), "deg");
  EXPECT_EQ(metric_unit("channels.thrust.first_harmonic.window_start_s", units), "s");
  EXPECT_EQ(metric_unit("channels.KT.mean", units), "");
  EXPECT_EQ(metric_unit("propulsive_factors.torque_Nm", units), "N m");
  EXPECT_EQ(metric_unit("propulsive_factors.etaD", units), "");
}

TEST(TextGrid, WrapsNotesAndKeepsEveryLineWithinTheWidth) {
  const std::string text = wrap_text("note: channels.KT.mean: " + std::string(30, 'x') +
                                         " and a ratio that is not "
                                         "constant over the three finest runs, so no observed order is given here",
                                     40, 6);
  for (const auto& line : lines_of(text)) EXPECT_LE(display_width(line), 40u) << text;
  EXPECT_EQ(lines_of(text).at(1).rfind("      ", 0), 0u) << text;
  EXPECT_EQ(display_width("\xc2\xb1 \xce\xb7"), 3u);  // "± η"
}

}  // namespace
}  // namespace seaprop::cli
