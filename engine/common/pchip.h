// Monotone piecewise-cubic Hermite interpolation (Fritsch & Carlson 1980,
// "Monotone piecewise cubic interpolation", SIAM J. Numer. Anal. 17(2)),
// with the derivative rule of Fritsch & Butland (weighted harmonic mean) as
// used by MATLAB's pchip and SciPy's PchipInterpolator.
//
// Through monotone data the interpolant is monotone, so a measured R(V) or
// KT(J) never gains a spurious wiggle between points.
#pragma once

#include <vector>

namespace seaprop {

class Pchip {
 public:
  Pchip() = default;
  // x strictly increasing, same size as y, at least 2 points (the caller
  // validates; violating this is a programming error).
  Pchip(std::vector<double> x, std::vector<double> y);

  double operator()(double x) const;   // x within [front, back]; clamps outside
  double derivative(double x) const;
  double front() const { return x_.front(); }
  double back() const { return x_.back(); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

  // The interval [x_i, x_{i+1}] holding x (0 below front, the last one at or
  // above back), and the interpolant on interval i at x in [front, back]:
  // operator()(x) = at_interval(interval(x), x). Two curves on the same x
  // (an open-water table's KT and KQ) can share one interval().
  std::size_t interval(double x) const;
  double at_interval(std::size_t i, double x) const { return at_interval(i, basis(i, x)); }
  // at_interval in two parts: the Hermite basis at x, which depends on the
  // x column only, and the values it weights; curves on the same x can
  // share one basis (the same bits as at_interval on each).
  struct Basis {
    double h00, h10, h01, h11, h;
  };
  Basis basis(std::size_t i, double x) const;
  double at_interval(std::size_t i, const Basis& b) const {
    return b.h00 * y_[i] + b.h10 * b.h * slope_[i] + b.h01 * y_[i + 1] + b.h11 * b.h * slope_[i + 1];
  }

 private:
  std::vector<double> x_, y_, slope_;
  double even_step_ = 0;  // > 0: x is nearly evenly spaced, intervals are found by division
};

}  // namespace seaprop
