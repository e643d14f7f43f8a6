#include "cli/summary_table.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/value_format.h"

namespace seaprop::cli {
namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string pad(const std::string& s, std::size_t width) { return s.size() >= width ? s : s + std::string(width - s.size(), ' '); }

// Each statistic to its channel's precision (cli/value_format.h): the
// std and harmonic of a constant channel are round-off, printed as 0.
void render_channels(const nlohmann::ordered_json& channels, std::ostringstream& out) {
  const bool harmonics = !channels.empty() && channels.begin()->contains("first_harmonic");
  out << pad("channel", 28) << pad("unit", 6) << pad("mean", 14) << pad("std", 14) << pad("min", 14) << pad("max", 14)
      << pad("p2p", 14) << (harmonics ? "1st harm." : "") << "\n";
  for (auto it = channels.begin(); it != channels.end(); ++it) {
    const auto& c = *it;
    const double scale = channel_scale(c["min"], c["max"]);
    out << pad(it.key(), 28) << pad(c["unit"].get<std::string>(), 6);
    for (const char* stat : {"mean", "std", "min", "max", "p2p"}) out << pad(format_value(c[stat], scale), 14);
    if (harmonics && c.contains("first_harmonic")) out << format_value(c["first_harmonic"]["amplitude"], scale);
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

void render_motions(const nlohmann::ordered_json& summary, std::ostringstream& out) {
  if (!summary.contains("motions") || !summary["motions"].contains("table7")) return;
  const auto& m = summary["motions"];
  out << "\nmotions (" << m["mode"].get<std::string>() << "; Table 7 layout)\n";
  out << pad("", 22) << pad("mean", 14) << pad("std", 14) << "p2p\n";
  for (const char* key : {"pitch_deg", "heave_m"})
    out << pad(key, 22) << pad(number(m["table7"][key]["mean"]), 14) << pad(number(m["table7"][key]["std"]), 14)
        << number(m["table7"][key]["p2p"]) << "\n";
  const auto& added = m["added_resistance"];
  out << pad("added resistance", 22) << number(added["mean_N"]) << " N";
  if (added.contains("over_towed_resistance")) out << " (" << number(100 * double(added["over_towed_resistance"])) << " % of towed)";
  out << "\n";
  if (m.contains("rao")) {
    out << "RAO at omega_e " << number(m["rao"]["omega_e_radps"]) << " rad/s   from series (amp, phase deg)   frequency domain\n";
    for (const char* key : {"heave_over_zeta", "pitch_over_k_zeta"}) {
      const auto& r = m["rao"][key];
      out << "  " << pad(key, 20) << pad(number(r["from_series"]["amplitude"]) + ", " + number(r["from_series"]["phase_deg"]), 32)
          << number(r["frequency_domain"]["amplitude"]) << ", " << number(r["frequency_domain"]["phase_deg"]) << "\n";
    }
  }
  if (m.contains("spectra")) {
    out << "Welch PSD            peak omega rad/s   m0\n";
    for (auto it = m["spectra"].begin(); it != m["spectra"].end(); ++it) {
      if (!it->is_object() || !it->contains("m0")) continue;
      out << "  " << pad(it.key(), 20) << pad(it->contains("peak_omega_radps") ? number((*it)["peak_omega_radps"]) : "-", 19)
          << number((*it)["m0"]) << "\n";
    }
  }
}

std::string percent(const nlohmann::ordered_json& fraction) { return number(100.0 * double(fraction)) + " %"; }

// The openfoam WAVE_TANK summary: the verification figures instead of the
// propeller's channel table and factors.
void render_wave_tank(const nlohmann::ordered_json& tank, std::ostringstream& out) {
  const auto& in = tank["input"];
  out << "wave tank: " << in["wave_model"].get<std::string>() << " H " << number(in["height_m"]) << " m, T "
      << number(in["period_s"]) << " s, lambda " << number(in["wavelength_m"]) << " m, depth " << number(in["depth_m"])
      << " m (kh " << number(in["kh"]) << "); tank " << number(tank["tank"]["length_m"]) << " m, sponge from "
      << number(tank["tank"]["sponge_start_m"]) << " m\n\n";
  const auto& mid = tank["mid_tank"];
  out << "mid-tank gauge " << mid["gauge"] << " at x = " << number(mid["x_m"]) << " m ("
      << number(mid["x_over_wavelength"]) << " lambda)\n";
  out << pad("", 30) << pad("a1/(H/2)", 12) << pad("error", 12) << pad("a2/(H/2)", 12) << pad("period s", 12)
      << pad("error", 12) << "window s\n";
  for (const char* window : {"incident", "late"}) {
    if (!mid.contains(window)) continue;
    const auto& w = mid[window];
    out << pad(std::string(window) == "incident" ? "  incident wave only" : "  with the reflection (late)", 30)
        << pad(number(w["first_harmonic_over_input"]), 12) << pad(percent(w["first_harmonic_error"]), 12)
        << pad(number(w["second_harmonic_over_input"]), 12) << pad(number(w["period_s"]), 12)
        << pad(percent(w["period_error"]), 12) << number(w["window_start_s"]) << " - " << number(w["window_end_s"])
        << " (" << w["periods"] << " T)\n";
  }
  if (mid.contains("error")) out << "  " << mid["error"].get<std::string>() << "\n";
  const auto& r = tank["reflection"];
  out << "\nreflection: ";
  if (r.contains("error")) out << r["error"].get<std::string>() << "\n";
  else
    out << "Kr = " << number(r["reflection_coefficient"]) << " (incident " << number(r["incident_amplitude_m"])
        << " m, reflected " << number(r["reflected_amplitude_m"]) << " m, " << number(r["window_start_s"]) << " - "
        << number(r["window_end_s"]) << " s)\n";
  out << "  " << r["method"].get<std::string>() << "\n\nfirst harmonic / (H/2) along the tank, incident wave only\n";
  for (const auto& g : tank["gauges"])
    out << "  x = " << pad(number(g["x_m"]) + " m", 12) << pad(number(g["first_harmonic_over_input"]), 10)
        << "period " << percent(g["period_error"]) << "\n";
}

// The openfoam PROPELLER_BELOW_WAVES block: the wave met beside the disk,
// and the disk's loads beside the built-in engine's on the same case.
void render_below_waves(const nlohmann::ordered_json& block, std::ostringstream& out) {
  out << "\nbelow waves: stream " << number(block["stream_mps"]) << " m/s, encounter period "
      << number(block["wave"]["encounter_period_s"]) << " s, disk centre " << number(block["disk_depth_m"])
      << " m below the still water\n";
  for (const auto& g : block["wave_gauges"]) {
    out << "  wave at x = " << pad(number(g["x_m"]) + " m", 12);
    if (g.contains("error")) out << g["error"].get<std::string>() << "\n";
    else out << "a1/(H/2) " << pad(number(g["first_harmonic_over_input"]), 12) << "period " << percent(g["period_error"]) << "\n";
  }
  if (!block.contains("comparison")) {
    if (block.contains("builtin")) out << "  built-in engine: " << block["builtin"]["error"].get<std::string>() << "\n";
    return;
  }
  out << "\n" << pad("", 36) << pad("openfoam", 14) << pad("builtin", 14) << "difference\n";
  for (auto it = block["comparison"].begin(); it != block["comparison"].end(); ++it)
    out << "  " << pad(it.key(), 34) << pad(number((*it)["openfoam"]), 14) << pad(number((*it)["builtin"]), 14)
        << percent((*it)["difference"]) << "\n";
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
  if (summary.contains("wave_tank")) {
    render_wave_tank(summary["wave_tank"], out);
  } else {
    render_channels(summary["channels"], out);
    render_factors(summary, out);
    render_motions(summary, out);
    if (summary.contains("below_waves")) render_below_waves(summary["below_waves"], out);
  }
  if (!summary["events"].empty()) {
    out << "\nevents\n";
    for (const auto& e : summary["events"])
      out << "  t = " << pad(number(e["time_s"]) + " s", 14) << e["kind"].get<std::string>()
          << (e["detail"].get<std::string>().empty() ? "" : ": " + e["detail"].get<std::string>()) << "\n";
  }
  if (!summary["inputs_estimated"].empty()) {
    out << "\nestimated inputs\n";
    // The field column as wide as its longest name, so no value runs into it.
    std::size_t field_width = 0;
    for (const auto& e : summary["inputs_estimated"]) field_width = std::max(field_width, e["field"].get<std::string>().size());
    for (const auto& e : summary["inputs_estimated"])
      out << "  " << pad(e["field"].get<std::string>(), field_width + 2) << pad(number(e["value"]), 14)
          << e["rule"].get<std::string>() << "\n";
  }
  for (const auto& note : summary["notes"]) out << "\nnote: " << note.get<std::string>() << "\n";
  for (const auto& warning : summary["warnings"]) out << "warning: " << warning.get<std::string>() << "\n";
  return out.str();
}

}  // namespace seaprop::cli
