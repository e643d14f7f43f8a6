// The summary of a PROPELLER_BELOW_WAVES run: the disk's summary (the
// built-in engine's summary code over the plugin's series, first harmonics
// at the encounter frequency) plus a "below_waves" block: the wave the disk
// actually met (the gauge in its plane, beside it), and the disk's KT and KQ
// side by side with the built-in engine's on the same case (run here, in
// process: the first direct CFD check of its inflow model; neither side is
// tuned to the other).
#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/analysis/wave_reflection.h"
#include "engine/common/constants.h"
#include "engine/openfoam/openfoam_summary.h"
#include "engine/simulation/simulation.h"

namespace seaprop {
namespace {

using nlohmann::ordered_json;

class DiscardingSink : public SampleSink {
 public:
  Status write(const SampleBatch&) override { return Status::ok(); }
};

// The built-in engine's summary of the same case.
Result<ordered_json> builtin_summary(const CaseModel& model) {
  ASSIGN_OR_RETURN(auto simulation, Simulation::create(model.spec));
  DiscardingSink sink;
  while (!simulation->finished()) RETURN_IF_ERROR(simulation->advance(4096, sink));
  ASSIGN_OR_RETURN(std::string text, simulation->summary_json());
  return ordered_json::parse(text);
}

ordered_json wave_at_gauge(const OpenFoamCasePlan& plan, const Series& gauges, int gauge, double start_s) {
  const BelowWavesPlan& w = plan.below_waves;
  ordered_json j = {{"x_m", w.gauge_x_m[gauge]}, {"y_m", w.gauge_y_m}};
  if (gauges.rows() == 0) {
    j["error"] = "no wave-gauge samples";
    return j;
  }
  const double omega_e = kTwoPi / w.encounter_period_s;
  auto fit = fit_wave_harmonics(gauges.times_s, gauges.column(gauge), omega_e, start_s, gauges.times_s.back());
  if (!fit.is_ok()) {
    j["error"] = fit.status().message();
    return j;
  }
  j["first_harmonic_m"] = fit->first_amplitude_m;
  j["first_harmonic_over_input"] = fit->first_amplitude_m / (0.5 * w.wave_height_m);
  j["period_s"] = fit->period_s;
  j["period_error"] = fit->period_s / w.encounter_period_s - 1.0;
  j["window_start_s"] = fit->window_start_s;
  j["window_end_s"] = fit->window_end_s;
  return j;
}

double first_harmonic(const ordered_json& channel) {
  return channel.contains("first_harmonic") ? channel["first_harmonic"]["amplitude"].get<double>() : NAN;
}

// One row of the side-by-side table: CFD, built-in, their relative difference.
ordered_json compared(double cfd, double builtin) {
  return {{"openfoam", cfd}, {"builtin", builtin}, {"difference", builtin != 0 ? cfd / builtin - 1.0 : NAN}};
}

}  // namespace

Result<std::string> below_waves_summary_json(const CaseModel& model, const OpenFoamCasePlan& plan,
                                             const OpenFoamRunResult& run, const std::string& disk_summary) {
  ordered_json j = ordered_json::parse(disk_summary, nullptr, false);
  if (j.is_discarded()) return Status::internal("summary: the disk's summary is not JSON");
  const BelowWavesPlan& w = plan.below_waves;
  ordered_json block;
  block["stream_mps"] = w.current_mps;
  block["wave"] = {{"order", w.wave_order},
                   {"height_m", w.wave_height_m},
                   {"wavelength_m", w.wavelength_m},
                   {"depth_m", w.depth_m},
                   {"intrinsic_period_s", w.intrinsic_period_s},
                   {"encounter_period_s", w.encounter_period_s},
                   {"ramp_time_s", w.ramp_time_s}};
  block["disk_depth_m"] = w.disk_depth_m;
  ordered_json gauges = ordered_json::array();
  for (int g = 0; g < static_cast<int>(w.gauge_x_m.size()); ++g)
    gauges.push_back(wave_at_gauge(plan, run.wave_gauges, g, plan.analysis_start_s));
  block["wave_gauges"] = gauges;
  const ordered_json& at_disk = gauges[w.disk_gauge];

  const ordered_json& channels = j["channels"];
  auto builtin = builtin_summary(model);
  if (!builtin.is_ok()) {
    block["builtin"] = {{"error", builtin.status().message()}};
  } else {
    const ordered_json& b = (*builtin)["channels"];
    ordered_json table = ordered_json::object();
    for (const char* name : {"KT", "KQ", "J", "thrust", "torque"}) {
      table[std::string(name) + "_mean"] = compared(channels[name]["mean"].get<double>(), b[name]["mean"].get<double>());
      table[std::string(name) + "_first_harmonic"] = compared(first_harmonic(channels[name]), first_harmonic(b[name]));
    }
    // The CFD's wave reaches the disk lower than the input (numerical decay
    // over 1 λ): its first harmonics scaled to the input wave, as reported alongside.
    if (at_disk.contains("first_harmonic_over_input")) {
      const double scale = 1.0 / at_disk["first_harmonic_over_input"].get<double>();
      for (const char* name : {"KT", "KQ"})
        table[std::string(name) + "_first_harmonic_per_input_wave"] =
            compared(first_harmonic(channels[name]) * scale, first_harmonic(b[name]));
    }
    block["comparison"] = table;
    block["builtin_window_start_s"] = (*builtin)["numerics"]["analysis_start_s"];
  }
  j["below_waves"] = block;
  return j.dump(2);
}

}  // namespace seaprop
