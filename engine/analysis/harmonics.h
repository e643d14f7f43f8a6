// Window statistics and harmonic analysis of sampled signals.
#pragma once

#include <vector>

namespace seaprop {

// Mean, standard deviation (population, about the mean), min, max and peak
// to peak of a sample set (thesis Table 7 layout).
struct SignalStatistics {
  double mean = 0, standard_deviation = 0, min = 0, max = 0, peak_to_peak = 0;
  std::size_t samples = 0;
};
SignalStatistics signal_statistics(const std::vector<double>& values);

// Amplitude and phase of the component at circular frequency ω:
//   x(t) ≈ mean + amplitude · cos(ω t + phase_rad).
// Computed by least squares on {1, cos ωt, sin ωt}; over a whole number of
// periods of uniformly spaced samples this is exactly the DFT coefficient
// (the thesis's Figure 41 first harmonics).
struct Harmonic {
  double mean = 0, amplitude = 0, phase_rad = 0;
};
Harmonic harmonic_at(const std::vector<double>& times_s, const std::vector<double>& values, double omega_radps);

// The last whole number of periods 2π/ω inside [t_start, t_end]: returns
// the start time of that window (t_end − N·T), or t_end when N = 0.
double whole_period_window_start(double t_start_s, double t_end_s, double omega_radps);

}  // namespace seaprop
