#include "engine/waves/wave_spectrum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/common/constants.h"

namespace seaprop {
namespace {

constexpr double kG = 9.81;

// Independent reference: plain composite trapezoid of ωⁿ S on a fine grid
// from 0 to `upper` (no tail) — the naïve integral the spectrum must beat.
double trapezoid_moment(const WaveSpectrum& s, int n, double upper, int steps) {
  const double h = upper / steps;
  double sum = 0.0;
  for (int i = 1; i <= steps; ++i) {
    const double w = i * h;
    sum += (i == steps ? 0.5 : 1.0) * std::pow(w, n) * s.density_m2s(w);
  }
  return sum * h;
}

TEST(WaveSpectrum, PiersonMoskowitzPeriodRatiosFromMoments) {
  // docs/reference_formulas.md: PM Tp/Tz = (5π/4)^(1/4) = 1.4077, Tp/T1 = 1.2957.
  for (auto kind : {WaveSpectrum::PeriodKind::kZeroCrossing, WaveSpectrum::PeriodKind::kPeak,
                    WaveSpectrum::PeriodKind::kMean}) {
    auto s = WaveSpectrum::pierson_moskowitz(2.0, 7.0, kind);
    ASSERT_TRUE(s.is_ok());
    const double tp = s->peak_period_s();
    EXPECT_NEAR(tp / s->zero_crossing_period_s(), std::pow(5.0 * kPi / 4.0, 0.25), 1e-4);
    EXPECT_NEAR(tp / s->mean_period_s(), 1.2957, 1e-4);
    EXPECT_NEAR(s->significant_height_m(), 2.0, 1e-12);
  }
}

TEST(WaveSpectrum, PiersonMoskowitzReproducesTheGivenPeriod) {
  using PK = WaveSpectrum::PeriodKind;
  EXPECT_NEAR(WaveSpectrum::pierson_moskowitz(1.0, 5.5, PK::kZeroCrossing)->zero_crossing_period_s(), 5.5, 1e-12);
  EXPECT_NEAR(WaveSpectrum::pierson_moskowitz(1.0, 9.0, PK::kPeak)->peak_period_s(), 9.0, 1e-12);
  EXPECT_NEAR(WaveSpectrum::pierson_moskowitz(1.0, 6.0, PK::kMean)->mean_period_s(), 6.0, 1e-12);
}

TEST(WaveSpectrum, T1FormConstantsRoundToIttc173And691) {
  // ITTC two-parameter spectrum S = 173 Hs² T1⁻⁴ ω⁻⁵ exp(−691 T1⁻⁴ ω⁻⁴)
  // (docs/reference_formulas.md). Recover A and B from S at two frequencies:
  // ln(S ω⁵) = ln A − B ω⁻⁴.
  auto s = WaveSpectrum::pierson_moskowitz(1.0, 1.0, WaveSpectrum::PeriodKind::kMean);
  ASSERT_TRUE(s.is_ok());
  const double w1 = 4.0, w2 = 8.0;
  const double l1 = std::log(s->density_m2s(w1) * std::pow(w1, 5));
  const double l2 = std::log(s->density_m2s(w2) * std::pow(w2, 5));
  const double b = (l2 - l1) / (std::pow(w1, -4) - std::pow(w2, -4));
  const double a = std::exp(l1 + b * std::pow(w1, -4));
  EXPECT_NEAR(b, 691.0, 0.5);
  EXPECT_NEAR(a, 173.0, 0.5);
}

TEST(WaveSpectrum, JonswapPeriodRatiosAndNormalisation) {
  // docs/reference_formulas.md: JONSWAP γ = 3.3: Tp/Tz = 1.2863, Tp/T1 = 1.1986;
  // normalised so 4√m0 = Hs. mpmath quadrature to ∞ gives 1.286340 and 1.198569
  // and a normalisation 0.655760 (vs the approximate 1 − 0.287 ln 3.3 = 0.65734).
  auto s = WaveSpectrum::jonswap(3.0, 10.0, 3.3);
  ASSERT_TRUE(s.is_ok()) << s.status().message();
  EXPECT_NEAR(s->significant_height_m(), 3.0, 1e-10);
  EXPECT_NEAR(10.0 / s->zero_crossing_period_s(), 1.2863404, 1e-5);
  EXPECT_NEAR(10.0 / s->mean_period_s(), 1.1985694, 1e-5);
  EXPECT_NEAR(s->peak_frequency_radps(), kTwoPi / 10.0, 1e-15);
}

TEST(WaveSpectrum, JonswapWithGammaOneIsPiersonMoskowitz) {
  auto j = WaveSpectrum::jonswap(2.0, 8.0, 1.0);
  auto pm = WaveSpectrum::pierson_moskowitz(2.0, 8.0, WaveSpectrum::PeriodKind::kPeak);
  for (double w : {0.4, 0.785, 1.0, 2.5}) EXPECT_NEAR(j->density_m2s(w), pm->density_m2s(w), 1e-14);
}

TEST(WaveSpectrum, TruncatingAtTenPeakFrequenciesBiasesTz) {
  // docs/reference_formulas.md: truncating at 10 ωp lowers PM Tp/Tz to 1.398
  // (mpmath: 1.398896); the analytic tail restores 1.4077.
  auto s = WaveSpectrum::pierson_moskowitz(1.0, 10.0, WaveSpectrum::PeriodKind::kPeak);
  const double wp = s->peak_frequency_radps();
  const double m0 = trapezoid_moment(*s, 0, 10 * wp, 200000);
  const double m2 = trapezoid_moment(*s, 2, 10 * wp, 200000);
  EXPECT_NEAR(10.0 / (kTwoPi * std::sqrt(m0 / m2)), 1.398896, 1e-4);
  EXPECT_NEAR(s->band_moment(2, 0.0, 10 * wp), m2, 1e-6 * m2);
  EXPECT_NEAR(10.0 / s->zero_crossing_period_s(), 1.4077158, 1e-6);
}

TEST(WaveSpectrum, ThesisFormWithAndWithoutWindEqualsHsTzForm) {
  // Representative sea state (thesis 5.4.1): H1/3 1.31 m, Tz 5.5 s. Eqs. 57–59
  // in their consistent reading: α g² = 4π³ H²/Tz⁴ = 0.2325956, β(g/(Vω))⁴ =
  // 16π³/(Tz⁴ω⁴) = 0.5421492 ω⁻⁴ — exactly the Hs–Tz form (Hs²/4π)(2π/Tz)⁴
  // and (1/π)(2π/Tz)⁴ (mpmath, 30 digits). The wind speed cancels.
  auto no_wind = WaveSpectrum::pierson_moskowitz_thesis(1.31, 5.5, kG);
  ASSERT_TRUE(no_wind.is_ok());
  for (double wind : {5.0, 10.0, 25.0}) {
    auto with_wind = WaveSpectrum::pierson_moskowitz_thesis(1.31, 5.5, kG, wind);
    ASSERT_TRUE(with_wind.is_ok());
    for (double w : {0.5, 0.81, 1.0, 1.6, 3.0}) {
      const double hs_tz = std::pow(1.31, 2) / (4 * kPi) * std::pow(kTwoPi / 5.5, 4) * std::pow(w, -5) *
                           std::exp(-std::pow(kTwoPi / 5.5, 4) / kPi * std::pow(w, -4));
      EXPECT_NEAR(with_wind->density_m2s(w), hs_tz, 1e-13 * hs_tz);
      EXPECT_NEAR(no_wind->density_m2s(w), hs_tz, 1e-13 * hs_tz);
    }
    EXPECT_NEAR(with_wind->significant_height_m(), 1.31, 1e-12);
    EXPECT_NEAR(with_wind->zero_crossing_period_s(), 5.5, 1e-12);
  }
}

TEST(WaveSpectrum, ThesisFormAsPrintedDoesNotReproduceTheSeaState) {
  // Printed Eq. 58 (α = 4π³(H/(gTz))²) and exponent (g/(Vω²))⁴ give
  // S = 7.036 ω⁻⁵ exp(−0.5421 ω⁻⁸): 4√m0 = 5.820177 m and Tz = 4.742550 s
  // (mpmath quadrature), not 1.31 m and 5.5 s. Wind speed cancels here too.
  auto printed = WaveSpectrum::pierson_moskowitz_thesis_as_printed(1.31, 5.5, kG, 12.0);
  auto printed_no_wind = WaveSpectrum::pierson_moskowitz_thesis_as_printed(1.31, 5.5, kG);
  ASSERT_TRUE(printed.is_ok());
  EXPECT_NEAR(printed->significant_height_m(), 5.820177, 1e-5);
  EXPECT_NEAR(printed->zero_crossing_period_s(), 4.742550, 1e-5);
  EXPECT_NEAR(printed->density_m2s(1.1), printed_no_wind->density_m2s(1.1), 1e-13);
}

TEST(WaveSpectrum, ClosedFormMomentsAgreeWithFineQuadratureToInfinity) {
  // Trapezoid to 400 ωp plus the analytic ∫ A ω^{n−5} beyond (e^{−Bω⁻⁴} ≈ 1 there).
  auto s = WaveSpectrum::pierson_moskowitz(1.5, 6.0, WaveSpectrum::PeriodKind::kZeroCrossing);
  const double upper = 400 * s->peak_frequency_radps();
  const double a = s->density_m2s(upper) * std::pow(upper, 5);
  for (int n = 0; n <= 2; ++n) {
    const double ref = trapezoid_moment(*s, n, upper, 2000000) + a * std::pow(upper, n - 4) / (4 - n);
    EXPECT_NEAR(s->moment(n), ref, 1e-7 * ref) << "n = " << n;
  }
  EXPECT_TRUE(std::isinf(s->moment(4)));
}

TEST(WaveSpectrum, TableMomentsAreExactForLinearInterpolantPlusTail) {
  // Triangle S = 1 − |ω − 1| on [0, 2] plus a zero tail (S_N = 0):
  // m0 = 1, m1 = 1, m2 = 7/6 (hand integration).
  auto t = WaveSpectrum::tabulated({0.0, 1.0, 2.0}, {0.0, 1.0, 0.0});
  ASSERT_TRUE(t.is_ok());
  EXPECT_NEAR(t->moment(0), 1.0, 1e-14);
  EXPECT_NEAR(t->moment(1), 1.0, 1e-14);
  EXPECT_NEAR(t->moment(2), 7.0 / 6.0, 1e-14);
  // Non-zero last value c at ω_N: tail ∫ c (ω_N/ω)⁵ dω = c ω_N/4.
  auto tail = WaveSpectrum::tabulated({1.0, 2.0, 3.0}, {1.0, 1.0, 1.0});
  ASSERT_TRUE(tail.is_ok());
  EXPECT_NEAR(tail->moment(0), 2.0 + 3.0 / 4.0, 1e-13);
  EXPECT_NEAR(tail->moment(2), (27.0 - 1.0) / 3.0 + 9.0 * 3.0 / 2.0, 1e-12);  // c ω_N³/2 tail
}

TEST(WaveSpectrum, TabulatedPmApproachesAnalyticPeriods) {
  auto pm = WaveSpectrum::pierson_moskowitz(2.0, 6.0, WaveSpectrum::PeriodKind::kZeroCrossing);
  std::vector<double> w, sv;
  for (int i = 0; i <= 400; ++i) {
    w.push_back(0.2 + 0.01 * i);  // 0.2 .. 4.2 rad/s, ωp ≈ 0.74
    sv.push_back(pm->density_m2s(w.back()));
  }
  auto t = WaveSpectrum::tabulated(w, sv);
  ASSERT_TRUE(t.is_ok());
  EXPECT_NEAR(t->significant_height_m(), 2.0, 2e-4);
  EXPECT_NEAR(t->zero_crossing_period_s(), 6.0, 6e-4);
}

TEST(WaveSpectrum, RejectsInvalidInputsNamingTheParameter) {
  auto bad_hs = WaveSpectrum::pierson_moskowitz(-1.0, 6.0, WaveSpectrum::PeriodKind::kPeak);
  ASSERT_FALSE(bad_hs.is_ok());
  EXPECT_NE(bad_hs.status().message().find("hs_m"), std::string::npos);
  EXPECT_FALSE(WaveSpectrum::jonswap(1.0, 8.0, 0.5).is_ok());
  EXPECT_FALSE(WaveSpectrum::pierson_moskowitz_thesis(1.31, 5.5, kG, 0.0).is_ok());
  EXPECT_FALSE(WaveSpectrum::tabulated({0.1, 0.2}, {1.0, 1.0}).is_ok());
  auto decreasing = WaveSpectrum::tabulated({0.1, 0.3, 0.2}, {1.0, 1.0, 1.0});
  ASSERT_FALSE(decreasing.is_ok());
  EXPECT_NE(decreasing.status().message().find("omega_radps[2]"), std::string::npos);
  EXPECT_FALSE(WaveSpectrum::tabulated({0.1, 0.2, 0.3}, {1.0, -1.0, 1.0}).is_ok());
  EXPECT_FALSE(WaveSpectrum::tabulated({0.1, 0.2, 0.3}, {0.0, 0.0, 0.0}).is_ok());
}

}  // namespace
}  // namespace seaprop
