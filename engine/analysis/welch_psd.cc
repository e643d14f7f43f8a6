#include "engine/analysis/welch_psd.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/analysis/fft.h"
#include "engine/analysis/series_checks.h"
#include "engine/common/constants.h"

namespace seaprop {
namespace {

Status check_input(const std::vector<double>& x, double dt_s, const WelchOptions& o) {
  constexpr const char* kWhat = "Welch PSD";
  RETURN_IF_ERROR(check_min_samples(kWhat, x.size(), 4));
  RETURN_IF_ERROR(check_sample_interval(kWhat, dt_s));
  char buf[200];
  if (o.segment_samples < 4) {
    std::snprintf(buf, sizeof buf, "Welch PSD: segment_samples = %zu; must be at least 4", o.segment_samples);
    return Status::invalid_argument(buf);
  }
  if (!(o.overlap_fraction >= 0.0 && o.overlap_fraction < 1.0)) {
    std::snprintf(buf, sizeof buf, "Welch PSD: overlap_fraction = %.6g; must be in [0, 1)", o.overlap_fraction);
    return Status::invalid_argument(buf);
  }
  return check_finite_samples(kWhat, x);
}

// Periodic Hann window 0.5 (1 − cos 2πn/L): the form whose shifted copies
// at 50 % overlap sum to a constant (the symmetric form does not).
std::vector<double> window_weights(SpectralWindow kind, std::size_t length) {
  std::vector<double> w(length, 1.0);
  if (kind == SpectralWindow::kHann) {
    for (std::size_t n = 0; n < length; ++n) {
      w[n] = 0.5 * (1.0 - std::cos(kTwoPi * static_cast<double>(n) / static_cast<double>(length)));
    }
  }
  return w;
}

// Adds c_k |X_k|² of one windowed, detrended segment to `sum`.
void accumulate_segment(const double* x, const std::vector<double>& w, bool remove_mean, std::vector<double>& sum) {
  const std::size_t length = w.size();
  double mean = 0.0;
  if (remove_mean) {
    for (std::size_t n = 0; n < length; ++n) mean += x[n];
    mean /= static_cast<double>(length);
  }
  std::vector<double> segment(length);
  for (std::size_t n = 0; n < length; ++n) segment[n] = (x[n] - mean) * w[n];
  const auto spectrum = real_fft(segment);
  for (std::size_t k = 0; k < spectrum.size(); ++k) {
    const bool single = k == 0 || 2 * k == length;
    sum[k] += (single ? 1.0 : 2.0) * std::norm(spectrum[k]);
  }
}

}  // namespace

Result<PowerSpectralDensity> welch_psd(const std::vector<double>& x, double dt_s, const WelchOptions& options) {
  RETURN_IF_ERROR(check_input(x, dt_s, options));
  const std::size_t length = std::min(options.segment_samples, x.size());
  const auto step = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::lround(static_cast<double>(length) * (1.0 - options.overlap_fraction))));
  const std::vector<double> w = window_weights(options.window, length);
  double window_power = 0.0;
  for (double v : w) window_power += v * v;

  PowerSpectralDensity psd;
  psd.segment_samples = length;
  std::vector<double> sum(length / 2 + 1, 0.0);
  for (std::size_t start = 0; start + length <= x.size(); start += step, ++psd.segments) {
    accumulate_segment(x.data() + start, w, options.remove_mean, sum);
  }
  const double sample_rate_hz = 1.0 / dt_s;
  psd.d_frequency_hz = sample_rate_hz / static_cast<double>(length);
  psd.d_omega_radps = kTwoPi * psd.d_frequency_hz;
  const double scale = 1.0 / (static_cast<double>(psd.segments) * sample_rate_hz * window_power);
  for (std::size_t k = 0; k < sum.size(); ++k) {
    const double f = static_cast<double>(k) * psd.d_frequency_hz;
    psd.frequency_hz.push_back(f);
    psd.omega_radps.push_back(kTwoPi * f);
    psd.density_per_hz.push_back(sum[k] * scale);
    psd.density_per_radps.push_back(sum[k] * scale / kTwoPi);
  }
  return psd;
}

double spectral_variance(const PowerSpectralDensity& psd, double f_min, double f_max) {
  double total = 0.0;
  for (std::size_t k = 0; k < psd.frequency_hz.size(); ++k) {
    if (psd.frequency_hz[k] >= f_min && psd.frequency_hz[k] <= f_max) total += psd.density_per_hz[k];
  }
  return total * psd.d_frequency_hz;
}

Result<SpectralPeak> spectral_peak(const PowerSpectralDensity& psd, double f_min, double f_max) {
  SpectralPeak peak;
  bool found = false;
  for (std::size_t k = 0; k < psd.frequency_hz.size(); ++k) {
    const double f = psd.frequency_hz[k];
    if (f < f_min || f > f_max) continue;
    if (!found || psd.density_per_hz[k] > peak.density_per_hz) {
      peak = SpectralPeak{k, f, psd.omega_radps[k], psd.density_per_hz[k]};
      found = true;
    }
  }
  if (!found) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "spectral peak: no bin in [%.6g, %.6g] Hz (bins 0 to %.6g Hz)", f_min, f_max,
                  psd.frequency_hz.empty() ? 0.0 : psd.frequency_hz.back());
    return Status::invalid_argument(buf);
  }
  return peak;
}

}  // namespace seaprop
