#include "engine/common/pchip.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace seaprop {
namespace {

// End-point derivative: the three-point non-centred formula, limited so the
// end interval keeps the data's monotonicity (Fritsch & Carlson; SciPy).
double end_slope(double h0, double h1, double d0, double d1) {
  double s = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
  if (std::signbit(s) != std::signbit(d0) || d0 == 0) return 0.0;
  if (std::signbit(d0) != std::signbit(d1) && std::abs(s) > std::abs(3 * d0)) return 3 * d0;
  return s;
}

}  // namespace

Pchip::Pchip(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  assert(x_.size() == y_.size() && x_.size() >= 2);
  const std::size_t n = x_.size();
  std::vector<double> h(n - 1), delta(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x_[i + 1] - x_[i];
    delta[i] = (y_[i + 1] - y_[i]) / h[i];
  }
  slope_.assign(n, 0.0);
  // Nodes within half a step of an even grid: division lands in or next to
  // the right interval, and interval() walks the rest of the way.
  const double step = (x_.back() - x_.front()) / static_cast<double>(n - 1);
  bool even = step > 0;
  for (std::size_t i = 0; even && i < n; ++i) even = std::abs(x_[i] - (x_.front() + step * i)) <= 0.5 * step;
  even_step_ = even ? step : 0.0;
  if (n == 2) {
    slope_[0] = slope_[1] = delta[0];
    return;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (delta[i - 1] * delta[i] <= 0) continue;  // local extremum: flat
    const double w1 = 2 * h[i] + h[i - 1];
    const double w2 = h[i] + 2 * h[i - 1];
    slope_[i] = (w1 + w2) / (w1 / delta[i - 1] + w2 / delta[i]);
  }
  slope_[0] = end_slope(h[0], h[1], delta[0], delta[1]);
  slope_[n - 1] = end_slope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
}

// The last i <= n − 2 with x_i <= x (0 if none), as bisection finds it; on
// an even grid from the division's guess (the interpolation tables' lookups
// were ~9 % of a blade-resolved run).
std::size_t Pchip::interval(double x) const {
  const std::size_t last = x_.size() - 2;
  if (even_step_ > 0 && !std::isnan(x)) {
    const double guess = (x - x_.front()) / even_step_;
    std::size_t i = !(guess > 0) ? 0 : guess >= static_cast<double>(last) ? last : static_cast<std::size_t>(guess);
    while (i > 0 && x < x_[i]) --i;
    while (i < last && x >= x_[i + 1]) ++i;
    return i;
  }
  auto it = std::upper_bound(x_.begin(), x_.end(), x);
  std::size_t i = it == x_.begin() ? 0 : static_cast<std::size_t>(it - x_.begin()) - 1;
  return std::min(i, last);
}

double Pchip::operator()(double x) const {
  x = std::clamp(x, x_.front(), x_.back());
  return at_interval(interval(x), x);
}

Pchip::Basis Pchip::basis(std::size_t i, double x) const {
  const double h = x_[i + 1] - x_[i];
  const double s = (x - x_[i]) / h;
  return {(1 + 2 * s) * (1 - s) * (1 - s), s * (1 - s) * (1 - s), s * s * (3 - 2 * s), s * s * (s - 1), h};
}

double Pchip::derivative(double x) const {
  x = std::clamp(x, x_.front(), x_.back());
  const std::size_t i = interval(x);
  const double h = x_[i + 1] - x_[i];
  const double s = (x - x_[i]) / h;
  const double d00 = 6 * s * s - 6 * s;
  const double d10 = 3 * s * s - 4 * s + 1;
  const double d01 = -6 * s * s + 6 * s;
  const double d11 = 3 * s * s - 2 * s;
  return (d00 * y_[i] + d01 * y_[i + 1]) / h + d10 * slope_[i] + d11 * slope_[i + 1];
}

}  // namespace seaprop
