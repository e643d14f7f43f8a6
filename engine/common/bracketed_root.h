// Root of a scalar function on an interval: scan for a sign change, then
// Brent's method (R. P. Brent 1973, "Algorithms for Minimization without
// Derivatives", ch. 4: bisection safeguarding secant and inverse quadratic
// interpolation). Used where a monotone-in-practice curve is inverted
// (thrust identity J(KT), the J at which KT vanishes, a pitch ratio through a
// given KT) without trusting the monotonicity blindly.
#pragma once

#include <functional>
#include <optional>

namespace seaprop {

struct RootBracket {
  double lo = 0;  // f(lo) and f(hi) have opposite signs or one of them is 0
  double hi = 0;
};

// Samples f at `intervals` + 1 equally spaced points of [lo, hi] and returns
// the first (lowest-x) interval over which f changes sign or touches zero;
// nullopt when no sample pair brackets a root. A NaN sample never brackets.
std::optional<RootBracket> find_sign_change(const std::function<double(double)>& f, double lo,
                                            double hi, int intervals);

// Brent's method on a bracket. Returns x with |x − root| below about
// x_tolerance + 4·eps·|x|. f must keep its sign convention on the bracket
// (a NaN value ends the iteration at the current best estimate).
double brent_root(const std::function<double(double)>& f, RootBracket bracket,
                  double x_tolerance);

}  // namespace seaprop
