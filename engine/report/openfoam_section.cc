#include "engine/report/openfoam_section.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace seaprop::report {
namespace {

std::string number(double v, int digits = 4) {
  if (!std::isfinite(v)) return "–";
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

std::string percent(double fraction) {
  if (!std::isfinite(fraction)) return "–";
  char text[32];
  std::snprintf(text, sizeof text, "%+.1f %%", 100.0 * fraction);
  return text;
}

double value_of(const nlohmann::ordered_json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
}

}  // namespace

Result<ReportSection> openfoam_below_waves_section(const std::string& summary_json, const std::string& run_dir) {
  const auto summary = nlohmann::ordered_json::parse(summary_json, nullptr, false);
  if (summary.is_discarded()) return Status::invalid_argument(run_dir + "/summary.json: not JSON");
  if (!summary.contains("below_waves") || !summary["below_waves"].contains("comparison"))
    return Status::invalid_argument(run_dir + "/summary.json: no below_waves.comparison (not an openfoam "
                                              "PROPELLER_BELOW_WAVES run, or its built-in comparison failed)");
  const auto& block = summary["below_waves"];
  const auto& engine = summary["engine"];
  ReportSection s;
  s.id = "openfoam-below-waves";
  s.title = "The disk below waves: the openfoam backend against the built-in engine";
  s.intro = "Case `" + summary["case"]["name"].get<std::string>() + "`, run with `seaprop run CASE --backend openfoam` into `" +
            run_dir + "` (" + engine.value("solver", "") + ", " + engine.value("mesh", "") + " mesh, " +
            std::to_string(engine.value("cells", 0)) + " cells, " + std::to_string(engine.value("ranks", 1)) +
            " rank(s), seaprop " + engine.value("version", "") + "): the actuator disk with no hull in a stream of " +
            number(value_of(block, "stream_mps")) + " m/s below a regular head wave, encounter period " +
            number(value_of(block["wave"], "encounter_period_s")) + " s. The built-in engine ran the same case file. "
            "Neither side is tuned to the other; no tolerance applies.";
  std::string md = "| quantity | OpenFOAM | built-in engine | OpenFOAM / built-in − 1 |\n|---|---|---|---|\n";
  for (auto it = block["comparison"].begin(); it != block["comparison"].end(); ++it)
    md += "| " + it.key() + " | " + number(value_of(*it, "openfoam")) + " | " + number(value_of(*it, "builtin")) +
          " | " + percent(value_of(*it, "difference")) + " |\n";
  s.markdown = md + "\n";
  for (const auto& g : block["wave_gauges"])
    s.notes.push_back("The wave at x = " + number(value_of(g, "x_m")) + " m beside the disk: first harmonic " +
                      number(value_of(g, "first_harmonic_over_input")) + " of H/2, period error " +
                      percent(value_of(g, "period_error")) + ".");
  s.notes.push_back("Windows: OpenFOAM " + number(value_of(summary["numerics"], "analysis_start_s")) + " – " +
                    number(value_of(summary["numerics"], "analysis_end_s")) + " s; the built-in engine from " +
                    number(value_of(block, "builtin_window_start_s")) + " s (after its own ramp).");
  return s;
}

}  // namespace seaprop::report
