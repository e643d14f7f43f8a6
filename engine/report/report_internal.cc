#include "engine/report/report_internal.h"

#include <cmath>
#include <cstdio>

#include "engine/analysis/harmonics.h"
#include "engine/analysis/welch_psd.h"
#include "engine/common/constants.h"

namespace seaprop::report::internal {

double number_at(const json& j, std::initializer_list<const char*> path) {
  const json* node = &j;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) return kNoValue;
    node = &(*node)[key];
  }
  return node->is_number() ? node->get<double>() : kNoValue;
}

double channel_stat(const json& summary, const std::string& channel, const char* stat) {
  return number_at(summary, {"channels", channel.c_str(), stat});
}

double first_harmonic(const json& summary, const std::string& channel) {
  return number_at(summary, {"channels", channel.c_str(), "first_harmonic", "amplitude"});
}

std::optional<std::string> present_channel(const json& summary, std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (summary.contains("channels") && summary["channels"].contains(name)) return std::string(name);
  return std::nullopt;
}

double to_degrees(const json& summary, const std::string& channel) {
  const json& c = summary["channels"][channel];
  const std::string unit = c.contains("unit") && c["unit"].is_string() ? c["unit"].get<std::string>() : "rad";
  return unit == "deg" ? 1.0 : 180.0 / kPi;
}

double amplitude_at(const CaseRunResult& run, const std::string& channel, double omega_radps) {
  const auto c = run.series.channel_index(channel);
  const double from = number_at(run.summary, {"numerics", "analysis_start_s"});
  if (!c || run.series.rows() < 3 || !std::isfinite(from) || !(omega_radps > 0)) return kNoValue;
  const double dt = run.series.times_s[1] - run.series.times_s[0];
  if (omega_radps * dt >= kPi) return kNoValue;  // at or above Nyquist: not representable
  const double start = whole_period_window_start(from, run.series.times_s.back(), omega_radps);
  const std::size_t first = run.series.first_row_at(start - 1e-9);
  std::vector<double> times(run.series.times_s.begin() + static_cast<std::ptrdiff_t>(first), run.series.times_s.end());
  return harmonic_at(times, run.series.column(*c, first), omega_radps).amplitude;
}

ReportRow make_row(std::string quantity, Reference reference, const ModelPair& runs, const RunValue& value) {
  ReportRow row;
  row.quantity = std::move(quantity);
  row.reference = std::move(reference);
  row.ad = value(*runs.ad);
  row.blade = value(*runs.blade);
  return row;
}

RunValue stat_of(const std::string& channel, const char* stat, double scale) {
  return [=](const CaseRunResult& r) { return scale * channel_stat(r.summary, channel, stat); };
}

RunValue harmonic_of(const std::string& channel) {
  return [=](const CaseRunResult& r) { return first_harmonic(r.summary, channel); };
}

FigureLine tail_line(const CaseRunResult& run, const std::string& channel, double duration_s, std::string label,
                     std::size_t max_points) {
  FigureLine line{std::move(label), {}, {}};
  const auto c = run.series.channel_index(channel);
  if (!c || run.series.rows() == 0) return line;
  const std::size_t first = run.series.first_row_at(run.series.times_s.back() - duration_s);
  const std::size_t n = run.series.rows() - first;
  const std::size_t stride = std::max<std::size_t>(1, (n + max_points - 1) / max_points);
  for (std::size_t r = first; r < run.series.rows(); r += stride) {
    line.x.push_back(run.series.times_s[r]);
    line.y.push_back(run.series.at(r, *c));
  }
  return line;
}

FigureLine log_psd_line(const CaseRunResult& run, const std::string& channel, double segment_s,
                        double max_frequency_hz, std::string label) {
  FigureLine line{std::move(label), {}, {}};
  const auto c = run.series.channel_index(channel);
  const double from = number_at(run.summary, {"numerics", "analysis_start_s"});
  if (!c || run.series.rows() < 8) return line;
  const std::size_t first = run.series.first_row_at(from - 1e-9);
  const double dt = run.series.times_s[1] - run.series.times_s[0];
  WelchOptions options;
  options.segment_samples = 1;  // the power of two nearest to segment_s
  while (options.segment_samples * dt < segment_s / std::sqrt(2.0)) options.segment_samples *= 2;
  auto psd = welch_psd(run.series.column(*c, first), dt, options);
  if (!psd.is_ok()) return line;
  for (std::size_t k = 1; k < psd->frequency_hz.size() && psd->frequency_hz[k] <= max_frequency_hz; ++k) {
    line.x.push_back(psd->frequency_hz[k]);
    line.y.push_back(psd->density_per_hz[k] > 0 ? std::log10(psd->density_per_hz[k]) : kNoValue);
  }
  return line;
}

std::string format_number(double v, int significant) {
  if (!std::isfinite(v)) return "–";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant, v);
  return buffer;
}

}  // namespace seaprop::report::internal
