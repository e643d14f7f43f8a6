#include "engine/analysis/record_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/common/constants.h"

namespace seaprop {
namespace {

std::vector<double> sine_record(double amplitude, double period, double offset, double dt, int samples) {
  std::vector<double> x(static_cast<std::size_t>(samples));
  for (int i = 0; i < samples; ++i) x[static_cast<std::size_t>(i)] = offset + amplitude * std::sin(kTwoPi * i * dt / period + 0.3);
  return x;
}

TEST(RecordStatistics, PureSineGivesVarianceHalfAmplitudeSquaredAndItsPeriod) {
  // a sin(ωt): m0 = a²/2, m2 = a²ω²/2, so H1/3 = 4√m0 = 2√2 a and Tz = T.
  // 40 whole periods of 2 s at Δt = 0.01 s; the 4th-order stencil's error in
  // m2 is (ωΔt)⁴/15 ≈ 6e-8 relative.
  const double a = 0.45, period = 2.0, dt = 0.01;
  const auto x = sine_record(a, period, 0.12, dt, 8000);
  auto r = record_statistics(x, dt);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  EXPECT_NEAR(r->mean_m, 0.12, 1e-12);
  EXPECT_NEAR(r->m0_m2, a * a / 2, 1e-12);
  EXPECT_NEAR(r->significant_height_m, 2 * std::sqrt(2.0) * a, 1e-10);
  EXPECT_NEAR(r->zero_crossing_period_s, period, 1e-6);
  EXPECT_EQ(r->sample_count, 8000u);
}

TEST(RecordStatistics, NonIntegerPeriodCountGivesThePeriodWithinTheWindowBound) {
  // Over n_c = 37.3 periods, mean sin² = ½ − ε and mean cos² = ½ + ε with
  // |ε| ≤ 1/(4π n_c) ([sin 2θ] over the window / (4ωD)), so Tz = T √((½−ε)/(½+ε))
  // is within 1/(2π n_c) + O(n_c⁻²) of T. No end/leakage blow-up of m2.
  const double cycles = 37.3;
  const auto x = sine_record(1.0, 3.0, 0.0, 0.02, static_cast<int>(cycles * 150) + 1);
  auto r = record_statistics(x, 0.02);
  ASSERT_TRUE(r.is_ok());
  const double bound = 1.0 / (2 * kPi * cycles) + 1.0 / std::pow(kPi * cycles, 2);
  EXPECT_NEAR(r->zero_crossing_period_s, 3.0, 3.0 * bound);
}

TEST(Periodogram, SineInItsBinCarriesItsVariance) {
  // 40 whole periods → the sine sits in bin k = 40 with S Δω = a²/2, and
  // Σ S Δω = m0 (Parseval).
  const double a = 0.45, period = 2.0, dt = 0.01;
  const auto x = sine_record(a, period, 0.12, dt, 8000);
  auto p = periodogram(x, dt);
  ASSERT_TRUE(p.is_ok());
  EXPECT_NEAR(p->d_omega_radps, kTwoPi / 80.0, 1e-15);
  EXPECT_NEAR(p->omega_radps[40], kTwoPi / period, 1e-12);
  EXPECT_NEAR(p->s_m2s[40] * p->d_omega_radps, a * a / 2, 1e-12);
  double total = 0.0;
  for (double s : p->s_m2s) total += s * p->d_omega_radps;
  EXPECT_NEAR(total, a * a / 2, 1e-12);
  EXPECT_NEAR(p->s_m2s[0], 0.0, 1e-20);  // mean removed
}

TEST(RecordStatistics, RejectsShortOrInvalidRecords) {
  EXPECT_FALSE(record_statistics({1, 2, 3}, 0.1).is_ok());
  EXPECT_FALSE(record_statistics(std::vector<double>(10, 0.0), 0.0).is_ok());
  std::vector<double> bad(10, 0.0);
  bad[4] = NAN;
  auto r = record_statistics(bad, 0.1);
  ASSERT_FALSE(r.is_ok());
  EXPECT_NE(r.status().message().find("sample 4"), std::string::npos);
}

}  // namespace
}  // namespace seaprop
