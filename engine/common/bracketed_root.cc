#include "engine/common/bracketed_root.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace seaprop {

std::optional<RootBracket> find_sign_change(const std::function<double(double)>& f, double lo,
                                            double hi, int intervals) {
  if (intervals < 1 || !(lo <= hi)) return std::nullopt;
  double x_prev = lo;
  double f_prev = f(lo);
  if (f_prev == 0) return RootBracket{lo, lo};
  for (int i = 1; i <= intervals; ++i) {
    // Computed from i (not accumulated) so the last sample is exactly hi.
    const double x = i == intervals ? hi : lo + (hi - lo) * i / intervals;
    const double fx = f(x);
    if (fx == 0) return RootBracket{x, x};
    if ((f_prev < 0 && fx > 0) || (f_prev > 0 && fx < 0)) return RootBracket{x_prev, x};
    x_prev = x;
    f_prev = fx;
  }
  return std::nullopt;
}

double brent_root(const std::function<double(double)>& f, RootBracket bracket,
                  double x_tolerance) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  constexpr int kMaxIterations = 200;
  double a = bracket.lo, b = bracket.hi;
  double fa = f(a), fb = f(b);
  if (fa == 0) return a;
  if (fb == 0) return b;
  double c = a, fc = fa, d = b - a, e = d;
  for (int iter = 0; iter < kMaxIterations; ++iter) {
    if ((fb > 0) == (fc > 0)) {  // keep the root between b and c
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {  // b is the best estimate
      a = b, b = c, c = a;
      fa = fb, fb = fc, fc = fa;
    }
    const double tol = 2 * kEps * std::abs(b) + 0.5 * x_tolerance;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0 || std::isnan(fb)) return b;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      // Secant (two points) or inverse quadratic interpolation (three).
      double p, q;
      const double s = fb / fa;
      if (a == c) {
        p = 2 * m * s;
        q = 1 - s;
      } else {
        const double qa = fa / fc, r = fb / fc;
        p = s * (2 * m * qa * (qa - r) - (b - a) * (r - 1));
        q = (qa - 1) * (r - 1) * (s - 1);
      }
      if (p > 0) q = -q;
      p = std::abs(p);
      if (2 * p < std::min(3 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = e = m;  // interpolation not trusted: bisect
      }
    } else {
      d = e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b);
  }
  return b;
}

}  // namespace seaprop
