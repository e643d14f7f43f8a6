#include "engine/waves/wave_synthesis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "engine/analysis/record_statistics.h"
#include "engine/common/constants.h"
#include "engine/waves/linear_wave_field.h"

namespace seaprop {
namespace {

constexpr double kG = 9.81;

WaveSpectrum rss_spectrum() {  // thesis 5.4.1 representative sea state
  return WaveSpectrum::pierson_moskowitz(1.31, 5.5, WaveSpectrum::PeriodKind::kZeroCrossing).value();
}

TEST(WaveSynthesis, ConstantSpacingAmplitudesFollowEq60) {
  const WaveSpectrum s = rss_spectrum();
  DiscretisationOptions o{.component_count = 1000, .spacing = FrequencySpacing::kConstant,
                          .omega_min_radps = 0.2, .omega_max_radps = 5.0, .seed = 7};
  auto comps = discretise(s, o, kG);
  ASSERT_TRUE(comps.is_ok()) << comps.status().message();
  ASSERT_EQ(comps->size(), 1000u);
  const double dw = 4.8 / 1000;
  double midpoint_sum = 0.0;
  for (std::size_t i = 0; i < comps->size(); ++i) {
    const WaveComponent& c = (*comps)[i];
    EXPECT_NEAR(c.omega_radps, 0.2 + (i + 0.5) * dw, 1e-13);
    EXPECT_DOUBLE_EQ(c.amplitude_m, std::sqrt(2.0 * s.density_m2s(c.omega_radps) * dw));  // Eq. 60
    EXPECT_NEAR(c.wavenumber_radpm, c.omega_radps * c.omega_radps / kG, 1e-14);
    EXPECT_GE(c.phase_rad, 0.0);
    EXPECT_LT(c.phase_rad, kTwoPi);
    midpoint_sum += s.density_m2s(c.omega_radps) * dw;
  }
  // Discrete identity Σ a²/2 = Σ S(ω_i) Δω, and the midpoint rule with 1000
  // bins matches the band's m0 (error ~ Δω² S''/24 ≈ 1e-6 relative).
  const double variance = component_variance_m2(*comps);
  EXPECT_NEAR(variance, midpoint_sum, 1e-14 * variance);
  const double band_m0 = s.band_moment(0, 0.2, 5.0);
  EXPECT_NEAR(variance, band_m0, 1e-5 * band_m0);
  ASSERT_TRUE(repetition_period_s(*comps).has_value());
  EXPECT_NEAR(*repetition_period_s(*comps), kTwoPi / dw, 1e-9);
}

TEST(WaveSynthesis, EqualEnergyBinsHoldEqualVarianceAndDoNotRepeat) {
  const WaveSpectrum s = rss_spectrum();
  DiscretisationOptions o{.component_count = 100, .spacing = FrequencySpacing::kEqualEnergy,
                          .omega_min_radps = 0.3, .omega_max_radps = 4.0, .seed = 1};
  auto comps = discretise(s, o, kG);
  ASSERT_TRUE(comps.is_ok());
  const double band_m0 = s.band_moment(0, 0.3, 4.0);
  for (const WaveComponent& c : *comps) EXPECT_NEAR(0.5 * c.amplitude_m * c.amplitude_m, band_m0 / 100, 1e-5 * band_m0 / 100);
  EXPECT_NEAR(component_variance_m2(*comps), band_m0, 1e-9 * band_m0);
  EXPECT_FALSE(repetition_period_s(*comps).has_value());
  for (std::size_t i = 1; i < comps->size(); ++i) EXPECT_GT((*comps)[i].omega_radps, (*comps)[i - 1].omega_radps);
}

TEST(WaveSynthesis, SameSeedGivesIdenticalBitsDifferentSeedDifferentPhases) {
  const WaveSpectrum s = rss_spectrum();
  DiscretisationOptions o{.component_count = 64, .omega_min_radps = 0.3, .omega_max_radps = 3.0, .seed = 2024};
  const auto a = discretise(s, o, kG).value();
  const auto b = discretise(s, o, kG).value();
  o.seed = 2025;
  const auto c = discretise(s, o, kG).value();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(WaveComponent)), 0);
  int differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differing += a[i].phase_rad != c[i].phase_rad;
  EXPECT_EQ(differing, 64);
  // Phases are (x >> 11)·2⁻⁵³·2π of successive mt19937_64 outputs; the 10000th
  // output of mt19937_64 with the default seed is 9981545732273789042 (C++ standard
  // [rand.predef]), which fixes the engine's stream independently of this code.
  std::mt19937_64 rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ULL);
  EXPECT_DOUBLE_EQ(phase_from_bits(~0ULL), (std::ldexp(1.0, 53) - 1) * std::ldexp(1.0, -53) * kTwoPi);
  EXPECT_EQ(phase_from_bits(0), 0.0);
}

TEST(WaveSynthesis, LongRecordReproducesHsAndTzWithinStatisticalError) {
  // 400 equal-energy components (no repetition) in 0.25..5 rad/s, one hour at
  // Δt = 0.1 s at a fixed point. For a Gaussian sea the sample variance over a
  // duration T has Var(m̂0) ≈ (2π/T) ∫ S² dω, Var(m̂2) ≈ (2π/T) ∫ ω⁴S² dω
  // (one-sided S; from Var = (2/T)∫R(τ)²dτ for a Gaussian process and
  // Parseval ∫R²dτ = π∫S²dω; σ(Hs)/Hs = σ(m0)/(2 m0)). A random-phase sum
  // has slightly less spread, so 4σ is a conservative bound that a correct
  // synthesis fails with probability < 1e-4, while a 10 % amplitude error fails.
  const WaveSpectrum s = rss_spectrum();
  DiscretisationOptions o{.component_count = 400, .spacing = FrequencySpacing::kEqualEnergy,
                          .omega_min_radps = 0.25, .omega_max_radps = 5.0, .seed = 99};
  LinearWaveField field(discretise(s, o, kG).value(), 0.0);
  const double dt = 0.1, duration = 3600.0;
  std::vector<double> record;
  for (int i = 0; i * dt < duration; ++i) record.push_back(field.elevation_m(0.0, i * dt));
  auto stats = record_statistics(record, dt);
  ASSERT_TRUE(stats.is_ok());
  double s2 = 0.0, w4s2 = 0.0;
  for (double w = 0.25; w < 5.0; w += 1e-3) {
    const double d = s.density_m2s(w);
    s2 += d * d * 1e-3;
    w4s2 += std::pow(w, 4) * d * d * 1e-3;
  }
  const double m0 = s.band_moment(0, 0.25, 5.0), m2 = s.band_moment(2, 0.25, 5.0);
  const double rel_m0 = std::sqrt(kTwoPi / duration * s2) / m0;
  const double rel_m2 = std::sqrt(kTwoPi / duration * w4s2) / m2;
  EXPECT_LT(rel_m0, 0.05);  // the test is informative only if σ is small
  EXPECT_NEAR(stats->significant_height_m, 4 * std::sqrt(m0), 4 * 0.5 * rel_m0 * 4 * std::sqrt(m0));
  EXPECT_NEAR(s.significant_height_m(), 4 * std::sqrt(m0), 1e-3 * 1.31);  // band loses < 0.1 % of Hs
  const double tz_band = kTwoPi * std::sqrt(m0 / m2);
  const double rel_tz = 0.5 * std::hypot(rel_m0, rel_m2);
  EXPECT_NEAR(stats->zero_crossing_period_s, tz_band, 4 * rel_tz * tz_band);
}

TEST(WaveSynthesis, EnergyBandOfPiersonMoskowitzMatchesClosedForm) {
  // PM energy below ω is m0 exp(−B ω⁻⁴) (integrate A ω⁻⁵ e^{−Bω⁻⁴}), so the
  // band losing 0.1 % below and 0.1 % above is ω_lo = (B/ln(1/0.001))^{1/4},
  // ω_hi = (B/−ln(1−0.001))^{1/4}; B = (5/4) ωp⁴.
  const WaveSpectrum s = rss_spectrum();
  auto band = energy_band_radps(s, 0.002);
  ASSERT_TRUE(band.is_ok());
  const double b = 1.25 * std::pow(s.peak_frequency_radps(), 4);
  EXPECT_NEAR(band->first, std::pow(b / std::log(1000.0), 0.25), 1e-9);
  EXPECT_NEAR(band->second, std::pow(b / -std::log1p(-0.001), 0.25), 1e-8);
  EXPECT_FALSE(energy_band_radps(s, 0.0).is_ok());
}

TEST(WaveSynthesis, RejectsBadOptions) {
  const WaveSpectrum s = rss_spectrum();
  auto n = discretise(s, {.component_count = 0, .omega_min_radps = 0.1, .omega_max_radps = 2.0}, kG);
  ASSERT_FALSE(n.is_ok());
  EXPECT_NE(n.status().message().find("component_count"), std::string::npos);
  EXPECT_FALSE(discretise(s, {.component_count = 10, .omega_min_radps = 2.0, .omega_max_radps = 1.0}, kG).is_ok());
  EXPECT_FALSE(discretise(s, {.component_count = 10, .omega_min_radps = 20.0, .omega_max_radps = 20.0}, kG).is_ok());
  EXPECT_FALSE(discretise(s, {.component_count = 10, .omega_min_radps = 0.0, .omega_max_radps = 0.01}, kG).is_ok());
}

}  // namespace
}  // namespace seaprop
