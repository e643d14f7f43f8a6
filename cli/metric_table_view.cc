#include "cli/metric_table_view.h"

#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "cli/text_grid.h"
#include "cli/value_format.h"

namespace seaprop::cli {
namespace {

constexpr const char* kChannelPrefix = "channels.";
// The statistics of a channel that are in the channel's unit (and so are
// noise below 1e-9 of its scale), and the harmonic's phase, undefined when
// the amplitude is noise.
constexpr const char* kInUnit[] = {".mean", ".std", ".min", ".max", ".p2p", ".first_harmonic.amplitude"};
constexpr const char* kPhase = ".first_harmonic.phase_deg";

// "channels.<name><stat>": the channel's name and the statistic, when the
// statistic is one of kInUnit or the phase.
std::optional<std::pair<std::string, std::string>> channel_statistic(const std::string& metric) {
  if (!metric.starts_with(kChannelPrefix)) return std::nullopt;
  const std::string rest = metric.substr(std::string(kChannelPrefix).size());
  std::vector<std::string> stats(std::begin(kInUnit), std::end(kInUnit));
  stats.push_back(kPhase);
  for (const auto& stat : stats)
    if (rest.size() > stat.size() && rest.ends_with(stat))
      return std::pair{rest.substr(0, rest.size() - stat.size()), stat};
  return std::nullopt;
}

// A substring, or a glob matching the whole path or its end after a dot:
// "wave_probe.first*" finds channels.wave_probe.first_harmonic.amplitude.
bool matches(const std::string& pattern, const std::string& name) {
  if (pattern.find_first_of("*?[") == std::string::npos) return name.find(pattern) != std::string::npos;
  for (std::size_t from = 0;;) {
    if (fnmatch(pattern.c_str(), name.c_str() + from, 0) == 0) return true;
    const std::size_t dot = name.find('.', from);
    if (dot == std::string::npos) return false;
    from = dot + 1;
  }
}

// One run's cell of a metric: the channel's scale decides what is noise.
class RunCells {
 public:
  RunCells(const MetricTableText& table, const MetricTableRun& run) : table_(table), run_(run) {}

  std::string cell(std::size_t metric) const {
    const double v = run_.values.at(metric);
    const auto stat = channel_statistic(table_.metric_names[metric]);
    if (!stat) return format_value(v);
    const double scale = channel_scale(value_of(stat->first, ".min"), value_of(stat->first, ".max"));
    if (stat->second != kPhase) return format_value(v, scale);
    // A harmonic of no amplitude has no phase: the phase of round-off is not data.
    const double amplitude = value_of(stat->first, ".first_harmonic.amplitude");
    return is_numerical_noise(amplitude, scale) ? "-" : format_value(v);
  }

 private:
  double value_of(const std::string& channel, const char* stat) const {
    const std::string name = kChannelPrefix + channel + stat;
    const auto& names = table_.metric_names;
    const auto at = std::find(names.begin(), names.end(), name);
    return at == names.end() ? std::nan("") : run_.values.at(static_cast<std::size_t>(at - names.begin()));
  }
  const MetricTableText& table_;
  const MetricTableRun& run_;
};

}  // namespace

const std::vector<std::string>& default_fields() {
  static const std::vector<std::string> fields = [] {
    std::vector<std::string> out;
    for (const char* channel : {"thrust", "torque", "KT", "KQ", "power", "speed"})
      for (const char* stat : {".mean", ".first_harmonic.amplitude"})
        out.push_back(kChannelPrefix + std::string(channel) + stat);
    for (const char* factor : {"J_thrust_identity", "t", "w", "eta0", "etaH", "etaR", "etaD"})
      out.push_back("propulsive_factors." + std::string(factor));
    return out;
  }();
  return fields;
}

Result<std::vector<std::size_t>> choose_metrics(const std::vector<std::string>& names, const FieldChoice& choice) {
  std::vector<std::size_t> chosen;
  if (choice.all) {
    for (std::size_t i = 0; i < names.size(); ++i) chosen.push_back(i);
  } else if (!choice.patterns.empty()) {
    for (const auto& pattern : choice.patterns) {
      if (std::none_of(names.begin(), names.end(), [&](const auto& n) { return matches(pattern, n); }))
        return Status::invalid_argument("--fields: '" + pattern +
                                        "' matches no field of these summaries (--all lists every field)");
    }
    for (std::size_t i = 0; i < names.size(); ++i)
      if (std::any_of(choice.patterns.begin(), choice.patterns.end(),
                      [&](const auto& p) { return matches(p, names[i]); }))
        chosen.push_back(i);
  } else {
    for (const auto& field : default_fields()) {
      const auto at = std::find(names.begin(), names.end(), field);
      if (at != names.end()) chosen.push_back(static_cast<std::size_t>(at - names.begin()));
    }
  }
  return chosen;
}

std::string metric_unit(const std::string& metric, const std::map<std::string, std::string>& channel_units) {
  if (const auto stat = channel_statistic(metric)) {
    if (stat->second == kPhase) return "deg";
    const auto unit = channel_units.find(stat->first);
    return unit == channel_units.end() || unit->second == "-" ? "" : unit->second;
  }
  static const std::pair<const char*, const char*> kSuffixes[] = {
      {"_s", "s"},     {"_deg", "deg"}, {"_radps", "rad/s"}, {"_N", "N"},   {"_Nm", "N m"},
      {"_mps", "m/s"}, {"_rps", "1/s"}, {"_m", "m"},         {"_kW", "kW"}, {"_W", "W"}};
  for (const auto& [suffix, unit] : kSuffixes)
    if (metric.ends_with(suffix)) return unit;
  return "";
}

std::string render_metric_table(const MetricTableText& table, const std::vector<std::size_t>& chosen,
                                std::size_t width) {
  TextGrid grid;
  grid.fixed_columns = 2;  // the field and its unit
  for (std::size_t h = 0; h < table.heading_names.size(); ++h) {
    std::vector<std::string> row = {table.heading_names[h], ""};
    for (const auto& run : table.runs) row.push_back(h < run.heading.size() ? run.heading[h] : "");
    grid.rows.push_back(std::move(row));
  }
  std::vector<RunCells> cells;
  for (const auto& run : table.runs) cells.emplace_back(table, run);
  for (std::size_t metric : chosen) {
    std::vector<std::string> row = {table.metric_names[metric],
                                    metric_unit(table.metric_names[metric], table.channel_units)};
    for (const auto& run : cells) row.push_back(run.cell(metric));
    grid.rows.push_back(std::move(row));
  }
  return render_grid(grid, width);
}

}  // namespace seaprop::cli
