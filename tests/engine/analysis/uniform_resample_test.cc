// Uniform resampling of unevenly sampled records (engine/analysis/uniform_resample.h).
#include "engine/analysis/uniform_resample.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/analysis/harmonic_series.h"

namespace seaprop {
namespace {

TEST(UniformResample, DetectsUnevenSpacing) {
  EXPECT_TRUE(is_uniformly_sampled({0.0, 0.1, 0.2, 0.3}));
  EXPECT_FALSE(is_uniformly_sampled({0.0, 0.1, 0.25, 0.3}));
}

TEST(UniformResample, LinearSignalsAreReproducedExactly) {
  const std::vector<double> t = {0.0, 0.013, 0.02, 0.041, 0.05, 0.07, 0.1};
  std::vector<double> x;
  for (double ti : t) x.push_back(3.0 - 2.0 * ti);
  const UniformRecord r = resampled_uniform(t, x);
  ASSERT_EQ(r.times_s.size(), t.size());
  EXPECT_NEAR(r.dt_s, 0.1 / 6, 1e-15);
  EXPECT_TRUE(is_uniformly_sampled(r.times_s));
  EXPECT_DOUBLE_EQ(r.times_s.front(), 0.0);
  EXPECT_DOUBLE_EQ(r.times_s.back(), 0.1);
  for (std::size_t i = 0; i < r.times_s.size(); ++i) EXPECT_NEAR(r.values[i], 3.0 - 2.0 * r.times_s[i], 1e-12) << i;
}

TEST(UniformResample, AHarmonicSurvivesResamplingFromAnAdjustableStep) {
  // A solver's record: Δt wandering between 2 and 3 ms, a 5 rad/s cosine of
  // amplitude 0.7; after resampling, harmonic_series finds it to 1e-4.
  std::vector<double> t, x;
  for (double ti = 0; ti < 12.0; ti += 0.0025 + 0.0005 * std::sin(3.0 * ti))
    t.push_back(ti), x.push_back(0.7 * std::cos(5.0 * ti + 0.3));
  ASSERT_FALSE(is_uniformly_sampled(t));
  const UniformRecord r = resampled_uniform(t, x);
  auto h = harmonic_series(r.times_s, r.values, 5.0, 1);
  ASSERT_TRUE(h.is_ok()) << h.status().message();
  EXPECT_NEAR(h->harmonics[0].amplitude, 0.7, 1e-4);
}

}  // namespace
}  // namespace seaprop
