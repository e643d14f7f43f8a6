#include <gtest/gtest.h>

#include <cmath>

#include "engine/analysis/harmonic_series.h"
#include "engine/common/constants.h"

namespace seaprop {
namespace {

struct Sampled {
  std::vector<double> t, x;
};

// x(t) = 1.5 + 2 cos(ωt + 0.3) + 0.7 cos(2ωt − 1.1) + 0.25 cos(3ωt + 2.5),
// T = 64 Δt, sampled from t0 = 0.37 s for 10 periods plus 20 samples, so the
// analysis must drop a partial period at the start.
Sampled three_harmonic_signal(double omega, double dt) {
  Sampled s;
  for (int i = 0; i < 64 * 10 + 20; ++i) {
    const double t = 0.37 + i * dt;
    s.t.push_back(t);
    s.x.push_back(1.5 + 2.0 * std::cos(omega * t + 0.3) + 0.7 * std::cos(2 * omega * t - 1.1) +
                  0.25 * std::cos(3 * omega * t + 2.5));
  }
  return s;
}

TEST(HarmonicSeries, SumOfSinesOverWholePeriodsIsRecoveredExactly) {
  const double dt = 0.01, omega = kTwoPi / (64 * dt);
  const Sampled s = three_harmonic_signal(omega, dt);
  auto h = harmonic_series(s.t, s.x, omega, 4);
  ASSERT_TRUE(h.is_ok()) << h.status().message();
  EXPECT_EQ(h->periods, 10);
  EXPECT_EQ(h->samples, 640u);
  EXPECT_NEAR(h->window_start_s, 0.37 + 20 * dt, 1e-12);
  EXPECT_NEAR(h->mean, 1.5, 1e-12);
  ASSERT_EQ(h->harmonics.size(), 4u);
  const double amplitude[] = {2.0, 0.7, 0.25, 0.0};
  const double phase[] = {0.3, -1.1, 2.5};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(h->harmonics[k].order, k + 1);
    EXPECT_NEAR(h->harmonics[k].omega_radps, (k + 1) * omega, 1e-12);
    EXPECT_NEAR(h->harmonics[k].amplitude, amplitude[k], 1e-12) << "harmonic " << k + 1;
    if (k < 3) {
      EXPECT_NEAR(h->harmonics[k].phase_rad, phase[k], 1e-12) << "harmonic " << k + 1;
    }
  }
}

TEST(HarmonicSeries, RejectsHarmonicAboveNyquist) {
  const double dt = 0.01, omega = kTwoPi / (64 * dt);
  const Sampled s = three_harmonic_signal(omega, dt);
  auto h = harmonic_series(s.t, s.x, omega, 32);  // 32 ω = π/Δt
  ASSERT_FALSE(h.is_ok());
  EXPECT_NE(h.status().message().find("Nyquist"), std::string::npos);
}

TEST(HarmonicSeries, RejectsRecordShorterThanOnePeriod) {
  const double dt = 0.01, omega = kTwoPi / (64 * dt);
  Sampled s = three_harmonic_signal(omega, dt);
  s.t.resize(40);
  s.x.resize(40);
  auto h = harmonic_series(s.t, s.x, omega, 1);
  ASSERT_FALSE(h.is_ok());
  EXPECT_NE(h.status().message().find("period"), std::string::npos);
}

TEST(HarmonicSeries, RejectsNonUniformTimes) {
  const double dt = 0.01, omega = kTwoPi / (64 * dt);
  Sampled s = three_harmonic_signal(omega, dt);
  s.t[100] += 0.3 * dt;
  auto h = harmonic_series(s.t, s.x, omega, 1);
  ASSERT_FALSE(h.is_ok());
  EXPECT_NE(h.status().message().find("times_s[100]"), std::string::npos);
}

}  // namespace
}  // namespace seaprop
