// The summary of a WAVE_TANK run: the tank's verification figures (first
// harmonic and period at mid-tank while only the incident wave is there,
// every gauge's, the reflection coefficient) beside the usual engine, case,
// numerics and channel blocks.
#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/analysis/harmonics.h"
#include "engine/analysis/wave_reflection.h"
#include "engine/common/constants.h"
#include "engine/common/version.h"
#include "engine/openfoam/openfoam_dictionaries.h"
#include "engine/openfoam/openfoam_summary.h"

namespace seaprop {
namespace {

using nlohmann::ordered_json;

// The window at gauge x where only the incident wave is there: after the
// ramp and the front's arrival plus a period, before the wall's first
// reflection (the front at c_g) comes back.
std::pair<double, double> incident_window(const WaveTankPlan& t, double x, double end_s) {
  return {t.ramp_time_s + x / t.group_velocity_mps + t.wave_period_s,
          std::min((2.0 * t.length_m - x) / t.group_velocity_mps, end_s)};
}

ordered_json harmonics_json(const WaveHarmonics& h, const WaveTankPlan& t) {
  const double half_height = 0.5 * t.wave_height_m;
  return {{"window_start_s", h.window_start_s},
          {"window_end_s", h.window_end_s},
          {"periods", h.periods},
          {"samples", h.samples},
          {"first_harmonic_m", h.first_amplitude_m},
          {"first_harmonic_over_input", h.first_amplitude_m / half_height},
          {"first_harmonic_error", h.first_amplitude_m / half_height - 1.0},
          {"second_harmonic_over_input", h.second_amplitude_m / half_height},
          {"period_s", h.period_s},
          {"period_error", h.period_s / t.wave_period_s - 1.0},
          {"mean_level_m", h.mean_m}};
}

ordered_json mid_tank_json(const WaveTankPlan& t, const Series& series, double end_s) {
  const double x = t.gauge_x_m[t.mid_gauge];
  const double omega = kTwoPi / t.wave_period_s;
  ordered_json mid = {{"gauge", t.mid_gauge + 1}, {"x_m", x}, {"x_over_wavelength", x / t.wavelength_m}};
  const double start = t.incident_window_start_s, stop = std::min(t.incident_window_end_s, end_s);
  auto fit = fit_wave_harmonics(series.times_s, series.column(t.mid_gauge), omega, start, stop);
  if (!fit.is_ok()) mid["error"] = "incident-wave window: " + fit.status().message();
  else mid["incident"] = harmonics_json(*fit, t);
  auto late = fit_wave_harmonics(series.times_s, series.column(t.mid_gauge), omega,
                                 t.reflection_window_start_s, end_s);
  if (late.is_ok()) mid["late"] = harmonics_json(*late, t);
  return mid;
}

ordered_json gauges_json(const WaveTankPlan& t, const Series& series, double end_s) {
  ordered_json gauges = ordered_json::array();
  const double omega = kTwoPi / t.wave_period_s;
  for (std::size_t g = 0; g < t.gauge_x_m.size(); ++g) {
    const auto [start, stop] = incident_window(t, t.gauge_x_m[g], end_s);
    auto fit = fit_wave_harmonics(series.times_s, series.column(g), omega, start, stop);
    if (!fit.is_ok()) continue;
    gauges.push_back({{"gauge", g + 1},
                      {"x_m", t.gauge_x_m[g]},
                      {"first_harmonic_over_input", fit->first_amplitude_m / (0.5 * t.wave_height_m)},
                      {"period_error", fit->period_s / t.wave_period_s - 1.0}});
  }
  return gauges;
}

ordered_json reflection_json(const WaveTankPlan& t, const Series& series, double end_s) {
  const double period = t.wave_period_s, omega = kTwoPi / period;
  const int periods = static_cast<int>(std::floor((end_s - t.reflection_window_start_s) / period + 1e-9));
  ordered_json r = {{"method", "Mansard & Funke (1980) least squares over the gauges " +
                                   std::to_string(t.reflection_first_gauge + 1) + " - " +
                                   std::to_string(t.reflection_last_gauge + 1) + " (1.5 - 2.5 wavelengths)"}};
  if (periods < 2) {
    r["error"] = "not measured: the reflected wave has passed the gauges for fewer than 2 periods by the end time (run "
                 "to at least " + std::to_string(t.reflection_window_start_s + 2 * period) + " s)";
    return r;
  }
  const double start = end_s - periods * period;
  std::vector<double> x;
  std::vector<std::complex<double>> z;
  for (int g = t.reflection_first_gauge; g <= t.reflection_last_gauge; ++g) {
    auto h = first_harmonic_at(series.times_s, series.column(g), omega, start, end_s);
    if (!h.is_ok()) {
      r["error"] = h.status().message();
      return r;
    }
    x.push_back(t.gauge_x_m[g]);
    z.push_back(*h);
  }
  const double k = kTwoPi / t.wavelength_m;
  auto estimate = separate_incident_reflected(x, z, k);
  if (!estimate.is_ok()) {
    r["error"] = estimate.status().message();
    return r;
  }
  r["window_start_s"] = start;
  r["window_end_s"] = end_s;
  r["periods"] = periods;
  r["wavenumber_radpm"] = k;
  r["incident_amplitude_m"] = estimate->incident_amplitude_m;
  r["reflected_amplitude_m"] = estimate->reflected_amplitude_m;
  r["reflection_coefficient"] = estimate->reflection_coefficient;
  r["rms_misfit_m"] = estimate->rms_misfit_m;
  return r;
}

ordered_json channels_json(const Series& series, double start_s) {
  ordered_json channels = ordered_json::object();
  const std::size_t first = series.first_row_at(start_s - 1e-9);
  for (std::size_t c = 0; c < series.channels.size(); ++c) {
    const SignalStatistics s = signal_statistics(series.column(c, first));
    channels[series.channels[c].name] = {{"unit", series.channels[c].unit},
                                         {"description", series.channels[c].description},
                                         {"mean", s.mean},
                                         {"std", s.standard_deviation},
                                         {"min", s.min},
                                         {"max", s.max},
                                         {"p2p", s.peak_to_peak}};
  }
  return channels;
}

ordered_json engine_json(const OpenFoamCasePlan& plan, const OpenFoamRunResult& run) {
  const WaveTankPlan& t = plan.wave_tank;
  return {{"backend", "openfoam"},
          {"version", build_version()},
          {"physics_version", kPhysicsVersion},
          {"model", "none"},
          {"domain", "WAVE_TANK"},
          {"solver", openfoam_solver(plan)},
          {"turbulence", "laminar"},
          {"wave_model", t.wave_model},
          {"mesh", mesh_preset_name(plan.mesh)},
          {"mesh_refinement_ratio", kMeshRefinementRatio},
          {"cells", plan.cell_count()},
          {"cells_per_wavelength", t.x_cells / (t.length_m / t.wavelength_m)},
          {"cells_per_wave_height", t.z_segments[1].cells / (t.band_half_height_m / t.wave_height_m)},
          {"ranks", plan.ranks},
          {"max_courant", plan.max_courant},
          {"max_time_step_s", t.max_time_step_s},
          {"solver_steps", run.solver_steps},
          {"solver_wall_s", run.solver_wall_s},
          {"seconds_per_step", run.solver_steps > 0 ? run.solver_wall_s / run.solver_steps : 0.0}};
}

}  // namespace

Result<std::string> wave_tank_summary_json(const CaseModel& model, const OpenFoamCasePlan& plan,
                                           const OpenFoamRunResult& run) {
  const Series& series = run.series;
  if (series.rows() == 0) return Status::failed_precondition("summary: no samples");
  const WaveTankPlan& t = plan.wave_tank;
  const double end_s = series.times_s.back();
  ordered_json j;
  j["engine"] = engine_json(plan, run);
  j["case"] = {{"name", model.spec.name()}};
  j["numerics"] = {{"time_step_s", end_s / std::max<std::int64_t>(run.solver_steps, 1)},
                   {"duration_s", end_s},
                   {"output_every_steps", 1},
                   {"samples", series.rows()},
                   {"analysis_start_s", t.incident_window_start_s},
                   {"analysis_end_s", end_s}};
  j["channels"] = channels_json(series, t.incident_window_start_s);
  j["wave_tank"] = {
      {"input",
       {{"wave_model", t.wave_model},
        {"height_m", t.wave_height_m},
        {"period_s", t.wave_period_s},
        {"wavelength_m", t.wavelength_m},
        {"depth_m", t.depth_m},
        {"kh", kTwoPi / t.wavelength_m * t.depth_m},
        {"steepness", t.wave_height_m / t.wavelength_m},
        {"ramp_time_s", t.ramp_time_s},
        {"group_velocity_mps", t.group_velocity_mps}}},
      {"tank",
       {{"length_m", t.length_m}, {"sponge_start_m", t.sponge_start_m}, {"gauges", t.gauge_x_m.size()},
        {"gauge_spacing_m", t.gauge_x_m[1] - t.gauge_x_m[0]}}},
      {"mid_tank", mid_tank_json(t, series, end_s)},
      {"gauges", gauges_json(t, series, end_s)},
      {"reflection", reflection_json(t, series, end_s)}};
  // omega_e_radps: the frequency a gauge fixed in the tank sees (what
  // `seaprop analyze` takes its harmonics at).
  j["environment"] = {{"kind", "regular"}, {"height_m", t.wave_height_m}, {"period_s", t.wave_period_s},
                      {"wavelength_m", t.wavelength_m}, {"omega_e_radps", kTwoPi / t.wave_period_s}};
  j["events"] = ordered_json::array();
  j["inputs_estimated"] = ordered_json::array();
  ordered_json notes = plan.notes;
  notes.push_back("openfoam backend, WAVE_TANK: laminar VOF (interFoam) of the wave alone; the wave is the " +
                  t.wave_model + " inlet's, ramped over " + std::to_string(t.ramp_time_s) +
                  " s; the first harmonic is measured while only the incident wave is at the gauge");
  j["notes"] = notes;
  j["warnings"] = ordered_json::array();
  return j.dump(2);
}

}  // namespace seaprop
