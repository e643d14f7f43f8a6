// E1(w) against tabulated values and an independent quadrature of its
// defining integral.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "engine/seakeeping/complex_exponential_integral.h"

namespace seaprop {
namespace {

using Complex = std::complex<double>;

// ∫_w^∞ e^(−t)/t dt along the horizontal ray t = w + s (Im t = Im w > 0 never
// crosses the cut), s = u/(1 − u) mapped to u ∈ [0, 1), composite Simpson.
Complex e1_by_quadrature(Complex w) {
  const int n = 200000;
  const double h = 1.0 / n;
  Complex sum = 0.0;
  for (int k = 0; k < n; ++k) {  // last node u = 1 contributes 0
    const double u = k * h;
    const double s = u / (1.0 - u);
    const Complex t = w + s;
    const Complex f = std::exp(-t) / t / ((1.0 - u) * (1.0 - u));
    const double weight = (k == 0) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
    sum += weight * f;
  }
  return sum * h / 3.0;
}

TEST(ExponentialIntegral, MatchesTabulatedRealAndImaginaryValues) {
  // Abramowitz & Stegun Table 5.1: E1(1) = 0.219383934395520;
  // E1(i) = −Ci(1) + i(Si(1) − π/2) = −0.337403922900968 − 0.624713256427714 i.
  EXPECT_NEAR(exponential_integral_e1(Complex(1.0, 0.0)).real(), 0.219383934395520, 1e-14);
  const Complex e1i = exponential_integral_e1(Complex(0.0, 1.0));
  EXPECT_NEAR(e1i.real(), -0.337403922900968, 1e-14);
  EXPECT_NEAR(e1i.imag(), -0.624713256427714, 1e-14);
  // E1(10) = 4.156968929685324e-6 (A&S Table 5.1: x e^x E1(x) = 0.915633339).
  EXPECT_NEAR(exponential_integral_e1(Complex(10.0, 0.0)).real() / 4.156968929685324e-6, 1.0, 1e-12);
}

TEST(ExponentialIntegral, TakesTheUpperSideOfTheCutOnTheNegativeRealAxis) {
  // E1(−x + i0) = −Ei(x) − iπ, Ei(1) = 1.895117816355937 (A&S 5.1.7, Table 5.1).
  const Complex v = exponential_integral_e1(Complex(-1.0, 0.0));
  EXPECT_NEAR(v.real(), -1.895117816355937, 1e-13);
  EXPECT_NEAR(v.imag(), -3.141592653589793, 1e-13);
  const Complex v0 = exponential_integral_e1(Complex(-1.0, -0.0));
  EXPECT_NEAR(v0.imag(), -3.141592653589793, 1e-13);
}

TEST(ExponentialIntegral, AgreesWithQuadratureInTheSecondQuadrantAndBeyond) {
  // Arguments of the kind w = ν(z + ζ + i|y − η|): series, continued fraction
  // and the boundary between them.
  const Complex ws[] = {{-0.3, 0.2}, {-1.5, 0.5}, {-3.0, 2.5}, {-0.5, 4.0},
                        {-6.0, 1.0}, {-2.0, 8.0}, {0.5, 3.0},  {-9.0, 6.0}};
  for (const Complex w : ws) {
    const Complex ref = e1_by_quadrature(w);
    const Complex got = exponential_integral_e1(w);
    EXPECT_LT(std::abs(got - ref) / std::abs(ref), 1e-9) << "w = " << w;
    const Complex scaled = scaled_exponential_integral_e1(w);
    EXPECT_LT(std::abs(scaled - std::exp(w) * ref) / std::abs(scaled), 1e-9) << "w = " << w;
  }
}

TEST(ExponentialIntegral, ScaledFormIsContinuousAcrossTheMethodBoundaries) {
  // |w| = 2 (series ↔ continued fraction) and |w| = 40 (↔ asymptotic).
  for (double r : {2.0, 40.0}) {
    for (double angle : {0.3, 1.2, 2.0, 2.8, 3.1}) {
      const Complex below = scaled_exponential_integral_e1(std::polar(r * (1 - 1e-13), angle));
      const Complex above = scaled_exponential_integral_e1(std::polar(r * (1 + 1e-13), angle));
      EXPECT_LT(std::abs(below - above) / std::abs(above), 1e-10) << r << " " << angle;
    }
  }
}

}  // namespace
}  // namespace seaprop
