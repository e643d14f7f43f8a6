// The text of a metric table (`seaprop compare`, `compare --study`): one row
// per summary field, one column per run, so that a study reads down the page
// as the thesis's tables do, and columns that do not fit the width continue
// in a second block instead of running off the screen.
//
// By default only the fields a propulsion study is read by: mean and first
// harmonic of thrust, torque, KT, KQ, power and speed, and the propulsive
// factors (thesis Eqs. 45-50). `--fields` chooses others, `--all` shows every
// numeric field of the summaries. Values print to their channel's precision
// (cli/value_format.h): round-off below 1e-9 of the channel's scale is 0.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "engine/common/status.h"

namespace seaprop::cli {

struct MetricTableRun {
  std::vector<std::string> heading;  // one cell per heading row
  std::vector<double> values;        // one per metric name; NaN when absent
};

struct MetricTableText {
  std::vector<std::string> heading_names;  // e.g. {"numerics.time_step_s", "run", "state"}
  std::vector<std::string> metric_names;   // dotted summary paths, e.g. "channels.thrust.mean"
  std::vector<MetricTableRun> runs;
  std::map<std::string, std::string> channel_units;  // channel name -> unit, e.g. "thrust" -> "N"
};

struct FieldChoice {
  // --fields: globs (* ? [...]) matching a field's path or its end after a
  // dot (channels.*.mean, wave_probe.first*), or, without those, substrings.
  std::vector<std::string> patterns;
  bool all = false;                   // --all
};

// The default fields in the order they are shown (those absent from a
// table, such as first harmonics in calm water, are skipped).
const std::vector<std::string>& default_fields();

// Indices into `metric_names` to show: every one (all), those matching any
// pattern (in table order), or the default fields present. A pattern that
// matches nothing is INVALID_ARGUMENT naming --fields and the pattern.
Result<std::vector<std::size_t>> choose_metrics(const std::vector<std::string>& metric_names,
                                                const FieldChoice& choice);

// The table as text within `width` columns (cli/text_grid.h): heading rows,
// then one row per chosen metric with its unit.
std::string render_metric_table(const MetricTableText& table, const std::vector<std::size_t>& chosen,
                                std::size_t width);

// The unit of a summary field: its channel's for the statistics in the
// channel's unit, else read from the name's suffix (_s, _deg, _N, ...); ""
// for dimensionless or unknown.
std::string metric_unit(const std::string& metric, const std::map<std::string, std::string>& channel_units);

}  // namespace seaprop::cli
