// Uniform resampling of a record taken at uneven times (a solver with an
// adjustable time step: interFoam's Courant-limited Δt), for the analyses
// that need a constant sample interval (harmonic_series, Welch PSD, zero
// crossings, Savitzky-Golay).
//
// Usage:
//   if (!is_uniformly_sampled(t)) record = resampled_uniform(t, x);
#pragma once

#include <vector>

namespace seaprop {

// True when every interval equals the first within 1e-6 relative (the
// tolerance harmonic_series uses).
bool is_uniformly_sampled(const std::vector<double>& times_s);

struct UniformRecord {
  std::vector<double> times_s;  // t_0 + i Δt, i = 0..n−1, from the first to the last input time
  std::vector<double> values;
  double dt_s = 0;
};

// The record linearly interpolated onto as many equally spaced times as it
// has samples, from its first to its last time: the mean interval, so no
// detail finer than the input's is invented and none is dropped on average.
// Times must increase; fewer than 2 samples are returned as they are.
UniformRecord resampled_uniform(const std::vector<double>& times_s, const std::vector<double>& values);

}  // namespace seaprop
