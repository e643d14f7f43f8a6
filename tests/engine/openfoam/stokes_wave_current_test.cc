// The wave of the plugin's waveCurrentInlet conditions
// (openfoam/common/seapropStokesWaveCurrent.H), header-only, against
// properties it must have whatever its implementation: the dispersion
// relation, the Doppler shift, the deep-water limits of the Stokes
// coefficients, the kinematic free-surface condition and continuity.
#include "openfoam/common/seapropStokesWaveCurrent.H"

#include <gtest/gtest.h>

#include <cmath>

namespace {

seapropWaves::StokesWaveCurrent dtc_case3(int order, double current = 0.757, double depth = 2.012) {
  seapropWaves::StokesWaveCurrent w;
  w.height = 0.119;
  w.wavelength = 2.515;
  w.depth = depth;
  w.current = current;
  w.order = order;
  return w;
}

TEST(StokesWaveCurrent, DispersionAndEncounterFrequency) {
  const auto w = dtc_case3(2);
  const double k = 2 * M_PI / 2.515;
  EXPECT_NEAR(w.intrinsicFrequency(), std::sqrt(9.81 * k * std::tanh(k * 2.012)), 1e-12);
  EXPECT_NEAR(w.encounterFrequency() - w.intrinsicFrequency(), k * 0.757, 1e-12);
  // Still water ahead of the ramp, full amplitude after it.
  auto ramped = w;
  ramped.rampTime = 2.0;
  EXPECT_DOUBLE_EQ(ramped.amplitude(0.0), 0.0);
  EXPECT_DOUBLE_EQ(ramped.amplitude(1.0), 0.5 * 0.0595);
  EXPECT_DOUBLE_EQ(ramped.amplitude(5.0), 0.0595);
}

TEST(StokesWaveCurrent, DeepWaterLimits) {
  // Deep water: the first-order velocity decays as e^{kz}, the bound second
  // harmonic of the elevation is k A^2 / 2 and the second-order velocity vanishes.
  const auto w = dtc_case3(2, 0.0, 40.0);
  const double k = w.wavenumber(), a = 0.0595, omega = w.intrinsicFrequency();
  double u = 0, v = 0;
  w.velocity(0.0, -0.144, 0.0, u, v);  // θ = 0: u is the crest's
  EXPECT_NEAR(u, a * omega * std::exp(-k * 0.144), 1e-9);
  EXPECT_NEAR(v, 0.0, 1e-12);
  const double crest = w.elevation(0.0, 0.0), trough = w.elevation(M_PI / k, 0.0);
  EXPECT_NEAR(0.5 * (crest + trough), 0.5 * k * a * a, 1e-9);  // the 2nd harmonic lifts both crest and trough
  EXPECT_NEAR(0.5 * (crest - trough), a, 1e-12);
}

TEST(StokesWaveCurrent, SurfaceMovesWithTheWater) {
  // Linearised kinematic condition at z = 0 in the stream's frame:
  // ∂η/∂t + U ∂η/∂x = w (first order, so with order 1 exactly).
  const auto w = dtc_case3(1);
  const double x = 0.37, t = 3.1, h = 1e-6;
  const double deta_dt = (w.elevation(x, t + h) - w.elevation(x, t - h)) / (2 * h);
  const double deta_dx = (w.elevation(x + h, t) - w.elevation(x - h, t)) / (2 * h);
  double u = 0, vertical = 0;
  w.velocity(x, -1e-9, t, u, vertical);
  EXPECT_NEAR(deta_dt + 0.757 * deta_dx, vertical, 1e-6);
}

TEST(StokesWaveCurrent, VelocityIsDivergenceFree) {
  const auto w = dtc_case3(2);
  const double x = 1.3, z = -0.3, t = 2.2, h = 1e-5;
  double u1, w1, u2, w2, u3, w3, u4, w4;
  w.velocity(x + h, z, t, u1, w1);
  w.velocity(x - h, z, t, u2, w2);
  w.velocity(x, z + h, t, u3, w3);
  w.velocity(x, z - h, t, u4, w4);
  EXPECT_NEAR((u1 - u2) / (2 * h) + (w3 - w4) / (2 * h), 0.0, 1e-6);
  // Above the surface: the stream alone.
  double u = 0, v = 0;
  w.velocity(x, 0.2, t, u, v);
  EXPECT_DOUBLE_EQ(u, 0.757);
  EXPECT_DOUBLE_EQ(v, 0.0);
  EXPECT_DOUBLE_EQ(w.wetFraction(x, 0.1, 0.2, t), 0.0);
  EXPECT_DOUBLE_EQ(w.wetFraction(x, -0.3, -0.2, t), 1.0);
}

}  // namespace
