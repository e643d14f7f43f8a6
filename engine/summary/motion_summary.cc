#include "engine/summary/motion_summary.h"

#include <cmath>
#include <complex>

#include "engine/analysis/harmonics.h"
#include "engine/analysis/welch_psd.h"
#include "engine/common/constants.h"

namespace seaprop {
namespace {

using nlohmann::ordered_json;

double degrees(double rad) { return rad * 180.0 / kPi; }

// Into (−180°, 180°].
double wrapped_deg(double rad) {
  double d = std::fmod(degrees(rad), 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

ordered_json statistics_json(const std::vector<double>& values, double factor) {
  const SignalStatistics s = signal_statistics(values);
  return {{"mean", factor * s.mean}, {"std", factor * s.standard_deviation}, {"p2p", factor * s.peak_to_peak}};
}

// RAOs from the series over the last whole number of encounter periods.
ordered_json rao_json(const SummaryCase& model, const Series& series, std::size_t first, std::size_t heave,
                      std::size_t pitch) {
  const WaveComponent& wave = model.components.front();
  const ShipResponseAtFrequency& fd = model.component_responses.front();
  const double we = model.encounter_frequency_radps, k = wave.wavenumber_radpm, a = wave.amplitude_m;
  const double start = whole_period_window_start(series.times_s[first], series.times_s.back(), we);
  const std::size_t row = series.first_row_at(start - 1e-9);
  const std::vector<double> times(series.times_s.begin() + static_cast<std::ptrdiff_t>(row), series.times_s.end());
  // Phase of the elevation at the CG: ζ_cg = a cos(ωe t + k x_cg + φ) (wave_field.h).
  const double wave_phase = k * model.ship_response->centre_of_gravity_m().x() + wave.phase_rad;
  auto one = [&](std::size_t channel, double norm, std::complex<double> frequency_domain) {
    const Harmonic h = harmonic_at(times, series.column(channel, row), we);
    return ordered_json{{"from_series", {{"amplitude", h.amplitude / norm}, {"phase_deg", wrapped_deg(h.phase_rad - wave_phase)}}},
                        {"frequency_domain", {{"amplitude", std::abs(frequency_domain) * a / norm},
                                              {"phase_deg", wrapped_deg(std::arg(frequency_domain))}}}};
  };
  return {{"omega_e_radps", we},
          {"wave_amplitude_m", a},
          {"wavenumber_radpm", k},
          {"window_start_s", start},
          {"heave_over_zeta", one(heave, a, fd.heave_per_amplitude)},
          {"pitch_over_k_zeta", one(pitch, k * a, fd.pitch_per_amplitude)},
          {"phase", "of the motion's first harmonic relative to the wave crest at the CG, e^{+i omega_e t}"}};
}

ordered_json spectrum_json(const Series& series, std::size_t channel, std::size_t first, double dt) {
  const std::vector<double> values = series.column(channel, first);
  WelchOptions options;
  options.segment_samples = std::min<std::size_t>(256, values.size());
  auto psd = welch_psd(values, dt, options);
  if (!psd.is_ok()) return {{"error", psd.status().message()}};
  auto peak = spectral_peak(*psd, psd->d_frequency_hz * 0.5);
  ordered_json j = {{"m0", spectral_variance(*psd)},
                    {"segment_samples", psd->segment_samples},
                    {"segments", psd->segments},
                    {"d_omega_radps", psd->d_omega_radps}};
  if (peak.is_ok()) j["peak_omega_radps"] = peak->omega_radps;
  return j;
}

}  // namespace

ordered_json motion_summary_json(const SummaryCase& model, const Series& series, std::size_t first) {
  const auto heave = series.channel_index("heave"), pitch = series.channel_index("pitch");
  const auto added = series.channel_index("resistance_added"), power = series.channel_index("power");
  const bool moving = model.ship_response && model.ship_response->has_motions();
  ordered_json j = {{"mode", moving ? "strip theory, superposed over the wave components" : "held"}};
  if (!heave || !pitch || !added || !power) return j;
  j["table7"] = {{"pitch_deg", statistics_json(series.column(*pitch, first), 180.0 / kPi)},
                 {"heave_m", statistics_json(series.column(*heave, first), 1.0)},
                 {"note", "pitch + bow down (the thesis's trim is + bow up)"}};
  const auto towed = series.channel_index("resistance_towed");
  const double mean_added = signal_statistics(series.column(*added, first)).mean;
  j["added_resistance"] = {{"mean_N", mean_added}};
  if (towed)
    j["added_resistance"]["over_towed_resistance"] = mean_added / signal_statistics(series.column(*towed, first)).mean;
  if (!model.ship_response) return j;
  if (model.sea == SeaKind::kRegular) {
    j["added_resistance"]["per_zeta2_N_per_m2"] = model.component_responses.front().added_resistance_n_per_m2;
    if (moving) j["rao"] = rao_json(model, series, first, *heave, *pitch);
  } else if (model.sea == SeaKind::kIrregular) {
    const double dt = model.time_step_s * model.output_every_steps;
    j["spectra"] = {{"method", "Welch (Hann, 50 % overlap), analysis window"},
                    {"power_W2", spectrum_json(series, *power, first, dt)}};
    if (moving) {
      j["spectra"]["heave_m2"] = spectrum_json(series, *heave, first, dt);
      j["spectra"]["pitch_rad2"] = spectrum_json(series, *pitch, first, dt);
    }
    // Newman's slowly varying drift: its spread and where its wave-group
    // content sits (the difference frequencies, below the wave spectrum).
    if (model.slowly_varying_drift) {
      j["added_resistance"]["slowly_varying"] = statistics_json(series.column(*added, first), 1.0);
      j["spectra"]["resistance_added_N2"] = spectrum_json(series, *added, first, dt);
    }
  }
  return j;
}

}  // namespace seaprop
