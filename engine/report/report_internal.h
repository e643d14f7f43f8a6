// Helpers shared by the validation report's section builders (not a public
// API): reading numbers out of run summaries, pairing the two models' runs,
// and building rows and figure lines.
#pragma once

#include <functional>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/report/case_runner.h"
#include "engine/report/report_model.h"

namespace seaprop::report::internal {

using nlohmann::json;

// The number at a path of object keys; NaN when absent or not a number.
double number_at(const json& j, std::initializer_list<const char*> path);
double channel_stat(const json& summary, const std::string& channel, const char* stat);  // "mean", "std", "p2p"
double first_harmonic(const json& summary, const std::string& channel);                // amplitude at ωe

// The summary's name of the heave or pitch channel when the run has one
// (motions are optional in the engine): the first of `names` present.
std::optional<std::string> present_channel(const json& summary, std::initializer_list<const char*> names);
// Multiplier from the channel's unit to degrees (1 for "deg", 180/π for "rad").
double to_degrees(const json& summary, const std::string& channel);

// Amplitude of `channel` at ω over the last whole periods of the analysis
// window (the kept series must hold the channel); NaN when it does not.
double amplitude_at(const CaseRunResult& run, const std::string& channel, double omega_radps);

// The actuator-disk and blade-resolved runs of one case.
struct ModelPair {
  const CaseRunResult* ad = nullptr;
  const CaseRunResult* blade = nullptr;
  const CaseRunResult& get(ModelKind m) const { return m == ModelKind::kActuatorDisk ? *ad : *blade; }
};

using RunValue = std::function<double(const CaseRunResult&)>;
ReportRow make_row(std::string quantity, Reference reference, const ModelPair& runs, const RunValue& value);
RunValue stat_of(const std::string& channel, const char* stat, double scale = 1.0);
RunValue harmonic_of(const std::string& channel);

// The window [t_end − duration, t_end] of a kept channel, at most
// `max_points` points (every k-th sample), for time-series plots.
FigureLine tail_line(const CaseRunResult& run, const std::string& channel, double duration_s, std::string label,
                     std::size_t max_points = 3000);
// log10 of the Welch PSD of a kept channel over the analysis window, up to
// `max_frequency_hz`; segments of about `segment_s` seconds.
FigureLine log_psd_line(const CaseRunResult& run, const std::string& channel, double segment_s,
                        double max_frequency_hz, std::string label);

std::string format_number(double v, int significant = 4);

}  // namespace seaprop::report::internal
