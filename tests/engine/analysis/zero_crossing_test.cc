#include <gtest/gtest.h>

#include <cmath>

#include "engine/analysis/zero_crossing.h"
#include "engine/common/constants.h"

namespace seaprop {
namespace {

std::vector<double> sampled(double dt, std::size_t n, double (*f)(double)) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = f(static_cast<double>(i) * dt);
  return x;
}

TEST(ZeroCrossing, PureSineHasItsPeriodAndHeightTwiceTheAmplitude) {
  // 0.8 sin(2π t/2.5 + 0.4) for 20.4 periods, 250 samples per period: every
  // wave has T = 2.5 s and H = 1.6 (crossing interpolation error O((ωΔt)³),
  // crest refinement error O((ωΔt)⁴) with ωΔt = 0.025).
  const auto x = sampled(0.01, 5100, [](double t) { return 0.8 * std::sin(kTwoPi * t / 2.5 + 0.4); });
  auto z = zero_crossing_statistics(x, 0.01, {.remove_mean = false});
  ASSERT_TRUE(z.is_ok()) << z.status().message();
  EXPECT_EQ(z->wave_count(), 19u);  // 20 up-crossings in 20.4 periods
  EXPECT_NEAR(z->mean_period_s, 2.5, 1e-6);
  for (std::size_t w = 0; w < z->wave_count(); ++w) {
    EXPECT_NEAR(z->periods_s[w], 2.5, 1e-5) << w;
    EXPECT_NEAR(z->heights[w], 1.6, 1e-6) << w;
  }
  EXPECT_NEAR(z->significant_height, 1.6, 1e-6);
  EXPECT_NEAR(z->max_height, 1.6, 1e-6);
  // First up-crossing where 2πt/2.5 + 0.4 = 2π: t = 2.5 (1 − 0.4/2π).
  EXPECT_NEAR(z->upcrossing_times_s.front(), 2.5 * (1 - 0.4 / kTwoPi), 1e-6);
}

TEST(ZeroCrossing, MeanIsRemovedBeforeCounting) {
  const auto x = sampled(0.01, 5100, [](double t) { return 3.0 + 0.8 * std::sin(kTwoPi * t / 2.5 + 0.4); });
  auto z = zero_crossing_statistics(x, 0.01);
  ASSERT_TRUE(z.is_ok());
  // Mean of the record: 3 + (0.8/51 s)·∫₀^51 sin(2πt/2.5 + 0.4) dt — the 0.4
  // partial period moves it by 0.0118; sampling adds O(Δt/51 s) ≈ 1e-4.
  const double partial = 0.8 * 2.5 / kTwoPi * (std::cos(0.4) - std::cos(kTwoPi * 20.4 + 0.4)) / 51.0;
  EXPECT_NEAR(z->reference_level, 3.0 + partial, 2e-4);
  EXPECT_EQ(z->wave_count(), 19u);  // 20 up-crossings in 20.4 periods
  EXPECT_NEAR(z->mean_period_s, 2.5, 1e-3);
}

TEST(ZeroCrossing, FundamentalWithSmallThirdHarmonicKeepsOneWavePerPeriod) {
  // cos θ + 0.1 cos 3θ: its only extremes are θ = 0 (1.1) and π (−1.1)
  // (d/dθ = −sin θ (1.9 − 1.2 sin²θ) vanishes only at sin θ = 0), so H = 2.2, T = 2 s.
  const auto x = sampled(0.005, 8000, [](double t) {
    const double th = kPi * t + 0.2;
    return std::cos(th) + 0.1 * std::cos(3 * th);
  });
  auto z = zero_crossing_statistics(x, 0.005, {.remove_mean = false});
  ASSERT_TRUE(z.is_ok());
  EXPECT_EQ(z->wave_count(), 19u);
  EXPECT_NEAR(z->mean_period_s, 2.0, 1e-6);
  EXPECT_NEAR(z->max_height, 2.2, 1e-5);
  EXPECT_NEAR(z->significant_height, 2.2, 1e-5);
}

TEST(ZeroCrossing, BeatingPairGivesDominantPeriodAndBoundedHeights) {
  // 1.0 cos(ω1 t) + 0.5 cos(1.1 ω1 t): with a1 > a2 the phase of the sum
  // follows the larger component, so Tz → 2π/ω1 = 2 s; heights lie between
  // 2(a1 − a2) = 1 and 2(a1 + a2) = 3, the largest near 3 over 25 beats.
  const auto x = sampled(0.01, 50000, [](double t) { return std::cos(kPi * t) + 0.5 * std::cos(1.1 * kPi * t); });
  auto z = zero_crossing_statistics(x, 0.01);
  ASSERT_TRUE(z.is_ok());
  EXPECT_NEAR(z->mean_period_s, 2.0, 0.02);
  EXPECT_LE(z->max_height, 3.0 + 1e-9);
  EXPECT_GT(z->max_height, 2.9);
  for (double h : z->heights) EXPECT_GT(h, 0.95);
  EXPECT_GT(z->significant_height, 2.4);
  EXPECT_LT(z->significant_height, z->max_height);
}

TEST(ZeroCrossing, RejectsRecordWithoutAWholeWave) {
  const auto x = sampled(0.01, 200, [](double t) { return std::sin(kTwoPi * t / 2.5); });
  auto z = zero_crossing_statistics(x, 0.01);
  ASSERT_FALSE(z.is_ok());
  EXPECT_NE(z.status().message().find("up-crossings"), std::string::npos);
  auto bad = zero_crossing_statistics({0.0, 1.0, -1.0}, -0.1);
  ASSERT_FALSE(bad.is_ok());
  EXPECT_NE(bad.status().message().find("dt_s"), std::string::npos);
}

}  // namespace
}  // namespace seaprop
