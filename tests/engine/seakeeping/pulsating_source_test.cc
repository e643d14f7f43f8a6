// The deep-water pulsating source satisfies its boundary-value problem
// (docs/reference_formulas.md "2-D pulsating source"): Laplace, the free-surface
// condition ∂G/∂z = νG, the outgoing far field; checked by finite differences
// and by direct quadrature of the principal-value wave integral.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "engine/seakeeping/pulsating_source.h"

namespace seaprop {
namespace {

using Complex = std::complex<double>;
constexpr double kNu = 1.3;
constexpr double kEta = 0.4, kZeta = -0.7;

Complex g_at(double y, double z) { return pulsating_source(y, z, kEta, kZeta, kNu).potential; }

TEST(PulsatingSource, SatisfiesLaplaceByFiniteDifferences) {
  const double h = 1e-3;
  for (const auto& [y, z] : {std::pair{1.5, -0.3}, std::pair{-0.8, -1.9}, std::pair{3.0, -0.05}}) {
    const Complex lap =
        (g_at(y + h, z) + g_at(y - h, z) + g_at(y, z + h) + g_at(y, z - h) - 4.0 * g_at(y, z)) / (h * h);
    EXPECT_LT(std::abs(lap), 1e-4) << y << " " << z;
  }
}

TEST(PulsatingSource, SatisfiesTheFreeSurfaceCondition) {
  const double h = 1e-4;
  for (double y : {-2.0, 0.1, 0.4, 1.0, 5.0}) {
    // One-sided second-order derivative at z = 0 (fluid below).
    const Complex dgdz = (3.0 * g_at(y, 0.0) - 4.0 * g_at(y, -h) + g_at(y, -2.0 * h)) / (2.0 * h);
    EXPECT_LT(std::abs(dgdz - kNu * g_at(y, 0.0)), 1e-6 * (1.0 + std::abs(dgdz))) << y;
    const SourceInfluence s = pulsating_source(y, 0.0, kEta, kZeta, kNu);
    EXPECT_LT(std::abs(s.d_dz - kNu * s.potential), 1e-9 * (1.0 + std::abs(s.d_dz))) << y;
  }
}

TEST(PulsatingSource, AnalyticGradientMatchesFiniteDifferences) {
  const double h = 1e-5;
  for (const auto& [y, z] : {std::pair{1.2, -0.2}, std::pair{-0.5, -1.1}, std::pair{0.45, -0.01}}) {
    const SourceInfluence s = pulsating_source(y, z, kEta, kZeta, kNu);
    const Complex dy = (g_at(y + h, z) - g_at(y - h, z)) / (2.0 * h);
    const Complex dz = (g_at(y, z + h) - g_at(y, z - h)) / (2.0 * h);
    EXPECT_LT(std::abs(s.d_dy - dy), 1e-6 * (1.0 + std::abs(dy)));
    EXPECT_LT(std::abs(s.d_dz - dz), 1e-6 * (1.0 + std::abs(dz)));
  }
}

TEST(PulsatingSource, RadiatesOutgoingWavesInTheFarField) {
  for (double y : {60.0, -80.0}) {
    const double z = -0.5;
    const Complex expected = Complex(0.0, -2.0 * 3.141592653589793) * std::exp(kNu * (z + kZeta)) *
                             std::exp(Complex(0.0, kNu * std::fabs(y - kEta)));
    // Non-wave terms decay like 1/(ν|y|)²; 2e-3 at ν|y| ≈ 80.
    EXPECT_LT(std::abs(g_at(y, z) - expected), 2e-3) << y;
  }
}

TEST(PulsatingSource, PrincipalValueMatchesDirectQuadrature) {
  // Real part of G minus ln r − ln r1 is −2·PV∫ e^(kZ) cos kY/(k − ν) dk.
  // Quadrature: subtract the pole, e^(kZ)cos kY − e^(νZ)cos νY over
  // (k − ν) on [0, 2ν] plus the regular tail to k = 80/|Z|.
  const double y = 1.1, z = -0.4;
  const double big_y = y - kEta, big_z = z + kZeta;
  auto f = [&](double k) { return std::exp(k * big_z) * std::cos(k * big_y); };
  const double f_nu = f(kNu);
  const int n = 200000;
  double pv = 0.0;
  const double h1 = 2.0 * kNu / n;
  for (int i = 0; i < n; ++i) {  // midpoint rule, the pole k = ν is a node edge
    const double k = (i + 0.5) * h1;
    pv += (f(k) - f_nu) / (k - kNu) * h1;
  }
  // The subtracted pole term adds f(ν)·PV∫_0^{2ν} dk/(k − ν) = 0.
  const double k_end = 80.0 / std::fabs(big_z);
  const double h2 = (k_end - 2.0 * kNu) / n;
  for (int i = 0; i < n; ++i) {
    const double k = 2.0 * kNu + (i + 0.5) * h2;
    pv += f(k) / (k - kNu) * h2;
  }
  const double dy = y - kEta, dz = z - kZeta, dz1 = z + kZeta;
  const double logs = 0.5 * std::log(dy * dy + dz * dz) - 0.5 * std::log(dy * dy + dz1 * dz1);
  EXPECT_NEAR(g_at(y, z).real() - logs, -2.0 * pv, 1e-6);
}

TEST(PulsatingSource, TabulatedRegularPartMatchesTheDirectEvaluation) {
  // The close-fit assembly's path (pair geometry + table + factorised e^w)
  // against pulsating_source_regular_part, including the waterline (Z = 0),
  // the vertical through the source (Y = 0), the image point and ν|w| beyond
  // the table.
  const double points[][4] = {{1.2, -0.2, 0.4, -0.7},   {-0.5, -1.1, 0.4, -0.7}, {0.4, 0.0, 0.4, 0.0},
                              {0.9, 0.0, 0.1, 0.0},     {0.3, -0.5, 0.3, -0.2},  {0.0, -0.01, 0.02, 0.0},
                              {30.0, -0.1, -25.0, -3.0}};
  for (double nu : {1e-3, 0.05, 1.3, 9.0}) {
    for (const auto& p : points) {
      const SourceInfluence direct = pulsating_source_regular_part(p[0], p[1], p[2], p[3], nu);
      const SourcePairGeometry pair = source_pair_geometry(p[0], p[1], p[2], p[3]);
      const double big_z = p[1] + p[3], abs_y = std::fabs(p[0] - p[2]);
      const Complex e_w = std::exp(nu * big_z) * Complex(std::cos(nu * abs_y), std::sin(nu * abs_y));
      const SourceInfluence fast = pulsating_source_regular_part(pair, nu, std::log(nu), e_w);
      const double scale = 1.0 + std::abs(direct.potential);
      EXPECT_LT(std::abs(fast.potential - direct.potential), 1e-9 * scale) << nu << " " << p[0] << " " << p[1];
      EXPECT_LT(std::abs(fast.d_dy - direct.d_dy), 1e-9 * nu * scale) << nu << " " << p[0] << " " << p[1];
      EXPECT_LT(std::abs(fast.d_dz - direct.d_dz), 1e-9 * nu * scale) << nu << " " << p[0] << " " << p[1];
    }
  }
}

}  // namespace
}  // namespace seaprop
