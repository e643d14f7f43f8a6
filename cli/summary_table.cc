#include "cli/summary_table.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace seaprop::cli {
namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string pad(const std::string& s, std::size_t width) { return s.size() >= width ? s : s + std::string(width - s.size(), ' '); }

void render_channels(const nlohmann::ordered_json& channels, std::ostringstream& out) {
  const bool harmonics = !channels.empty() && channels.begin()->contains("first_harmonic");
  out << pad("channel", 28) << pad("unit", 6) << pad("mean", 14) << pad("std", 14) << pad("min", 14) << pad("max", 14)
      << pad("p2p", 14) << (harmonics ? "1st harm." : "") << "\n";
  for (auto it = channels.begin(); it != channels.end(); ++it) {
    const auto& c = *it;
    out << pad(it.key(), 28) << pad(c["unit"].get<std::string>(), 6) << pad(number(c["mean"]), 14)
        << pad(number(c["std"]), 14) << pad(number(c["min"]), 14) << pad(number(c["max"]), 14)
        << pad(number(c["p2p"]), 14);
    if (harmonics) out << number(c["first_harmonic"]["amplitude"]);
    out << "\n";
  }
}

void render_factors(const nlohmann::ordered_json& summary, std::ostringstream& out) {
  const char* keys[] = {"towed_resistance_N", "thrust_N", "torque_Nm", "n_rps", "KT", "KQ", "J_thrust_identity",
                        "t", "w", "eta0", "etaH", "etaR", "etaD"};
  const bool calm = summary.contains("propulsive_factors_calm");
  const auto& waves = summary["propulsive_factors"];
  if (waves.contains("error")) {
    out << "propulsive factors: " << waves["error"].get<std::string>() << "\n";
    return;
  }
  out << "\npropulsive factors (thrust identity, thesis Eqs. 45-50)\n";
  out << pad("", 22) << (calm ? pad("calm", 14) + "waves" : std::string("run")) << "\n";
  for (const char* key : keys) {
    out << pad(key, 22);
    if (calm) out << pad(number(summary["propulsive_factors_calm"][key]), 14);
    out << number(waves[key]) << "\n";
  }
}

}  // namespace

std::string render_summary_table(const std::string& summary_json) {
  const auto summary = nlohmann::ordered_json::parse(summary_json, nullptr, false);
  if (summary.is_discarded()) return "(summary is not valid JSON)\n";
  std::ostringstream out;
  const auto& numerics = summary["numerics"];
  out << "case " << summary["case"]["name"].get<std::string>() << ", model " << summary["engine"]["model"].get<std::string>()
      << ": " << numerics["samples"] << " samples, dt " << number(numerics["time_step_s"]) << " s, analysis window "
      << number(numerics["analysis_start_s"]) << " - " << number(numerics["analysis_end_s"]) << " s\n\n";
  render_channels(summary["channels"], out);
  render_factors(summary, out);
  if (!summary["events"].empty()) {
    out << "\nevents\n";
    for (const auto& e : summary["events"])
      out << "  t = " << pad(number(e["time_s"]) + " s", 14) << e["kind"].get<std::string>()
          << (e["detail"].get<std::string>().empty() ? "" : ": " + e["detail"].get<std::string>()) << "\n";
  }
  if (!summary["inputs_estimated"].empty()) {
    out << "\nestimated inputs\n";
    for (const auto& e : summary["inputs_estimated"])
      out << "  " << pad(e["field"].get<std::string>(), 44) << pad(number(e["value"]), 14) << e["rule"].get<std::string>() << "\n";
  }
  for (const auto& note : summary["notes"]) out << "\nnote: " << note.get<std::string>() << "\n";
  for (const auto& warning : summary["warnings"]) out << "warning: " << warning.get<std::string>() << "\n";
  return out.str();
}

}  // namespace seaprop::cli
