#include "engine/waves/regular_wave.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/common/constants.h"

namespace seaprop {
namespace {

constexpr double kG = 9.80665;
constexpr double kLppThesisDtc = 5.577;  // thesis Table 9 (docs/validation/cases.md B)

TEST(RegularWave, DtcCase1FromLambdaOverLppGivesThePrintedPeriod) {
  // docs/validation/cases.md B2: λ/Lpp 0.187, H 0.060 m, printed Tw 0.82 s. Deep water:
  // T = √(2πλ/g) = 0.81743 s, which rounds to the printed 0.82 s.
  auto wave = RegularWave::from_height_and_wavelength(0.060, 0.187 * kLppThesisDtc, kG);
  ASSERT_TRUE(wave.is_ok()) << wave.status().message();
  EXPECT_NEAR(wave->period_s(), 0.8174303, 1e-6);
  EXPECT_NEAR(wave->period_s(), 0.82, 0.005);
  EXPECT_EQ(wave->given(), RegularWave::GivenQuantity::kWavelength);
  EXPECT_NE(wave->description().find("(given)"), std::string::npos);
}

TEST(RegularWave, DtcCases2And3PrintedPeriodsDisagreeWithTheirWavelengths) {
  // docs/validation/cases.md B2–B4: the thesis prints Tw 1.24 s (λ/Lpp 0.303) and
  // 1.49 s (λ/Lpp 0.451); deep-water dispersion gives 1.0405 s and 1.2695 s.
  // The discrepancy (0.20 s and 0.22 s, ≈ 19 % and 17 % of the dispersion
  // period, 40× the ±0.005 s rounding of the printed values) is in the source;
  // we define the cases by λ/Lpp and H and do not "fix" either number.
  struct Case { double lambda_over_lpp, height_m, printed_period_s, dispersion_period_s; };
  for (const Case c : {Case{0.303, 0.087, 1.24, 1.0405219}, Case{0.451, 0.119, 1.49, 1.2694576}}) {
    auto wave = RegularWave::from_height_and_wavelength(c.height_m, c.lambda_over_lpp * kLppThesisDtc, kG);
    ASSERT_TRUE(wave.is_ok()) << wave.status().message();
    EXPECT_NEAR(wave->period_s(), c.dispersion_period_s, 1e-6);
    EXPECT_GT(std::abs(wave->period_s() - c.printed_period_s), 0.19)
        << "printed period unexpectedly consistent for λ/Lpp " << c.lambda_over_lpp;
  }
}

TEST(RegularWave, FromPeriodDerivesWavelengthAndRecordsPeriodAsGiven) {
  auto wave = RegularWave::from_height_and_period(1.0, 8.0, kG, 10.0);
  ASSERT_TRUE(wave.is_ok());
  EXPECT_EQ(wave->given(), RegularWave::GivenQuantity::kPeriod);
  EXPECT_NEAR(wave->wavelength_m(), 70.88340808211348, 1e-9);  // see dispersion_test
}

TEST(RegularWave, ComponentHasHalfHeightAmplitudeAndZeroPhase) {
  auto wave = RegularWave::from_height_and_period(2.0, 6.0, kG);
  ASSERT_TRUE(wave.is_ok());
  const WaveComponent c = wave->component();
  EXPECT_DOUBLE_EQ(c.amplitude_m, 1.0);
  EXPECT_DOUBLE_EQ(c.phase_rad, 0.0);
  EXPECT_NEAR(c.omega_radps, kTwoPi / 6.0, 1e-15);
  EXPECT_NEAR(c.wavenumber_radpm, c.omega_radps * c.omega_radps / kG, 1e-14);
}

TEST(RegularWave, RejectsSteepnessAtOrAboveOneSeventh) {
  const double lambda = 7.0;
  auto steep = RegularWave::from_height_and_wavelength(1.0, lambda, kG);  // H/λ = 1/7 exactly
  ASSERT_FALSE(steep.is_ok());
  EXPECT_EQ(steep.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(steep.status().message().find("steepness"), std::string::npos);
  EXPECT_TRUE(RegularWave::from_height_and_wavelength(0.99, lambda, kG).is_ok());
}

TEST(RegularWave, RejectsNonPositiveInputsNamingTheParameter) {
  auto h = RegularWave::from_height_and_period(0.0, 1.0, kG);
  ASSERT_FALSE(h.is_ok());
  EXPECT_NE(h.status().message().find("height_m"), std::string::npos);
  auto t = RegularWave::from_height_and_period(0.1, -1.0, kG);
  ASSERT_FALSE(t.is_ok());
  EXPECT_NE(t.status().message().find("period_s"), std::string::npos);
  auto l = RegularWave::from_height_and_wavelength(0.1, NAN, kG);
  ASSERT_FALSE(l.is_ok());
  EXPECT_NE(l.status().message().find("wavelength_m"), std::string::npos);
  auto d = RegularWave::from_height_and_period(0.1, 1.0, kG, 0.0);
  ASSERT_FALSE(d.is_ok());
  EXPECT_NE(d.status().message().find("depth_m"), std::string::npos);
}

}  // namespace
}  // namespace seaprop
