#include "engine/analysis/record_statistics.h"

#include <cmath>
#include <cstdio>
#include <tuple>
#include <utility>

#include "engine/analysis/fft.h"
#include "engine/analysis/series_checks.h"
#include "engine/common/constants.h"

namespace seaprop {
namespace {

Status check_elevation_record(const std::vector<double>& x, double dt_s) {
  constexpr const char* kWhat = "elevation record";
  RETURN_IF_ERROR(check_min_samples(kWhat, x.size(), 8));
  RETURN_IF_ERROR(check_sample_interval(kWhat, dt_s));
  return check_finite_samples(kWhat, x);
}

// Mean and variance (about the mean) by two passes, to avoid cancellation.
std::pair<double, double> mean_and_variance(const std::vector<double>& v) {
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double var = 0.0;
  for (double x : v) var += (x - mean) * (x - mean);
  return {mean, var / static_cast<double>(v.size())};
}

// dζ/dt at every sample, fourth order: central in the interior, one-sided at
// the two first and last samples, so that ζ and dζ/dt cover the same window
// (m0 and m2 of a whole number of periods are then exact to the stencil).
std::vector<double> time_derivative(const std::vector<double>& x, double dt_s) {
  const std::size_t n = x.size();
  const double scale = 1.0 / (12.0 * dt_s);
  std::vector<double> rate(n);
  rate[0] = (-25 * x[0] + 48 * x[1] - 36 * x[2] + 16 * x[3] - 3 * x[4]) * scale;
  rate[1] = (-3 * x[0] - 10 * x[1] + 18 * x[2] - 6 * x[3] + x[4]) * scale;
  for (std::size_t i = 2; i + 2 < n; ++i) rate[i] = (-x[i + 2] + 8 * x[i + 1] - 8 * x[i - 1] + x[i - 2]) * scale;
  rate[n - 2] = (3 * x[n - 1] + 10 * x[n - 2] - 18 * x[n - 3] + 6 * x[n - 4] - x[n - 5]) * scale;
  rate[n - 1] = (25 * x[n - 1] - 48 * x[n - 2] + 36 * x[n - 3] - 16 * x[n - 4] + 3 * x[n - 5]) * scale;
  return rate;
}

}  // namespace

Result<RecordStatistics> record_statistics(const std::vector<double>& x, double dt_s) {
  RETURN_IF_ERROR(check_elevation_record(x, dt_s));
  RecordStatistics r;
  r.sample_count = x.size();
  r.duration_s = static_cast<double>(x.size() - 1) * dt_s;
  std::tie(r.mean_m, r.m0_m2) = mean_and_variance(x);
  r.m2_m2ps2 = mean_and_variance(time_derivative(x, dt_s)).second;
  r.significant_height_m = 4.0 * std::sqrt(r.m0_m2);  // Eq. 62
  r.zero_crossing_period_s = r.m2_m2ps2 > 0.0 ? kTwoPi * std::sqrt(r.m0_m2 / r.m2_m2ps2) : 0.0;  // Eq. 63
  return r;
}

Result<Periodogram> periodogram(const std::vector<double>& x, double dt_s) {
  RETURN_IF_ERROR(check_elevation_record(x, dt_s));
  const double mean = mean_and_variance(x).first;
  std::vector<double> centred(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) centred[i] = x[i] - mean;
  const auto spectrum = real_fft(centred);
  const std::size_t n = x.size();
  Periodogram p;
  p.d_omega_radps = kTwoPi / (static_cast<double>(n) * dt_s);
  const double n2 = static_cast<double>(n) * static_cast<double>(n);
  for (std::size_t k = 0; k < spectrum.size(); ++k) {
    // Bins k and N − k fold into one, except k = 0 and (even N) k = N/2.
    const bool single = k == 0 || 2 * k == n;
    const double fold = single ? 1.0 : 2.0;
    p.omega_radps.push_back(static_cast<double>(k) * p.d_omega_radps);
    p.s_m2s.push_back(fold * std::norm(spectrum[k]) / (n2 * p.d_omega_radps));
  }
  return p;
}

}  // namespace seaprop
