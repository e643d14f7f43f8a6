// Added resistance (docs/engine.md §3.3): Liu & Papanikolaou against a hand
// computation of the formula, its limits, the spectral mean and Newman's
// slowly varying force against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/common/constants.h"
#include "engine/seakeeping/added_resistance.h"

namespace seaprop {
namespace {

constexpr double kG = 9.81, kRho = 998.8;

// The thesis's DTC model (docs/validation/cases.md B): L 5.577 m, B 0.801 m, T 0.228 m
// even keel, CB 0.661, kyy = 1.372 m (√(I55/m)) → kyy/L = 0.246010, Fn 0.139
// → U = 0.139·√(9.81·5.577) = 1.028134 m/s; LE = 1.5 m stated for the test.
LiuPapanikolaouInput dtc_model() {
  LiuPapanikolaouInput in;
  in.lpp_m = 5.577;
  in.beam_m = 0.801;
  in.draught_aft_m = in.draught_fore_m = 0.228;
  in.block_coefficient = 0.661;
  in.pitch_gyradius_over_lpp = 1.372 / 5.577;
  in.speed_mps = 0.139 * std::sqrt(kG * 5.577);
  in.entrance_length_m = 1.5;
  in.density_kgpm3 = kRho;
  in.gravity_mps2 = kG;
  return in;
}

double omega_for(double lambda_m) { return std::sqrt(2 * kPi * kG / lambda_m); }

// Hand computation (docs/reference_formulas.md, α = π), λ/L = 1 (ω = 3.32448 rad/s):
//   ln(B/T) = ln(3.51316) = 1.25651
//   a1 = 60.3·0.661^1.34·(4·0.24601)²·(0.87/0.661)^1.139 / 1.25651 = 36.4879
//   a2 = 0.139^1.5·e^(−3.5·0.139) = 0.0318594 (Fn ≥ 0.12), a3 = 1 (no trim)
//   ω̄ = 2.142·0.24601^(1/3)·1·[1 − (0.111/0.661)(1.25651 − 1.01160)]
//       ·(0.661/0.65)^0.17·(−1.377·0.139² + 1.157·0.139 + 0.618) = 0.970839 < 1
//   b1 = 11, d1 = 566·(5.577·0.661/0.801)^−2.66 = 9.75702
//   RAWM/ζ² = 4·998.8·9.81·0.801²/5.577·a1·a2·ω̄^11·e^((11/9.75702)(1 − ω̄^9.75702)) = 5022.02 N/m²
//   αT = 1 − e^(−4π(0.228/5.577 − 0.228/(2.5·5.577))) = 0.265264
//   E1 = atan(0.495·0.801/1.5) = 0.258420 rad
//   RAWR/ζ² = (2.25/2)·998.8·9.81·0.801·αT·sin²E1·(1 + 2·3.32448·1.028134/9.81)
//             ·(0.87/0.661)^(1 + 4√0.139) = 514.603 N/m²
// and at λ/L = 0.303 (ω = 6.03953): ω̄ = 1.76371 ≥ 1, b1 = −8.5,
//   d1 = −566·(5.577/0.801)^−2.66·4 = −12.9752, RAWM/ζ² = 81.1264,
//   αT = 0.774631, RAWR/ζ² = 2006.76 N/m².
TEST(LiuPapanikolaou, MatchesTheFormulaWorkedByHandForTheDtcModel) {
  const LiuPapanikolaouInput in = dtc_model();
  Result<AddedResistanceParts> one = liu_papanikolaou(in, omega_for(5.577), 5.577);
  ASSERT_TRUE(one.is_ok()) << one.status().message();
  EXPECT_NEAR(one->motion_n_per_m2, 5022.02, 0.01);
  EXPECT_NEAR(one->reflection_n_per_m2, 514.603, 0.001);
  Result<AddedResistanceParts> shorter = liu_papanikolaou(in, omega_for(0.303 * 5.577), 0.303 * 5.577);
  ASSERT_TRUE(shorter.is_ok());
  EXPECT_NEAR(shorter->motion_n_per_m2, 81.1264, 0.001);
  EXPECT_NEAR(shorter->reflection_n_per_m2, 2006.76, 0.01);
  const double scale = kRho * kG * 0.801 * 0.801 / 5.577;  // ρgB²/L
  std::printf("DTC model L&P: λ/L 1.0 Raw/ζ² %.1f N/m² (σaw = %.2f), λ/L 0.303 %.1f N/m² (σaw = %.2f)\n",
              one->total_n_per_m2(), one->total_n_per_m2() / scale, shorter->total_n_per_m2(),
              shorter->total_n_per_m2() / scale);
}

TEST(LiuPapanikolaou, LimitsInVeryLongAndVeryShortWaves) {
  const LiuPapanikolaouInput in = dtc_model();
  // λ/L = 10: ω̄ ≪ 1, ω̄^11 → 0; the reflection vanishes beyond λ/L 2.5.
  Result<AddedResistanceParts> lng = liu_papanikolaou(in, omega_for(10 * 5.577), 10 * 5.577);
  ASSERT_TRUE(lng.is_ok());
  EXPECT_LT(lng->motion_n_per_m2, 1e-3 * 5022.02);
  EXPECT_EQ(lng->reflection_n_per_m2, 0.0);
  // λ/L = 0.02: the motion part decays like ω̄^−8.5; the reflection tends
  // to its asymptote with αT → 1: (2.25/2)ρgB sin²E1 (1 + 2ωU/g)(0.87/CB)^(1+4√Fn).
  const double lambda = 0.02 * 5.577, w = omega_for(lambda);
  Result<AddedResistanceParts> sht = liu_papanikolaou(in, w, lambda);
  ASSERT_TRUE(sht.is_ok());
  EXPECT_LT(sht->motion_n_per_m2, 1e-2 * sht->reflection_n_per_m2);
  const double asymptote = 2.25 / 2 * kRho * kG * 0.801 * std::pow(std::sin(std::atan(0.495 * 0.801 / 1.5)), 2) *
                           (1 + 2 * w * in.speed_mps / kG) * std::pow(0.87 / 0.661, 1 + 4 * std::sqrt(0.139));
  EXPECT_NEAR(sht->reflection_n_per_m2, asymptote, 0.01 * asymptote);
}

TEST(LiuPapanikolaou, RejectsABeamBelowTheDraught) {
  LiuPapanikolaouInput in = dtc_model();
  in.beam_m = 0.2;
  EXPECT_FALSE(liu_papanikolaou(in, 3.0, 5.0).is_ok());
}

// 2∫S·c dω = 2·c·m0 over the band (m0 of the band from the spectrum's own
// closed-form moments).
TEST(AddedResistanceSpectrum, MeanOfAConstantTransferFunctionIsTwiceM0TimesIt) {
  Result<WaveSpectrum> s = WaveSpectrum::jonswap(2.0, 8.0, 3.3);
  ASSERT_TRUE(s.is_ok());
  const double lo = 0.2, hi = 4.0, c = 1234.5;
  const double mean = mean_in_spectrum(
      *s, [c](double) { return c; }, lo, hi, 80);
  EXPECT_NEAR(mean, 2 * c * s->band_moment(0, lo, hi), 1e-6 * mean);
  // Hs = 2 m: m0 = Hs²/16 = 0.25 m², nearly all of it in the band.
  EXPECT_NEAR(mean, 2 * c * 0.25, 0.01 * mean);
}

// Two components: |a1√T1 e^{iθ1} + a2√T2 e^{iθ2}|² =
// a1²T1 + a2²T2 + 2a1a2√(T1T2) cos(θ1 − θ2), a beat at ωe1 − ωe2.
TEST(NewmanApproximation, TwoComponentsGiveTheBeatAtTheDifferenceFrequency) {
  const std::vector<DriftComponent> c = {{0.5, 1.1, 0.3, 400.0}, {0.3, 1.2, -0.7, 900.0}};
  for (double t : {0.0, 7.3, 31.4}) {
    const double expected =
        0.25 * 400 + 0.09 * 900 + 2 * 0.5 * 0.3 * std::sqrt(400.0 * 900.0) * std::cos((1.1 - 1.2) * t + 0.3 + 0.7);
    EXPECT_NEAR(newman_slowly_varying_force(c, t), expected, 1e-9 * expected);
  }
  // Mean over the beat period 2π/0.1 = the sum of the regular-wave means.
  double mean = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) mean += newman_slowly_varying_force(c, i * (2 * kPi / 0.1) / n) / n;
  EXPECT_NEAR(mean, 0.25 * 400 + 0.09 * 900, 1e-9 * mean);
}

TEST(FaltinsenShortWave, WallSidedWedgeBowGivesHalfRhoGBSin2E) {
  // A wedge bow of half-angle E: ∫sin²θ n1 dl = B sin²E (both sides).
  std::vector<StripSection> strips;
  const double E = 0.3, B = 2.0, len = 0.5 * B / std::tan(E);
  for (int i = 0; i <= 40; ++i) {
    StripSection s;
    s.x_m = i * len / 40;
    s.beam_m = B * (1 - static_cast<double>(i) / 40);
    s.width_m = len / 40;
    strips.push_back(s);
  }
  EXPECT_NEAR(bow_reflection_integral_m(strips), B * std::sin(E) * std::sin(E), 1e-9);
  EXPECT_NEAR(faltinsen_short_wave(1.0, 2.0, 0.0, 1.0, 1000.0, 9.81), 0.5 * 1000 * 9.81, 1e-9);
}

}  // namespace
}  // namespace seaprop
