#include "engine/analysis/zero_crossing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>

#include "engine/analysis/series_checks.h"

namespace seaprop {
namespace {

Status check_crossing_record(const std::vector<double>& x, double dt_s) {
  constexpr const char* kWhat = "zero crossings";
  RETURN_IF_ERROR(check_min_samples(kWhat, x.size(), 3));
  RETURN_IF_ERROR(check_sample_interval(kWhat, dt_s));
  return check_finite_samples(kWhat, x);
}

// Value at the vertex of the parabola through samples i−1, i, i+1 (the
// sample itself at the record's ends or when the three are collinear).
double refined_extreme(const std::vector<double>& y, std::size_t i) {
  if (i == 0 || i + 1 >= y.size()) return y[i];
  const double curvature = y[i - 1] - 2.0 * y[i] + y[i + 1];
  if (curvature == 0.0) return y[i];
  const double slope = 0.5 * (y[i + 1] - y[i - 1]);
  return y[i] - 0.5 * slope * slope / curvature;
}

// Crest − trough of the samples in [first, last].
double wave_height(const std::vector<double>& y, std::size_t first, std::size_t last) {
  const auto begin = y.begin() + static_cast<std::ptrdiff_t>(first);
  const auto end = y.begin() + static_cast<std::ptrdiff_t>(last) + 1;
  const auto [lo, hi] = std::minmax_element(begin, end);
  return refined_extreme(y, static_cast<std::size_t>(hi - y.begin())) -
         refined_extreme(y, static_cast<std::size_t>(lo - y.begin()));
}

}  // namespace

Result<ZeroCrossingStatistics> zero_crossing_statistics(const std::vector<double>& x, double dt_s,
                                                        const ZeroCrossingOptions& options) {
  RETURN_IF_ERROR(check_crossing_record(x, dt_s));
  ZeroCrossingStatistics z;
  if (options.remove_mean) z.reference_level = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) y[i] = x[i] - z.reference_level;
  std::vector<std::size_t> after;  // index of the first sample ≥ 0 of each up-crossing
  for (std::size_t i = 0; i + 1 < y.size(); ++i) {
    if (y[i] < 0.0 && y[i + 1] >= 0.0) {
      z.upcrossing_times_s.push_back((static_cast<double>(i) + y[i] / (y[i] - y[i + 1])) * dt_s);
      after.push_back(i + 1);
    }
  }
  if (after.size() < 2) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "zero crossings: %zu up-crossings in %zu samples; need at least 2 for one wave",
                  after.size(), x.size());
    return Status::invalid_argument(buf);
  }
  for (std::size_t w = 0; w + 1 < after.size(); ++w) {
    z.periods_s.push_back(z.upcrossing_times_s[w + 1] - z.upcrossing_times_s[w]);
    z.heights.push_back(wave_height(y, after[w], after[w + 1] - 1));
  }
  const auto n = static_cast<double>(z.periods_s.size());
  z.mean_period_s = (z.upcrossing_times_s.back() - z.upcrossing_times_s.front()) / n;
  std::vector<double> sorted = z.heights;
  std::sort(sorted.begin(), sorted.end(), std::greater<>());
  const std::size_t third = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(n / 3.0)));
  z.significant_height = std::accumulate(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(third), 0.0) /
                         static_cast<double>(third);
  z.max_height = sorted.front();
  return z;
}

}  // namespace seaprop
