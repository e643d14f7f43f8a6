#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/analysis/verification.h"

namespace seaprop {
namespace {

const double kSqrt2 = std::sqrt(2.0);

// Thesis Table 2 (open-water verification at J = 0.7, r = √2).
const RefinementTriple kThesisKt{.fine = 0.1708, .medium = 0.1743, .coarse = 0.18257, .refinement_ratio = kSqrt2};
const RefinementTriple kThesisKq{.fine = 0.0286, .medium = 0.0296, .coarse = 0.0318, .refinement_ratio = kSqrt2};

// Eq. 54 evaluated with the thesis's printed Eqs. 52–53, which normalise
// each GCI by the COARSER value of its pair (the 2^p they print for r^p
// cancels in the ratio). Since ε32/ε21 = r^p, this ratio reduces to S2/S3.
double printed_form_ratio(const RefinementTriple& s) {
  const double e21 = s.medium - s.fine, e32 = s.coarse - s.medium;
  const double r_to_p = e32 / e21;
  const double gci12 = 1.25 * std::abs(e21 / s.medium) / (r_to_p - 1.0);
  const double gci23 = 1.25 * std::abs(e32 / s.coarse) / (r_to_p - 1.0);
  return gci23 / (r_to_p * gci12);
}

TEST(GridConvergence, ThesisTable2KtReproducesReportedAsymptoticRatio) {
  auto v = grid_convergence(kThesisKt);
  ASSERT_TRUE(v.is_ok()) << v.status().message();
  EXPECT_EQ(v->type, ConvergenceType::kMonotonic);
  ASSERT_TRUE(v->richardson.has_value());
  const RichardsonEstimate& e = *v->richardson;
  // Thesis Section 5.2: "the computed values are 0.979 and 0.964".
  EXPECT_NEAR(e.asymptotic_ratio, 0.979, 0.005);
  // Algebraic identity of the standard form: GCI32/(r^p GCI21) = S1/S2.
  EXPECT_NEAR(e.asymptotic_ratio, 0.1708 / 0.1743, 1e-12);
  // Hand values from the formulas in docs/reference_formulas.md:
  // ε21 = 0.0035, ε32 = 0.00827, R = 0.42322, r^p = 0.00827/0.0035 = 2.362857.
  EXPECT_NEAR(v->convergence_ratio, 0.0035 / 0.00827, 1e-12);
  EXPECT_NEAR(e.r_to_p, 0.00827 / 0.0035, 1e-12);
  EXPECT_NEAR(e.observed_order, std::log(0.00827 / 0.0035) / std::log(kSqrt2), 1e-12);  // 2.4811
  EXPECT_NEAR(e.richardson_error, 0.0035 / (0.00827 / 0.0035 - 1.0), 1e-14);            // 0.0025681
  EXPECT_NEAR(e.gci21, 0.0187949, 1e-6);
  EXPECT_NEAR(e.gci32, 0.0435179, 1e-6);
  EXPECT_NEAR(e.correction_factor, 1.362857, 1e-6);  // (r^p − 1)/(2 − 1)
  // |1 − CG| = 0.363 ≥ 0.125: UG = (2·0.362857 + 1)·0.0025681.
  EXPECT_NEAR(e.grid_uncertainty, (2 * 0.3628571428571 + 1) * 0.0025681342, 1e-9);
}

TEST(GridConvergence, ThesisTable2KqReproducesReportedAsymptoticRatio) {
  auto v = grid_convergence(kThesisKq);
  ASSERT_TRUE(v.is_ok()) << v.status().message();
  EXPECT_EQ(v->type, ConvergenceType::kMonotonic);
  ASSERT_TRUE(v->richardson.has_value());
  const RichardsonEstimate& e = *v->richardson;
  EXPECT_NEAR(e.asymptotic_ratio, 0.964, 0.005);  // thesis: 0.964 (we get 0.9662 = 0.0286/0.0296)
  EXPECT_NEAR(e.observed_order, std::log(2.2) / std::log(kSqrt2), 1e-9);  // r^p = 0.0022/0.0010 = 2.2
  EXPECT_NEAR(e.gci21, 1.25 * (0.001 / 0.0286) / 1.2, 1e-12);
  EXPECT_NEAR(e.gci32, 1.25 * (0.0022 / 0.0296) / 1.2, 1e-12);
  EXPECT_NEAR(e.extrapolated, 0.0286 - 0.001 / 1.2, 1e-12);
}

TEST(GridConvergence, ThesisPrintedCoarserNormalisationDoesNotReproduceReportedRatios) {
  // The thesis's Eqs. 52–53 as printed give S2/S3: 0.9547 for KT and 0.9308
  // for KQ, outside ±0.005 of the reported 0.979 and 0.964; only Roache's
  // finer-value normalisation (grid_convergence) reproduces them.
  const double kt = printed_form_ratio(kThesisKt), kq = printed_form_ratio(kThesisKq);
  std::printf(
      "printed Eqs. 52-53 (coarser normalisation): KT ratio %.4f (reported 0.979), KQ ratio %.4f "
      "(reported 0.964)\n",
      kt, kq);
  EXPECT_NEAR(kt, 0.1743 / 0.18257, 1e-12);
  EXPECT_NEAR(kq, 0.0296 / 0.0318, 1e-12);
  EXPECT_GT(std::abs(kt - 0.979), 0.02);
  EXPECT_GT(std::abs(kq - 0.964), 0.03);
}

TEST(GridConvergence, ThesisTable4PowerIsOscillatoryWithRangeUncertainty375kW) {
  // Thesis Table 4 delivered power, coarse/medium/fine = 40507.94/40257.80/40466.62 kW:
  // ε21 = −208.82, ε32 = 250.14, R = −0.8348; Eq. 56: U = ½·3·(40507.94 − 40257.80)
  // = 375.21 kW, the thesis's "375 kW".
  auto v = grid_convergence({.fine = 40466.62, .medium = 40257.80, .coarse = 40507.94, .refinement_ratio = 1.2});
  ASSERT_TRUE(v.is_ok());
  EXPECT_EQ(v->type, ConvergenceType::kOscillatory);
  EXPECT_NEAR(v->convergence_ratio, -208.82 / 250.14, 1e-9);
  EXPECT_NEAR(v->range_uncertainty, 375.21, 1e-6);
  EXPECT_FALSE(is_divergent(v->type));
}

TEST(GridConvergence, RangeUncertaintyByHand) {
  // Thesis Table 4 resistance 3011.58/2977.63/3012 kN: ½·3·(3012 − 2977.63) = 51.555 kN
  // (the thesis's "51.5", 1.7 %).
  EXPECT_NEAR(range_uncertainty({3011.58, 2977.63, 3012.0}), 51.555, 1e-9);
  EXPECT_NEAR(range_uncertainty({1.0, 4.0, 2.0}, 2.0), 3.0, 1e-15);
  EXPECT_EQ(range_uncertainty({}), 0.0);
}

TEST(GridConvergence, WideningDifferencesAreMonotonicDivergence) {
  // ε21 = 0.1, ε32 = 0.05: R = 2.
  auto v = grid_convergence({.fine = 1.0, .medium = 1.1, .coarse = 1.15, .refinement_ratio = 2.0});
  ASSERT_TRUE(v.is_ok());
  EXPECT_EQ(v->type, ConvergenceType::kMonotonicDivergence);
  EXPECT_TRUE(is_divergent(v->type));
  EXPECT_NEAR(v->convergence_ratio, 2.0, 1e-12);
  EXPECT_FALSE(v->richardson.has_value());
  EXPECT_NEAR(v->range_uncertainty, 0.225, 1e-12);
}

TEST(GridConvergence, GrowingAlternationIsOscillatoryDivergence) {
  // Thesis Table 4 resistance: ε21 = 2977.63 − 3012 = −34.37, ε32 = 33.95, R = −1.0124.
  auto v = grid_convergence({.fine = 3012.0, .medium = 2977.63, .coarse = 3011.58, .refinement_ratio = 1.2});
  ASSERT_TRUE(v.is_ok());
  EXPECT_EQ(v->type, ConvergenceType::kOscillatoryDivergence);
  EXPECT_NEAR(v->convergence_ratio, -34.37 / 33.95, 1e-9);
}

TEST(GridConvergence, OscillatoryTripleIsClassifiedOscillatory) {
  auto v = grid_convergence({.fine = 1.0, .medium = 0.9, .coarse = 1.2, .refinement_ratio = 2.0});
  ASSERT_TRUE(v.is_ok());
  EXPECT_EQ(v->type, ConvergenceType::kOscillatory);
  EXPECT_NEAR(v->convergence_ratio, -1.0 / 3.0, 1e-12);
  ASSERT_TRUE(v->richardson.has_value());
  EXPECT_NEAR(v->richardson->observed_order, std::log(3.0) / std::log(2.0), 1e-12);
  EXPECT_NEAR(v->range_uncertainty, 0.45, 1e-12);
}

TEST(GridConvergence, DegenerateTriplesAreNamed) {
  auto all = grid_convergence({.fine = 2.0, .medium = 2.0, .coarse = 2.0, .refinement_ratio = 2.0});
  ASSERT_TRUE(all.is_ok());
  EXPECT_EQ(all->type, ConvergenceType::kAllIdentical);
  EXPECT_EQ(all->range_uncertainty, 0.0);
  auto fine_pair = grid_convergence({.fine = 2.0, .medium = 2.0, .coarse = 2.5, .refinement_ratio = 2.0});
  ASSERT_TRUE(fine_pair.is_ok());
  EXPECT_EQ(fine_pair->type, ConvergenceType::kFinePairIdentical);
  EXPECT_EQ(fine_pair->convergence_ratio, 0.0);
  auto equal_steps = grid_convergence({.fine = 1.0, .medium = 1.1, .coarse = 1.2, .refinement_ratio = 2.0});
  ASSERT_TRUE(equal_steps.is_ok());
  EXPECT_EQ(equal_steps->type, ConvergenceType::kMonotonicDivergence);  // R = 1: p = 0
  auto coarse_pair = grid_convergence({.fine = 1.0, .medium = 1.1, .coarse = 1.1, .refinement_ratio = 2.0});
  ASSERT_TRUE(coarse_pair.is_ok());
  EXPECT_EQ(coarse_pair->type, ConvergenceType::kMonotonicDivergence);  // ε32 = 0: R = +inf
  EXPECT_TRUE(std::isinf(coarse_pair->convergence_ratio));
}

TEST(GridConvergence, DescriptionStatesTypeAndRatio) {
  auto v = grid_convergence(kThesisKt);
  ASSERT_TRUE(v.is_ok());
  std::printf("KT: %s\n", v->description.c_str());
  std::printf("KQ: %s\n", grid_convergence(kThesisKq)->description.c_str());
  EXPECT_NE(v->description.find("monotonic convergence"), std::string::npos);
  EXPECT_NE(v->description.find("0.9799"), std::string::npos);
}

TEST(GridConvergence, RejectsRefinementRatioNotAboveOne) {
  auto v = grid_convergence({.fine = 1.0, .medium = 1.1, .coarse = 1.15, .refinement_ratio = 1.0});
  ASSERT_FALSE(v.is_ok());
  EXPECT_EQ(v.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(v.status().message().find("refinement_ratio"), std::string::npos);
  auto nan = grid_convergence({.fine = NAN, .medium = 1.1, .coarse = 1.15, .refinement_ratio = 2.0});
  ASSERT_FALSE(nan.is_ok());
  EXPECT_NE(nan.status().message().find("fine"), std::string::npos);
}

}  // namespace
}  // namespace seaprop
