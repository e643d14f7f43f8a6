// Harmonics 1..N of a known fundamental (e.g. the encounter frequency ωe or
// the shaft rate) over the last whole number of fundamental periods of a
// uniformly sampled series (thesis Figure 41: first harmonics by DFT).
//
//   x(t) ≈ mean + Σ_k A_k cos(k ω t + φ_k),   k = 1..N.
//
// Each harmonic is harmonic_at(k ω) on the window. Over a whole number of
// periods of uniformly spaced samples, with the period a whole number of
// sample intervals, the basis {1, cos kωt, sin kωt} is orthogonal, so these
// separate fits equal the DFT bins and the joint least-squares fit exactly;
// otherwise harmonics leak into each other by O(1/periods).
//
// Usage:
//   auto h = harmonic_series(t, thrust_N, omega_e, 3);
//   if (h.is_ok()) first = h->harmonics[0].amplitude;
#pragma once

#include <cstddef>
#include <vector>

#include "engine/analysis/harmonics.h"
#include "engine/common/status.h"

namespace seaprop {

struct HarmonicComponent {
  int order = 0;           // k
  double omega_radps = 0;  // k ω
  double amplitude = 0;    // A_k
  double phase_rad = 0;    // φ_k, in (−π, π], relative to t = 0
};

struct HarmonicSeries {
  double fundamental_radps = 0;
  double window_start_s = 0;  // first sample of the window
  double window_end_s = 0;    // window_start + periods · 2π/ω (one sample past the last)
  int periods = 0;
  std::size_t samples = 0;
  double mean = 0;                           // sample mean over the window
  std::vector<HarmonicComponent> harmonics;  // orders 1..N
};

// Errors (kInvalidArgument): times and values of different sizes or fewer
// than 3 samples; non-finite samples; times not increasing uniformly
// (spacing within 1e-6 relative); ω ≤ 0 or non-finite; harmonic_count < 1;
// N ω at or above the Nyquist frequency π/Δt; less than one whole period.
Result<HarmonicSeries> harmonic_series(const std::vector<double>& times_s, const std::vector<double>& values,
                                       double fundamental_radps, int harmonic_count);

}  // namespace seaprop
