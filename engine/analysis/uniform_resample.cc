#include "engine/analysis/uniform_resample.h"

#include <cmath>

namespace seaprop {

bool is_uniformly_sampled(const std::vector<double>& t) {
  if (t.size() < 3) return true;
  const double dt = t[1] - t[0];
  for (std::size_t i = 2; i < t.size(); ++i)
    if (std::abs((t[i] - t[i - 1]) - dt) > 1e-6 * std::abs(dt)) return false;
  return true;
}

UniformRecord resampled_uniform(const std::vector<double>& t, const std::vector<double>& x) {
  UniformRecord out;
  if (t.size() < 2 || t.size() != x.size()) {
    out.times_s = t;
    out.values = x;
    return out;
  }
  const std::size_t n = t.size();
  out.dt_s = (t.back() - t.front()) / static_cast<double>(n - 1);
  out.times_s.resize(n);
  out.values.resize(n);
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ti = i + 1 == n ? t.back() : t.front() + static_cast<double>(i) * out.dt_s;
    while (j + 2 < n && t[j + 1] < ti) ++j;
    const double span = t[j + 1] - t[j];
    const double f = span > 0 ? (ti - t[j]) / span : 0.0;
    out.times_s[i] = ti;
    out.values[i] = x[j] + f * (x[j + 1] - x[j]);
  }
  return out;
}

}  // namespace seaprop
