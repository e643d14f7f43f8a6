// E1(w) against tabulated values and an independent quadrature of its
// defining integral.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>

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

TEST(ScaledE1PlusLog, IsTheScaledE1PlusTheLogarithm) {
  // H(w) = e^w E1(w) + ln w; A&S Table 5.1 values at w = 1 and w = i, and
  // H(0) = −γ (A&S 5.1.11).
  const Complex h1 = scaled_e1_plus_log(Complex(1.0, 0.0));
  EXPECT_NEAR(h1.real(), std::exp(1.0) * 0.219383934395520, 1e-14);
  const Complex hi = scaled_e1_plus_log(Complex(0.0, 1.0));
  const Complex expected_i = std::exp(Complex(0.0, 1.0)) * Complex(-0.337403922900968, -0.624713256427714) +
                             Complex(0.0, 0.5 * 3.141592653589793);
  EXPECT_LT(std::abs(hi - expected_i), 1e-13);
  EXPECT_NEAR(scaled_e1_plus_log(Complex(0.0, 0.0)).real(), -0.57721566490153286, 1e-15);
  // Small |w| branch (|w| ≤ 0.5) against the quadrature of E1 (its ray
  // needs Im w > 0).
  for (const Complex w : {Complex(-0.3, 0.2), Complex(-0.01, 0.4), Complex(-0.45, 1e-3)}) {
    const Complex ref = std::exp(w) * e1_by_quadrature(w) + std::log(w);
    EXPECT_LT(std::abs(scaled_e1_plus_log(w) - ref), 1e-9) << w;
  }
}

TEST(ScaledE1PlusLog, TableMatchesTheDirectEvaluationOverTheSecondQuadrant) {
  // Dense sweep of |w| from 1e-5 to 100 (inside and beyond the table) and of
  // θ ∈ [π/2, π] including both edges, off the nodes.
  const auto& table = ScaledE1PlusLogTable::instance();
  double worst = 0.0;
  for (double s = std::log(1e-5); s < std::log(100.0); s += 0.0137) {
    for (int k = 0; k <= 40; ++k) {
      const double theta = 0.5 * 3.141592653589793 * (1.0 + k / 40.0);
      const double r = std::exp(s);
      const Complex w(r * std::cos(theta), k == 40 ? 0.0 : r * std::sin(theta));
      const Complex direct = scaled_e1_plus_log(w);
      const Complex tabulated = table.evaluate(s, table.argument(theta));
      worst = std::max(worst, std::abs(tabulated - direct) / (1.0 + std::abs(direct)));
    }
  }
  std::printf("  max |H_table − H| / (1 + |H|) = %.2e\n", worst);
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(table.evaluate(-std::numeric_limits<double>::infinity(), table.argument(2.0)).real(),
              -0.57721566490153286, 1e-15);
}

}  // namespace
}  // namespace seaprop
