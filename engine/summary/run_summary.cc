#include "engine/summary/run_summary.h"

#include <cmath>
#include <span>
#include <nlohmann/json.hpp>

#include "engine/analysis/harmonics.h"
#include "engine/analysis/record_statistics.h"
#include "engine/summary/motion_summary.h"
#include "engine/common/constants.h"
#include "engine/common/version.h"
#include "engine/summary/propulsive_factors.h"
#include "engine/summary/surge_summary.h"

namespace seaprop {
namespace {

using nlohmann::ordered_json;

constexpr const char* kLimits =
    "built-in engine: potential-flow and quasi-steady propeller models; it does not solve the viscous flow, so the "
    "wake fraction and thrust deduction are inputs or empirical estimates (not predicted in waves), the wake field "
    "behind the hull and vortex structures are not resolved, and the waves' velocity at the propeller is the incident "
    "one with the wake's Doppler factor at most (no diffraction by the stern)";

// The channels measured at a point fixed in space, not on the ship: the
// wave probe (docs/engine.md §7). A point at rest sees a wave of frequency ω
// at ω itself; a point moving with the ship at speed U meets it at the
// encounter frequency ωe = ω − ω² U cos μ / g (thesis; deep water, k = ω²/g;
// head seas μ = 180°: ωe = ω + kU, docs/engine.md §1). Taken at ωe, the
// probe's first harmonic is leakage of its own wave (0.0015 m for the 0.0595 m
// amplitude of DTC case 3), so its harmonic is at ω.
bool earth_fixed(const std::string& channel) { return channel == "wave_probe"; }

// The first harmonic at `omega` over whole periods of it ending at the last sample.
ordered_json first_harmonic_json(const Series& series, std::size_t channel, std::size_t first, double omega,
                                 bool encounter) {
  const double t_end = series.times_s.back();
  const double start = whole_period_window_start(series.times_s[first], t_end, omega);
  const std::size_t row = series.first_row_at(start - 1e-9);
  std::vector<double> times(series.times_s.begin() + static_cast<std::ptrdiff_t>(row), series.times_s.end());
  const Harmonic h = harmonic_at(times, series.column(channel, row), omega);
  const double periods = std::round((t_end - start) * omega / kTwoPi);
  ordered_json j = {{"amplitude", h.amplitude}, {"phase_deg", h.phase_rad * 180.0 / kPi}};
  if (encounter) {
    j["omega_e_radps"] = omega;
    j["window_start_s"] = start;
    j["encounter_periods"] = periods;
  } else {
    j["omega_radps"] = omega;
    j["frequency"] = "absolute: the wave's own frequency, as a probe at rest sees it";
    j["window_start_s"] = start;
    j["periods"] = periods;
  }
  return j;
}

ordered_json channel_json(const Series& series, std::size_t channel, std::size_t first, const SummaryCase& model) {
  const auto values = series.column(channel, first);
  const SignalStatistics s = signal_statistics(values);
  ordered_json j = {{"unit", series.channels[channel].unit},
                    {"description", series.channels[channel].description},
                    {"mean", s.mean},
                    {"std", s.standard_deviation},
                    {"min", s.min},
                    {"max", s.max},
                    {"p2p", s.peak_to_peak}};
  if (model.sea == SeaKind::kRegular) {
    j["first_harmonic"] = earth_fixed(series.channels[channel].name) && model.regular
                              ? first_harmonic_json(series, channel, first, model.regular->omega_radps(), false)
                              : first_harmonic_json(series, channel, first, model.encounter_frequency_radps, true);
  }
  return j;
}

ordered_json factors_json(const PropulsiveFactors& f, const SummaryCase& model) {
  return {{"window_start_s", f.window_start_s},
          {"window_end_s", f.window_end_s},
          {"towed_resistance_N", f.towed_resistance_n},
          {"resistance_with_propeller_N", f.resistance_with_propeller_n},
          {"thrust_N", f.thrust_n},
          {"torque_Nm", f.torque_nm},
          {"n_rps", f.rps},
          {"speed_mps", f.speed_mps},
          {"KT", f.kt},
          {"KQ", f.kq},
          {"J_thrust_identity", f.advance_ratio},
          {"t", f.thrust_deduction},
          {"w", f.wake_fraction},
          {"eta0", f.eta0},
          {"etaH", f.eta_h},
          {"etaR", f.eta_r},
          {"etaD", f.eta_d},
          {"t_input", model.thrust_deduction_input},
          {"w_input", model.wake_fraction_input},
          {"method", "thrust identity, thesis Eqs. 45-50: instantaneous w, eta0, etaR averaged; t from window means "
                     "(Eq. 48); etaH = (1 - t)/(1 - w)"}};
}

// The sea the components realise: Hs = 4√m0, Tz = 2π√(m0/m2) with
// m_n = Σ ωⁿ a²/2, and Tp at the component of the largest density
// (a²/2)/Δω, Δω between the neighbours' midpoints (any spacing).
ordered_json discretised_sea_json(std::span<const WaveComponent> components) {
  double m0 = 0, m2 = 0, peak_density = -1, peak_omega = 0;
  for (std::size_t i = 0; i < components.size(); ++i) {
    const WaveComponent& c = components[i];
    const double variance = 0.5 * c.amplitude_m * c.amplitude_m;
    m0 += variance;
    m2 += c.omega_radps * c.omega_radps * variance;
    // Δω: half the distance between the neighbours; at an end, to the one neighbour.
    const std::size_t lo = i > 0 ? i - 1 : i, hi = i + 1 < components.size() ? i + 1 : i;
    const double width = hi > lo ? (components[hi].omega_radps - components[lo].omega_radps) / double(hi - lo) : 1.0;
    if (width > 0 && variance / width > peak_density) {
      peak_density = variance / width;
      peak_omega = c.omega_radps;
    }
  }
  ordered_json j = {{"H13_m", 4.0 * std::sqrt(m0)}, {"Tz_s", kTwoPi * std::sqrt(m0 / m2)}};
  j["Tp_s"] = peak_omega > 0 ? kTwoPi / peak_omega : 0.0;
  if (!components.empty())
    j["omega_band_radps"] = {components.front().omega_radps, components.back().omega_radps};
  return j;
}

ordered_json environment_json(const SummaryCase& model, const Series& series, std::size_t first) {
  ordered_json env;
  if (model.sea == SeaKind::kCalm) return {{"kind", "calm"}};
  if (model.regular) {
    const RegularWave& w = *model.regular;
    env = {{"kind", "regular"},
           {"height_m", w.height_m()},
           {"period_s", w.period_s()},
           {"wavelength_m", w.wavelength_m()},
           {"wavelength_over_lpp", w.wavelength_m() / model.lpp_m},
           {"given", w.given() == RegularWave::GivenQuantity::kPeriod ? "period" : "wavelength"},
           {"omega_e_radps", model.encounter_frequency_radps},
           {"omega_e_at", model.surge ? "the mean speed of the analysis window (free surge)" : "the case speed"},
           {"encounter_period_s", kTwoPi / model.encounter_frequency_radps}};
  } else {
    const WaveSpectrum& s = *model.spectrum;
    env = {{"kind", "irregular"},
           {"spectrum", s.description()},
           {"components", model.components.size()},
           {"theory",
            {{"H13_m", s.significant_height_m()}, {"Tz_s", s.zero_crossing_period_s()}, {"Tp_s", s.peak_period_s()}}}};
    env["discretised"] = discretised_sea_json(model.components);
    if (model.repetition_period_s) env["repetition_period_s"] = *model.repetition_period_s;
  }
  env["wave_velocity_at_propeller"] = {
      {"model", model.wave_inflow_model},
      {"rms_velocity_factor", model.wave_inflow_velocity_factor},
      {"rule", model.wave_inflow_model == "wake_doppler"
                   ? "orbital velocity x omega / (omega + k w U) per component: the wake's water meets the wave's "
                     "pressure at a Doppler-shifted frequency (engine/propeller/wake_wave_velocity.h)"
                   : "the incident wave's velocity, as without a hull"}};
  // Table 5 layout: the record's H1/3 and Tz against the spectrum's. The
  // earth-fixed probe sees absolute frequencies, as the thesis's 2-D tank.
  if (auto c = series.channel_index("wave_probe")) {
    const double dt = model.time_step_s * model.output_every_steps;
    auto record = record_statistics(series.column(*c, first), dt);
    if (record.is_ok())
      env["record_at_probe"] = {{"H13_m", record->significant_height_m}, {"Tz_s", record->zero_crossing_period_s},
                             {"duration_s", record->duration_s}};
  }
  return env;
}

}  // namespace

// With free surge in a regular wave the ship meets the wave at ω + k Ū, Ū
// its mean speed in the analysis window, not at the case speed's ωe (the
// disk moves through the field with the surge offset): the harmonics are
// taken there, and the case is read through that frequency.
SummaryCase with_encounter_at_mean_speed(const SummaryCase& model, const Series& series, std::size_t first) {
  SummaryCase analysed = model;
  const auto speed = series.channel_index("speed");
  if (!model.surge || !model.regular || !speed) return analysed;
  const double mean_speed = signal_statistics(series.column(*speed, first)).mean;
  analysed.encounter_frequency_radps = model.regular->omega_radps() + model.regular->wavenumber_radpm() * mean_speed;
  return analysed;
}

Result<std::string> run_summary_json(const SummaryInputs& in) {
  const Series& series = *in.series;
  if (series.rows() == 0) return Status::failed_precondition("summary: no samples");
  const std::size_t first = series.first_row_at(in.model->analysis_start_s - 1e-9);
  if (first >= series.rows()) return Status::failed_precondition("summary: the analysis window holds no samples");
  const SummaryCase model = with_encounter_at_mean_speed(*in.model, series, first);
  ordered_json j;
  j["engine"] = {{"backend", in.backend}, {"version", build_version()}, {"physics_version", kPhysicsVersion},
                 {"model", in.model_name}};
  const ordered_json settings = ordered_json::parse(in.backend_settings_json, nullptr, /*allow_exceptions=*/false);
  if (!settings.is_object()) return Status::internal("summary: backend settings are not a JSON object");
  for (const auto& [key, value] : settings.items()) j["engine"][key] = value;
  j["case"] = {{"name", model.case_name}};
  j["numerics"] = {{"time_step_s", model.time_step_s},       {"duration_s", model.step_count * model.time_step_s},
                   {"output_every_steps", model.output_every_steps}, {"samples", series.rows()},
                   {"analysis_start_s", series.times_s[first]},     {"analysis_end_s", series.times_s.back()}};
  ordered_json channels = ordered_json::object();
  for (std::size_t c = 0; c < series.channels.size(); ++c)
    channels[series.channels[c].name] = channel_json(series, c, first, model);
  j["channels"] = channels;

  const double rho = model.water_density_kgpm3, d = model.diameter_m;
  auto waves = thrust_identity_factors(series, first, series.rows(), *model.open_water, rho, d);
  if (waves.is_ok()) j["propulsive_factors"] = factors_json(*waves, model);
  else j["propulsive_factors"] = {{"error", waves.status().message()}};
  if (model.sea != SeaKind::kCalm && model.calm_run_in_s > model.activation_time_s) {
    const std::size_t calm_first = series.first_row_at(model.activation_time_s + 0.5 * (model.calm_run_in_s - model.activation_time_s));
    const std::size_t calm_last = series.first_row_at(model.calm_run_in_s);
    auto calm = thrust_identity_factors(series, calm_first, calm_last, *model.open_water, rho, d);
    if (calm.is_ok()) j["propulsive_factors_calm"] = factors_json(*calm, model);
  }
  j["environment"] = environment_json(model, series, first);
  j["motions"] = motion_summary_json(model, series, first);
  std::vector<std::string> surge_notes;
  if (model.surge) j["surge"] = surge_summary_json(model, series, first, surge_notes);
  ordered_json events = ordered_json::array();
  for (const auto& e : *in.events) events.push_back({{"kind", e.kind}, {"time_s", e.time_s}, {"step", e.step}, {"detail", e.detail}});
  j["events"] = events;
  ordered_json estimates = ordered_json::array();
  for (const auto& e : model.estimates) estimates.push_back({{"field", e.field}, {"value", e.value}, {"rule", e.rule}});
  j["inputs_estimated"] = estimates;
  j["sources"] = {{"resistance", model.resistance_source}, {"open_water", model.open_water->source()}};
  ordered_json notes = in.model_notes;
  if (model.ship_response != nullptr)
    for (const auto& note : model.ship_response->notes())  // each once under "motions: "
      notes.push_back(note.rfind("motions: ", 0) == 0 ? note : "motions: " + note);
  for (auto& note : surge_notes) notes.push_back(std::move(note));
  if (in.backend == "builtin")
    notes.push_back(std::string(kLimits) + (model.ship_response && model.ship_response->has_motions()
                                                ? "; heave and pitch are linear (strip theory, superposed per component)"
                                                : "; heave and pitch are held in this run"));
  else
    notes.push_back(in.backend_limits);
  j["notes"] = notes;
  j["warnings"] = std::vector<std::string>(model.warnings.begin(), model.warnings.end());
  return j.dump(2);
}

}  // namespace seaprop
