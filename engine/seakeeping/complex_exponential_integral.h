// Complex exponential integral E1(w) = ∫_w^∞ e^(−t)/t dt (principal branch).
//
// Contract: w ≠ 0. The branch cut is the negative real axis; for Im w == 0 and
// Re w < 0 the value on the upper side (Im w = +0) is returned, which is the
// side the deep-water pulsating source needs (its argument
// w = ν(z + ζ + i|y − η|) lies in the closed second quadrant). Relative
// accuracy is about 1e-13 over |w| ≤ 700 in the right half plane and the
// upper-left quadrant (pinned by complex_exponential_integral_test).
//
// Method (Abramowitz & Stegun 5.1.11, 5.1.22, 5.1.51): the power series for
// small |w| and near the negative real axis (where it has no cancellation),
// the continued fraction (modified Lentz) elsewhere, and the asymptotic series
// for |w| > 40.
#pragma once

#include <cmath>
#include <complex>
#include <vector>

namespace seaprop {

// E1(w). Overflows like e^(−w) for Re w ≪ 0; prefer the scaled form there.
std::complex<double> exponential_integral_e1(std::complex<double> w);

// e^w · E1(w), finite for every w ≠ 0 of moderate size; this is what the
// pulsating source uses (docs/reference_formulas.md "2-D pulsating source").
std::complex<double> scaled_exponential_integral_e1(std::complex<double> w);

// H(w) = e^w E1(w) + ln w (upper side of the cut for w < 0): the scaled E1
// with its logarithmic singularity removed; H(0) = −γ.
std::complex<double> scaled_e1_plus_log(std::complex<double> w);

// H at w = e^(s + iθ) for θ ∈ [π/2, π] (the closed second quadrant the
// pulsating source needs) from a table of Taylor expansions in u = ln w = s + iθ.
//
// Why in u: E1(w) + ln w is entire, so H(e^u) continued across the negative
// real axis from above is an entire function of u, smooth down to w → 0 where
// a table in w would meet the w·ln w term. Its derivatives follow from
// d/dw[e^w E1(w)] = e^w E1(w) − 1/w: with g(u) = e^w E1(w),
// g′ = w g − 1 and g^(k+1) = w Σ_{m≤k} C(k,m) g^(m) (k ≥ 1). Nodes every 0.1
// in s ∈ [−8, ln 64] and π/32 in θ, kTerms coefficients each; the truncation
// error is below 1e-9 relative to 1 + |H| (complex_exponential_integral_test). Outside that
// range of s the direct evaluation is used. The point of the table: in the
// close-fit matrices s = ln ν + ln r1 and θ are fixed by the geometry except
// for the frequency's shift ln ν, so one Horner polynomial replaces the
// series or continued fraction per quadrature point.
class ScaledE1PlusLogTable {
 public:
  // The table coordinates of an argument θ ∈ [π/2, π] (clamped to it).
  struct Argument {
    int node = 0;         // nearest θ node
    double offset = 0.0;  // θ − θ_node
    double theta = 0.0;
  };

  // Built once on first use (thread-safe static initialisation).
  static const ScaledE1PlusLogTable& instance();

  Argument argument(double theta) const;

  // H(e^(s + iθ)); s = −∞ (w = 0) gives −γ.
  [[gnu::always_inline]] std::complex<double> evaluate(double log_modulus, const Argument& a) const {
    const double x = (log_modulus - kLogModulusMin) * kInverseStep;
    if (!(x >= 0.0 && x <= kLogModulusNodes - 1.0)) return direct(log_modulus, a.theta);
    const int row = static_cast<int>(x + 0.5);
    const double ds = log_modulus - (kLogModulusMin + row * kLogModulusStep);
    const double* c = &coefficients_[2 * kTerms * (row * kArgumentNodes + a.node)];
    // Horner in Δu = ds + i·offset, real arithmetic (no std::complex helpers).
    double re = c[2 * (kTerms - 1)], im = c[2 * (kTerms - 1) + 1];
    for (int m = kTerms - 2; m >= 0; --m) {
      const double t = re * ds - im * a.offset + c[2 * m];
      im = re * a.offset + im * ds + c[2 * m + 1];
      re = t;
    }
    return {re, im};
  }

  static constexpr int kTerms = 6;

 private:
  static constexpr double kLogModulusMin = -8.0;
  static constexpr double kLogModulusStep = 0.1;
  static constexpr double kInverseStep = 1.0 / kLogModulusStep;
  static constexpr int kLogModulusNodes = 123;  // up to s = 4.2 (|w| ≈ 67)
  static constexpr int kArgumentNodes = 17;     // θ = π/2 … π

  ScaledE1PlusLogTable();
  static std::complex<double> direct(double log_modulus, double theta);

  std::vector<double> coefficients_;  // [row][node][term] (re, im)
};

}  // namespace seaprop
