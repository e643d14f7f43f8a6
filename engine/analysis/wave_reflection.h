// Wave-tank analysis of gauge records: the harmonics of a wave whose
// frequency is fitted, and the separation of incident and reflected waves
// from several gauges (Mansard & Funke 1980).
//
// Usage:
//   auto fit = fit_wave_harmonics(t, eta, omega_input, t0, t1);   // a1, period
//   auto kr = separate_incident_reflected(x_gauges, first_harmonics, k);
#pragma once

#include <complex>
#include <vector>

#include "engine/common/status.h"

namespace seaprop {

// η(t) ≈ mean + Σ_{n=1..3} (a_n cos nωt + b_n sin nωt) by least squares
// (the samples may be unevenly spaced: interFoam's adjustable time step),
// over the last whole number of nominal periods inside [t0, t1], with ω
// the one in [0.95, 1.05] ω_nominal of least residual (golden section).
struct WaveHarmonics {
  double window_start_s = 0, window_end_s = 0;
  int periods = 0;                 // of the nominal period
  std::size_t samples = 0;
  double mean_m = 0;
  double omega_radps = 0;          // fitted
  double period_s = 0;             // 2π/ω fitted
  double first_amplitude_m = 0;    // √(a1² + b1²)
  double second_amplitude_m = 0;
  std::complex<double> first_complex;  // a1 − i b1: η₁ = Re[Z e^{iωt}]
  double rms_residual_m = 0;
};

// Errors (kInvalidArgument): sizes differ; times not increasing; a
// non-finite sample; ω_nominal ≤ 0; fewer than 2 nominal periods inside the
// window or fewer than 8 samples per period.
Result<WaveHarmonics> fit_wave_harmonics(const std::vector<double>& times_s, const std::vector<double>& eta_m,
                                         double nominal_omega_radps, double t0_s, double t1_s);

// The first harmonic at fixed ω of the samples in [t0, t1] (least squares
// on {1, cos, sin}): Z = a − i b, η₁ = Re[Z e^{iωt}].
Result<std::complex<double>> first_harmonic_at(const std::vector<double>& times_s, const std::vector<double>& eta_m,
                                               double omega_radps, double t0_s, double t1_s);

// Mansard & Funke (1980), the least-squares form of Goda & Suzuki's (1976)
// two-gauge method: the gauges' complex first harmonics Z_p are fitted by
// Z_p = A e^{−ikx_p} + B e^{ikx_p} (A incident in +x, B reflected), and
// K_r = |B|/|A|.
struct ReflectionEstimate {
  double incident_amplitude_m = 0;   // |A|
  double reflected_amplitude_m = 0;  // |B|
  double reflection_coefficient = 0; // |B|/|A|
  double wavenumber_radpm = 0;
  double rms_misfit_m = 0;
};

// Errors (kInvalidArgument): fewer than 3 gauges, sizes differ, k ≤ 0, or
// gauges spaced so that the fit is singular (all 2x apart by multiples of
// λ/2).
Result<ReflectionEstimate> separate_incident_reflected(const std::vector<double>& gauge_x_m,
                                                       const std::vector<std::complex<double>>& first_harmonics,
                                                       double wavenumber_radpm);

}  // namespace seaprop
