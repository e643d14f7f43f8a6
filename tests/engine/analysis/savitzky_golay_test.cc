#include <gtest/gtest.h>

#include <cmath>

#include "engine/analysis/savitzky_golay.h"

namespace seaprop {
namespace {

TEST(SavitzkyGolay, FivePointQuadraticCoefficientsAreTheClassicalOnes) {
  // Savitzky & Golay (1964), Table I: (−3, 12, 17, 12, −3)/35.
  auto c = savitzky_golay_coefficients(5, 2);
  ASSERT_TRUE(c.is_ok()) << c.status().message();
  const double expected[] = {-3, 12, 17, 12, -3};
  for (int j = 0; j < 5; ++j) EXPECT_NEAR((*c)[j], expected[j] / 35.0, 1e-14) << j;
}

TEST(SavitzkyGolay, SevenPointQuadraticCoefficientsAreTheClassicalOnes) {
  // Savitzky & Golay (1964), Table I: (−2, 3, 6, 7, 6, 3, −2)/21.
  auto c = savitzky_golay_coefficients(7, 3);  // a cubic has the same centre weights
  ASSERT_TRUE(c.is_ok());
  const double expected[] = {-2, 3, 6, 7, 6, 3, -2};
  for (int j = 0; j < 7; ++j) EXPECT_NEAR((*c)[j], expected[j] / 21.0, 1e-14) << j;
}

TEST(SavitzkyGolay, EdgeRowsAreTheFitEvaluatedOffCentre) {
  // Hat-matrix rows of the 5-point quadratic at offsets −2 and −1, by exact
  // rational arithmetic of V (VᵀV)⁻¹ Vᵀ: (31, 9, −3, −5, 3)/35, (9, 13, 12, 6, −5)/35.
  auto h = savitzky_golay_projection(5, 2);
  ASSERT_TRUE(h.is_ok());
  const double row0[] = {31, 9, -3, -5, 3}, row1[] = {9, 13, 12, 6, -5};
  for (int j = 0; j < 5; ++j) {
    EXPECT_NEAR((*h)(0, j), row0[j] / 35.0, 1e-14);
    EXPECT_NEAR((*h)(1, j), row1[j] / 35.0, 1e-14);
    EXPECT_NEAR((*h)(4, j), row0[4 - j] / 35.0, 1e-14);  // mirror image at the other end
  }
}

TEST(SavitzkyGolay, SmoothingPreservesAQuadraticIncludingTheEdges) {
  std::vector<double> x;
  for (int i = 0; i < 40; ++i) x.push_back(3.0 - 0.4 * i + 0.07 * i * i);
  auto y = savitzky_golay_smooth(x, 9, 2);
  ASSERT_TRUE(y.is_ok());
  ASSERT_EQ(y->size(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR((*y)[i], x[i], 1e-12 * (1 + std::abs(x[i]))) << i;
}

TEST(SavitzkyGolay, SmoothingRemovesAnAlternatingComponent) {
  // (−1)^n is the Nyquist component; the 5-point quadratic's response there is
  // Σ c_j (−1)^j = (−3 − 12 + 17 − 12 − 3)/35 = −13/35.
  std::vector<double> x;
  for (int i = 0; i < 30; ++i) x.push_back(i % 2 == 0 ? 1.0 : -1.0);
  auto y = savitzky_golay_smooth(x, 5, 2);
  ASSERT_TRUE(y.is_ok());
  for (std::size_t i = 2; i + 2 < x.size(); ++i) EXPECT_NEAR((*y)[i], -13.0 / 35.0 * x[i], 1e-14);
}

TEST(SavitzkyGolay, ThesisPresetIsTheNearestOddWindowToTwentiethOfThePeriod) {
  // Te = 1.2 s, Δt = 0.0023 s: Te/20 = 26.09 samples → 27 (25 is farther).
  auto p = savitzky_golay_preset(1.2, 0.0023);
  ASSERT_TRUE(p.is_ok());
  EXPECT_EQ(p->window_samples, 27u);
  EXPECT_EQ(p->order, 2u);
  // Te/20 = 2.5 samples, but a quadratic needs at least order + 2 = 4 → 5.
  auto small = savitzky_golay_preset(1.0, 0.02);
  ASSERT_TRUE(small.is_ok());
  EXPECT_EQ(small->window_samples, 5u);
  auto cubic = savitzky_golay_preset(1.0, 0.02, 3);
  ASSERT_TRUE(cubic.is_ok());
  EXPECT_EQ(cubic->window_samples, 5u);
}

TEST(SavitzkyGolay, RejectsEvenWindowAndTooHighOrder) {
  auto even = savitzky_golay_coefficients(6, 2);
  ASSERT_FALSE(even.is_ok());
  EXPECT_NE(even.status().message().find("window = 6"), std::string::npos);
  auto order = savitzky_golay_coefficients(5, 5);
  ASSERT_FALSE(order.is_ok());
  EXPECT_NE(order.status().message().find("order = 5"), std::string::npos);
  auto short_record = savitzky_golay_smooth({1.0, 2.0, 3.0}, 5, 2);
  ASSERT_FALSE(short_record.is_ok());
  auto bad_dt = savitzky_golay_preset(1.0, 0.0);
  ASSERT_FALSE(bad_dt.is_ok());
  EXPECT_NE(bad_dt.status().message().find("dt_s"), std::string::npos);
}

}  // namespace
}  // namespace seaprop
