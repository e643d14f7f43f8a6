#include "engine/analysis/harmonic_series.h"

#include <cmath>
#include <cstdio>

#include "engine/common/constants.h"

namespace seaprop {
namespace {

Status check_samples(const std::vector<double>& t, const std::vector<double>& x) {
  char buf[200];
  if (t.size() != x.size() || t.size() < 3) {
    std::snprintf(buf, sizeof buf, "harmonic series: %zu times and %zu values; need equal sizes of at least 3",
                  t.size(), x.size());
    return Status::invalid_argument(buf);
  }
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(x[i])) {
      std::snprintf(buf, sizeof buf, "harmonic series: sample %zu (t = %.6g, x = %.6g); must be finite", i, t[i], x[i]);
      return Status::invalid_argument(buf);
    }
    if (i > 0 && !(std::abs(t[i] - t[i - 1] - dt) <= 1e-6 * dt)) {
      std::snprintf(buf, sizeof buf, "harmonic series: times_s[%zu] − times_s[%zu] = %.9g; must equal Δt = %.9g", i,
                    i - 1, t[i] - t[i - 1], dt);
      return Status::invalid_argument(buf);
    }
  }
  return Status::ok();
}

Status check_frequency(double omega, int count, double dt) {
  char buf[200];
  if (!(std::isfinite(omega) && omega > 0.0)) {
    std::snprintf(buf, sizeof buf, "harmonic series: fundamental_radps = %.6g; must be positive and finite", omega);
    return Status::invalid_argument(buf);
  }
  if (count < 1) {
    std::snprintf(buf, sizeof buf, "harmonic series: harmonic_count = %d; must be at least 1", count);
    return Status::invalid_argument(buf);
  }
  if (count * omega * dt >= kPi) {
    std::snprintf(buf, sizeof buf,
                  "harmonic series: harmonic %d at %.6g rad/s; must be below the Nyquist frequency %.6g rad/s", count,
                  count * omega, kPi / dt);
    return Status::invalid_argument(buf);
  }
  return Status::ok();
}

}  // namespace

Result<HarmonicSeries> harmonic_series(const std::vector<double>& t, const std::vector<double>& x, double omega,
                                       int harmonic_count) {
  RETURN_IF_ERROR(check_samples(t, x));
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  RETURN_IF_ERROR(check_frequency(omega, harmonic_count, dt));
  // Samples cover [t0, t_last + Δt) periodically: the window ends one
  // interval past the last sample, so that N samples span N Δt.
  const double end = t.back() + dt;
  const double start = whole_period_window_start(t.front(), end, omega);
  const double period = kTwoPi / omega;
  HarmonicSeries h;
  h.fundamental_radps = omega;
  h.periods = static_cast<int>(std::lround((end - start) / period));
  if (h.periods < 1) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "harmonic series: record of %.6g s; must span one period 2π/ω = %.6g s",
                  end - t.front(), period);
    return Status::invalid_argument(buf);
  }
  std::vector<double> wt, wx;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= start - 1e-6 * dt) {
      wt.push_back(t[i]);
      wx.push_back(x[i]);
    }
  }
  h.window_start_s = wt.front();
  h.window_end_s = end;
  h.samples = wt.size();
  h.mean = signal_statistics(wx).mean;
  for (int k = 1; k <= harmonic_count; ++k) {
    const Harmonic fit = harmonic_at(wt, wx, k * omega);
    h.harmonics.push_back(HarmonicComponent{k, k * omega, fit.amplitude, fit.phase_rad});
  }
  return h;
}

}  // namespace seaprop
