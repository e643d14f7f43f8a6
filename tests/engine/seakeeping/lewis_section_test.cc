// Lewis sections (docs/reference_formulas.md "Lewis forms") and Ursell–Tasai heave
// coefficients against the independent close-fit panel method.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/common/constants.h"
#include "engine/seakeeping/frank_close_fit.h"
#include "engine/seakeeping/lewis_section.h"

namespace seaprop {
namespace {

TEST(LewisForm, SemicircleHasZeroCoefficientsAndUnitScale) {
  const auto l = LewisForm::create(2.0, 1.0, kPi / 2.0);  // H0 = 1, σ = π/4
  ASSERT_TRUE(l.is_ok());
  EXPECT_NEAR(l->a1(), 0.0, 1e-12);
  EXPECT_NEAR(l->a3(), 0.0, 1e-12);
  EXPECT_NEAR(l->scale_m(), 1.0, 1e-12);
  EXPECT_FALSE(l->sigma_clamped());
}

TEST(LewisForm, ReproducesBeamDraughtAndArea) {
  for (const auto& [b, t, sigma] :
       {std::tuple{20.0, 8.0, 0.92}, std::tuple{10.0, 6.0, 0.7}, std::tuple{4.0, 5.0, 0.6}}) {
    const auto l = LewisForm::create(b, t, sigma * b * t);
    ASSERT_TRUE(l.is_ok());
    ASSERT_FALSE(l->sigma_clamped());
    const SectionContour c = l->contour(2000);
    EXPECT_NEAR(c.beam_m(), b, 1e-9 * b);
    EXPECT_NEAR(c.draught_m(), t, 1e-6 * t);
    EXPECT_NEAR(c.area_m2() / (sigma * b * t), 1.0, 1e-5);
  }
}

TEST(LewisForm, ClampsInadmissibleAreaCoefficientAndReportsIt) {
  // H0 = 1: admissible 3π/32 ≤ σ ≤ 3π/8 (docs/reference_formulas.md); σ = 0.2 is
  // below the lower bound (a Lewis curve would loop).
  const auto l = LewisForm::create(2.0, 1.0, 0.2 * 2.0);
  ASSERT_TRUE(l.is_ok());
  EXPECT_TRUE(l->sigma_clamped());
  EXPECT_NEAR(l->sigma_used(), 3.0 * kPi / 32.0, 1e-12);
  EXPECT_NEAR(l->sigma_requested(), 0.2, 1e-12);
  EXPECT_FALSE(LewisForm::create(-1.0, 1.0, 1.0).is_ok());
  EXPECT_FALSE(LewisForm::create(1.0, 0.0, 1.0).is_ok());
}

TEST(UrsellTasai, AgreesWithCloseFitForSemicircleAndLewisSections) {
  FrankCloseFitOptions fo;
  UrsellTasaiOptions uo;
  for (const auto& [b, t, sigma] :
       {std::tuple{2.0, 1.0, kPi / 4.0}, std::tuple{20.0, 8.0, 0.92}, std::tuple{10.0, 6.0, 0.7}}) {
    const auto l = LewisForm::create(b, t, sigma * b * t);
    const auto fit = FrankCloseFit::create(l->contour(60), fo);
    ASSERT_TRUE(fit.is_ok());
    for (double nu_half_beam : {0.1, 0.4, 0.8, 1.2}) {
      const double omega = std::sqrt(nu_half_beam * 2.0 / b * fo.gravity_mps2);
      const auto cf = fit->heave(omega);
      const auto ut = ursell_tasai_heave(*l, omega, uo);
      ASSERT_TRUE(ut.is_ok());
      if (cf->irregular_frequency_suspected) continue;
      EXPECT_NEAR(ut->added_mass_kgpm / cf->added_mass_kgpm, 1.0, 0.03) << b << " " << nu_half_beam;
      EXPECT_NEAR(ut->damping_kgpms / cf->damping_kgpms, 1.0, 0.03) << b << " " << nu_half_beam;
      // Energy identity of the multipole solution.
      EXPECT_NEAR(ut->damping_from_far_field_kgpms / ut->damping_kgpms, 1.0, 0.01);
    }
  }
}

}  // namespace
}  // namespace seaprop
