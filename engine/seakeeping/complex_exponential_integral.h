// Complex exponential integral E1(w) = ∫_w^∞ e^(−t)/t dt (principal branch).
//
// Contract: w ≠ 0. The branch cut is the negative real axis; for Im w == 0 and
// Re w < 0 the value on the upper side (Im w = +0) is returned, which is the
// side the deep-water pulsating source needs (its argument
// w = ν(z + ζ + i|y − η|) lies in the closed second quadrant). Relative
// accuracy is about 1e-13 over |w| ≤ 700 in the right half plane and the
// upper-left quadrant (pinned by seakeeping_exponential_integral_test).
//
// Method (Abramowitz & Stegun 5.1.11, 5.1.22, 5.1.51): the power series for
// small |w| and near the negative real axis (where it has no cancellation),
// the continued fraction (modified Lentz) elsewhere, and the asymptotic series
// for |w| > 40.
#pragma once

#include <complex>

namespace seaprop {

// E1(w). Overflows like e^(−w) for Re w ≪ 0; prefer the scaled form there.
std::complex<double> exponential_integral_e1(std::complex<double> w);

// e^w · E1(w), finite for every w ≠ 0 of moderate size; this is what the
// pulsating source uses (REFERENCE_FORMULAS.md "2-D pulsating source").
std::complex<double> scaled_exponential_integral_e1(std::complex<double> w);

}  // namespace seaprop
