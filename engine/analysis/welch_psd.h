// One-sided power spectral density by Welch's method (Welch 1967): the
// record is cut into segments of L samples overlapping by a fraction of L;
// each segment has its mean removed (optional), is multiplied by a window w
// (Hann or rectangular) and transformed (fft.h); the modified periodograms
// are averaged:
//   S(f_k) = c_k · mean_segments |X_k|² / (f_s Σ w_n²),  f_k = k f_s / L,
//   c_k = 1 at k = 0 and (even L) k = L/2, else 2 (the negative frequencies);
//   S(ω) = S(f)/(2π) at ω = 2π f.
// With this scaling Σ_k S(f_k) Δf = mean over segments of Σ (w x)²/Σ w², the
// window-weighted mean square: exactly the variance for one rectangular
// segment over the record, and the variance in expectation otherwise. White
// noise of variance σ² has S(f) = σ²/(f_s/2) = 2σ²Δt, S(ω) = σ²Δt/π.
// Thesis Figures 52–53 (PSD of power, heave and pitch).
//
// Usage:
//   auto psd = welch_psd(power_W, dt_s, {.segment_samples = 1024});
//   auto peak = spectral_peak(*psd, 0.05, 1.0);
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "engine/common/status.h"

namespace seaprop {

enum class SpectralWindow { kHann, kRectangular };

struct WelchOptions {
  std::size_t segment_samples = 256;  // L; the whole record if larger than it
  double overlap_fraction = 0.5;      // in [0, 1)
  SpectralWindow window = SpectralWindow::kHann;
  bool remove_mean = true;  // detrend each segment by its mean
};

struct PowerSpectralDensity {
  std::vector<double> frequency_hz;
  std::vector<double> omega_radps;
  std::vector<double> density_per_hz;     // unit² / Hz
  std::vector<double> density_per_radps;  // unit² / (rad/s)
  double d_frequency_hz = 0;
  double d_omega_radps = 0;
  std::size_t segment_samples = 0;
  std::size_t segments = 0;
};

// Errors (kInvalidArgument): fewer than 4 samples; Δt not positive and
// finite; a non-finite sample; segment_samples < 4; overlap_fraction
// outside [0, 1). Segments start every max(1, round(L (1 − overlap)))
// samples; the samples after the last whole segment are not used.
Result<PowerSpectralDensity> welch_psd(const std::vector<double>& values, double dt_s,
                                       const WelchOptions& options = {});

// Σ_k S(f_k) Δf over bins with f_min ≤ f_k ≤ f_max: the variance in that band.
double spectral_variance(const PowerSpectralDensity& psd, double min_frequency_hz = 0.0,
                         double max_frequency_hz = std::numeric_limits<double>::infinity());

struct SpectralPeak {
  std::size_t bin = 0;
  double frequency_hz = 0;
  double omega_radps = 0;
  double density_per_hz = 0;
};

// The bin of largest density with f_min ≤ f_k ≤ f_max (pass f_min > 0 to
// skip the DC bin). Errors (kInvalidArgument): no bin in the band.
Result<SpectralPeak> spectral_peak(const PowerSpectralDensity& psd, double min_frequency_hz = 0.0,
                                   double max_frequency_hz = std::numeric_limits<double>::infinity());

}  // namespace seaprop
