#include "engine/waves/dispersion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/common/constants.h"

namespace seaprop {
namespace {

constexpr double kG = 9.80665;

TEST(Dispersion, DeepWaterWavelengthIsGTSquaredOverTwoPi) {
  // Airy deep-water relation λ = g T²/(2π) (e.g. Newman, Marine Hydrodynamics §6.4).
  for (double period : {0.5, 0.8174, 5.5, 12.0}) {
    const double expected = kG * period * period / kTwoPi;
    EXPECT_NEAR(wavelength_for_period_m(period, kG), expected, 1e-12 * expected);
    EXPECT_NEAR(period_for_wavelength_s(expected, kG), period, 1e-12 * period);
  }
}

TEST(Dispersion, FiniteDepthTenMetresEightSecondsMatchesBisection) {
  // h = 10 m, T = 8 s, g = 9.80665: k = 0.08864112882243126 rad/m
  // (λ = 70.88341 m), solved independently by 200-step bisection of
  // g k tanh(kh) − ω² in 30-digit arithmetic (mpmath).
  const double k = wavenumber_radpm(kTwoPi / 8.0, kG, 10.0);
  EXPECT_NEAR(k, 0.08864112882243126, 1e-13);
  EXPECT_NEAR(wavelength_for_period_m(8.0, kG, 10.0), 70.88340808211348, 1e-9);
  EXPECT_NEAR(period_for_wavelength_s(70.88340808211348, kG, 10.0), 8.0, 1e-12);
}

TEST(Dispersion, ShallowLimitPhaseSpeedIsRootGh) {
  // kh → 0: c → √(g h). h = 0.5 m, T = 20 s: kh ≈ 0.071; the exact k is
  // 0.1419936593 (mpmath findroot), 0.084 % above ω/√(gh) = 0.1418745617.
  const double omega = kTwoPi / 20.0;
  const double k = wavenumber_radpm(omega, kG, 0.5);
  EXPECT_NEAR(k, 0.14199365927434938, 1e-12);
  EXPECT_NEAR(phase_speed_mps(omega, kG, 0.5), std::sqrt(kG * 0.5), 1e-3 * std::sqrt(kG * 0.5));
}

TEST(Dispersion, DeepDepthConvergesToDeepWater) {
  const double omega = 1.3;
  EXPECT_DOUBLE_EQ(wavenumber_radpm(omega, kG, 1e4), omega * omega / kG);
  // kh ≈ 3: tanh(kh) = 0.995; finite-depth k is larger than deep-water k.
  EXPECT_GT(wavenumber_radpm(omega, kG, 17.4), omega * omega / kG);
}

TEST(Dispersion, WavenumberAndOmegaAreInverseOverAWideRange) {
  for (double kh : {1e-4, 1e-2, 0.3, 1.0, 3.0, 10.0, 19.0}) {
    const double h = 7.0, k = kh / h;
    const double omega = omega_for_wavenumber_radps(k, kG, h);
    EXPECT_NEAR(wavenumber_radpm(omega, kG, h), k, 1e-13 * k) << "kh = " << kh;
  }
}

TEST(Dispersion, HeadSeasEncounterFrequencyIsOmegaPlusKU) {
  // docs/engine.md §1: β = 180° head seas, ωe = ω + k U.
  EXPECT_NEAR(encounter_frequency_radps(2.0, 0.4, 1.5, 180.0), 2.6, 1e-14);
  EXPECT_NEAR(encounter_frequency_radps(2.0, 0.4, 1.5, 0.0), 1.4, 1e-14);   // following
  EXPECT_NEAR(encounter_frequency_radps(2.0, 0.4, 1.5, 90.0), 2.0, 1e-14);  // beam
}

}  // namespace
}  // namespace seaprop
