// Holtrop & Mennen resistance and Holtrop's propulsion factors
// (engine/resistance/holtrop_mennen.h, holtrop_propulsion.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/common/constants.h"
#include "engine/resistance/holtrop_mennen.h"
#include "engine/resistance/holtrop_propulsion.h"

namespace seaprop {
namespace {

// The worked example of Holtrop & Mennen (1982), "An approximate power
// prediction method", ISP 29(335), as restated in docs/reference_formulas.md.
HoltropParticulars paper_1982_example() {
  HoltropParticulars p;
  p.length_waterline_m = 205.0;
  p.length_pp_m = 200.0;
  p.breadth_m = 32.0;
  p.draught_aft_m = 10.0;
  p.draught_fore_m = 10.0;
  p.displacement_volume_m3 = 37500.0;
  p.lcb_percent_l = -0.75;
  p.prismatic_coefficient = 0.5833;
  p.midship_coefficient = 0.98;
  p.waterplane_coefficient = 0.75;
  p.bulb_area_m2 = 20.0;
  p.bulb_centre_height_m = 4.0;
  p.transom_area_m2 = 16.0;
  p.appendage_area_m2 = 50.0;
  p.appendage_form_factor = 1.5;
  p.stern_coefficient = 10.0;
  p.propeller_diameter_m = 8.0;
  return p;
}

// Sea water as in the paper's example.
FluidProperties paper_water() {
  FluidProperties f;
  f.water_density_kgpm3 = 1025.0;
  f.kinematic_viscosity_m2ps = 1.1883e-6;
  f.gravity_mps2 = 9.81;
  return f;
}

const double kV25kn = 25.0 * kKnot_mps;

void print(const char* label, const HoltropBreakdown& b) {
  std::printf(
      "%s: Fn %.4f Re %.4e CF %.6f 1+k1 %.4f 1+k %.4f S %.1f m2 CA %.6f | RF %.1f RAPP %.2f RW %.1f RB %.3f "
      "RTR %.2f RA %.1f RT %.1f kN, PE %.0f kW\n",
      label, b.froude_number, b.reynolds_number, b.cf, b.form_factor_1k1, b.form_factor_1k, b.wetted_surface_m2, b.ca,
      b.rf_n / 1e3, b.rapp_n / 1e3, b.rw_n / 1e3, b.rb_n / 1e3, b.rtr_n / 1e3, b.ra_n / 1e3, b.rt_n / 1e3,
      b.effective_power_w / 1e3);
}

TEST(HoltropMennen, PaperExample1982GivesThePublishedTotalResistance) {
  Result<HoltropMennen> model =
      HoltropMennen::create(paper_1982_example(), paper_water(), HoltropOptions::paper_1982());
  ASSERT_TRUE(model.is_ok()) << model.status().message();
  Result<HoltropBreakdown> b = model->breakdown(kV25kn);
  ASSERT_TRUE(b.is_ok()) << b.status().message();
  print("1982 variant", *b);
  // Published: RT ≈ 1793 kN, PE ≈ 23 060 kW (Holtrop & Mennen 1982, example).
  EXPECT_NEAR(b->rt_n, 1793e3, 0.005 * 1793e3);
  EXPECT_NEAR(b->effective_power_w, 23060e3, 0.005 * 23060e3);
  EXPECT_NEAR(*model->towed_resistance_n(kV25kn), b->rt_n, 1e-9);
}

TEST(HoltropMennen, PaperExample1982IntermediateValuesMatchThePaper) {
  Result<HoltropBreakdown> b =
      holtrop_mennen_resistance(paper_1982_example(), paper_water(), kV25kn, HoltropOptions::paper_1982());
  ASSERT_TRUE(b.is_ok()) << b.status().message();
  // Values of the paper's example that we are confident of (as quoted in the
  // task brief and consistent with a hand evaluation of the formulas):
  // Fn 0.2868, 1+k1 = 1.156, S = 7381 m², CA = 0.00035, RAPP = 8.8 kN,
  // RW = 557 kN. RB (≈ 0.04 kN) and RTR are left unasserted: we cannot
  // confirm the published figures (our FnT = 5.43 > 5 gives RTR = 0).
  EXPECT_NEAR(b->froude_number, 0.2868, 5e-4);
  EXPECT_NEAR(b->form_factor_1k1, 1.156, 0.002);
  EXPECT_NEAR(b->wetted_surface_m2, 7381.0, 5.0);
  EXPECT_NEAR(b->ca, 0.00035, 0.000005);
  EXPECT_NEAR(b->rapp_n, 8.8e3, 0.1e3);
  EXPECT_NEAR(b->rw_n, 557e3, 0.01 * 557e3);
  EXPECT_LT(b->rb_n, 0.5e3);  // a bulb this deep adds almost nothing
  // Tighter: an independent hand evaluation of the formulas (separate
  // script) gives 1+k1 = 1.156439, RW = 556.788 kN, RB = 49.2 N, RT = 1791.92 kN.
  EXPECT_NEAR(b->form_factor_1k1, 1.156439, 1e-6);
  EXPECT_NEAR(b->rw_n, 556788.0, 5.0);
  EXPECT_NEAR(b->rb_n, 49.2, 0.1);
  EXPECT_NEAR(b->rt_n, 1791922.0, 20.0);
}

TEST(HoltropMennen, Variant1984GivesADifferentButPlausibleResistance) {
  Result<HoltropBreakdown> b84 =
      holtrop_mennen_resistance(paper_1982_example(), paper_water(), kV25kn, HoltropOptions::paper_1984());
  Result<HoltropBreakdown> b82 =
      holtrop_mennen_resistance(paper_1982_example(), paper_water(), kV25kn, HoltropOptions::paper_1982());
  ASSERT_TRUE(b84.is_ok() && b82.is_ok());
  print("1984 variant", *b84);
  EXPECT_GT(std::abs(b84->rt_n - b82->rt_n), 0.005 * b82->rt_n);
  EXPECT_NEAR(b84->rt_n, 1793e3, 0.10 * 1793e3);
  // The 1984 form factor for this hull is higher than the 1982 one (hand: 1.1851).
  EXPECT_NEAR(b84->form_factor_1k1, 1.1851, 0.001);
}

TEST(HoltropMennen, WaveResistanceIsContinuousAcrossTheFroudeBlend) {
  const HoltropParticulars p = paper_1982_example();
  const double g = 9.81, l = p.length_waterline_m;
  for (double fn : {0.40, 0.55}) {
    Result<HoltropBreakdown> lo = holtrop_mennen_resistance(p, paper_water(), (fn - 1e-7) * std::sqrt(g * l), {});
    Result<HoltropBreakdown> hi = holtrop_mennen_resistance(p, paper_water(), (fn + 1e-7) * std::sqrt(g * l), {});
    ASSERT_TRUE(lo.is_ok() && hi.is_ok());
    EXPECT_NEAR(lo->rw_n, hi->rw_n, 1e-4 * hi->rw_n) << "Fn = " << fn;
  }
}

TEST(HoltropMennen, ResistanceRisesWithSpeed) {
  Result<HoltropMennen> model = HoltropMennen::create(paper_1982_example(), paper_water());
  ASSERT_TRUE(model.is_ok());
  double previous = 0;
  for (double kn = 5; kn <= 40; kn += 0.5) {
    Result<double> r = model->towed_resistance_n(kn * kKnot_mps);
    ASSERT_TRUE(r.is_ok()) << r.status().message();
    EXPECT_GT(*r, previous) << kn << " kn";
    previous = *r;
  }
}

TEST(HoltropMennen, GivenWettedSurfaceReplacesTheEstimate) {
  HoltropParticulars p = paper_1982_example();
  p.wetted_surface_m2 = 7000.0;
  Result<HoltropBreakdown> b = holtrop_mennen_resistance(p, paper_water(), kV25kn, {});
  ASSERT_TRUE(b.is_ok());
  EXPECT_DOUBLE_EQ(b->wetted_surface_m2, 7000.0);
}

TEST(HoltropMennen, InvalidParticularsNameTheParameter) {
  HoltropParticulars p = paper_1982_example();
  p.breadth_m = -32.0;
  EXPECT_NE(HoltropMennen::create(p, paper_water()).status().message().find("breadth_m"), std::string::npos);

  p = paper_1982_example();
  p.prismatic_coefficient.reset();
  p.block_coefficient = 0.97;
  const std::string m = HoltropMennen::create(p, paper_water()).status().message();
  EXPECT_NE(m.find("block_coefficient = 0.97"), std::string::npos) << m;

  p = paper_1982_example();
  p.prismatic_coefficient.reset();
  EXPECT_NE(HoltropMennen::create(p, paper_water()).status().message().find("give one"), std::string::npos);

  p = paper_1982_example();
  p.stern_coefficient = 30;
  EXPECT_NE(HoltropMennen::create(p, paper_water()).status().message().find("stern_coefficient"), std::string::npos);

  EXPECT_FALSE(HoltropMennen::create(paper_1982_example(), paper_water())->towed_resistance_n(0.0).is_ok());
}

// Hulls chosen to reach the other regression branches, checked against an
// independent hand evaluation (separate script) of docs/reference_formulas.md with
// the 1984 options; ρ 1025, ν 1.1883e-6, g 9.81.
HoltropParticulars branch_hull(double l, double b, double t, double cb, double cm, double cwp, double lcb,
                               double transom_m2, double d) {
  HoltropParticulars p;
  p.length_waterline_m = p.length_pp_m = l;
  p.breadth_m = b;
  p.draught_aft_m = p.draught_fore_m = t;
  p.displacement_volume_m3 = cb * l * b * t;
  p.lcb_percent_l = lcb;
  p.block_coefficient = cb;
  p.midship_coefficient = cm;
  p.waterplane_coefficient = cwp;
  p.transom_area_m2 = transom_m2;
  p.appendage_area_m2 = 0.0;
  p.propeller_diameter_m = d;
  return p;
}

TEST(HoltropMennen, FullHullBranchesMatchHandEvaluation) {
  // Tanker-like: CP = 0.824 (c16 for CP >= 0.8, c19 for CP >= 0.7), B/TA = 7.25
  // (c8's second branch), c8 = 107 (c9 = 32 - 16/(c8 - 24)), a deliberately
  // small propeller so TA/D = 2.29 (c11's cubic branch). Fn 0.15.
  const HoltropParticulars p = branch_hull(320, 58, 8, 0.82, 0.995, 0.90, 3.0, 0.0, 3.5);
  const double v = 0.15 * std::sqrt(9.81 * 320);
  Result<HoltropBreakdown> b = holtrop_mennen_resistance(p, paper_water(), v, {});
  Result<HoltropPropulsionFactors> f = holtrop_single_screw_factors(p, paper_water(), v, {});
  ASSERT_TRUE(b.is_ok() && f.is_ok()) << b.status().message() << f.status().message();
  EXPECT_NEAR(b->form_factor_1k1, 1.305577, 1e-5);
  EXPECT_NEAR(b->rw_n, 307937.7, 1.0);
  EXPECT_NEAR(b->rt_n, 1867990.3, 5.0);
  EXPECT_NEAR(f->c8, 107.15458, 1e-3);
  EXPECT_NEAR(f->c9, 31.807587, 1e-5);
  EXPECT_NEAR(f->c11, 2.328471, 1e-5);
  EXPECT_NEAR(f->c19, 0.118505, 1e-6);
  EXPECT_NEAR(f->wake_fraction, 0.603354, 1e-5);
  EXPECT_NEAR(f->thrust_deduction, 0.251946, 1e-5);
}

TEST(HoltropMennen, SlenderFastHullBranchesMatchHandEvaluation) {
  // B/L = 0.08 (c7 = 0.229577 (B/L)^0.33333), L³/∇ = 1042 (c15's middle
  // branch), L/B = 12.5 (λ's second branch), a transom; Fn 0.6 is on the
  // high-speed c17/m3 branch and Fn 0.475 on the 0.40-0.55 blend.
  const HoltropParticulars p = branch_hull(150, 12, 4, 0.45, 0.80, 0.70, -2.0, 8.0, 3.0);
  Result<HoltropBreakdown> fast = holtrop_mennen_resistance(p, paper_water(), 0.6 * std::sqrt(9.81 * 150), {});
  Result<HoltropBreakdown> mid = holtrop_mennen_resistance(p, paper_water(), 0.475 * std::sqrt(9.81 * 150), {});
  ASSERT_TRUE(fast.is_ok() && mid.is_ok()) << fast.status().message();
  EXPECT_NEAR(fast->rw_n, 420850.1, 1.0);
  EXPECT_NEAR(fast->rt_n, 1342401.7, 5.0);
  EXPECT_NEAR(mid->rw_n, 319524.5, 1.0);
  EXPECT_NEAR(mid->rt_n, 909401.2, 5.0);
}

TEST(HoltropPropulsion, PaperExampleFactorsAreInThePublishedRanges) {
  HoltropParticulars p = paper_1982_example();
  p.expanded_area_ratio = 0.75;
  Result<HoltropPropulsionFactors> f =
      holtrop_single_screw_factors(p, paper_water(), kV25kn, HoltropOptions::paper_1982());
  ASSERT_TRUE(f.is_ok()) << f.status().message();
  std::printf("Holtrop factors: w %.4f t %.4f etaR %.4f (CV %.6f CP1 %.4f c8 %.3f c19 %.4f)\n", f->wake_fraction,
              f->thrust_deduction, *f->relative_rotative_efficiency, f->cv, f->cp1, f->c8, f->c19);
  // The 1982 paper quotes w ≈ 0.2584, t ≈ 0.1747, ηR ≈ 0.9931 for this ship
  // with its 1982 w and t formulas. Ours are the 1984 w and t, so only a
  // range around them is asserted.
  EXPECT_GT(f->wake_fraction, 0.20);
  EXPECT_LT(f->wake_fraction, 0.32);
  EXPECT_GT(f->thrust_deduction, 0.15);
  EXPECT_LT(f->thrust_deduction, 0.24);
  EXPECT_NEAR(*f->relative_rotative_efficiency, 0.9931, 0.01);
}

TEST(HoltropPropulsion, FactorsMatchAHandEvaluationOfTheFormulas) {
  HoltropParticulars p = paper_1982_example();
  p.expanded_area_ratio = 0.75;
  Result<HoltropPropulsionFactors> f =
      holtrop_single_screw_factors(p, paper_water(), kV25kn, HoltropOptions::paper_1982());
  ASSERT_TRUE(f.is_ok());
  // Independent hand evaluation (separate script) of docs/reference_formulas.md:
  // 1+k1 = 1.156439 (T/L = 0.0488: the middle c12 branch), 1+k = 1.158751,
  // CV = 1.962911e-3, CP1 = 0.54766, c8 = 14.40272, c19 = 0.042004,
  // w = 0.274105, t = 0.198376,
  // ηR = 0.9922 − 0.05908·0.75 + 0.07424·(0.5833 + 0.016875) = 0.992447.
  EXPECT_NEAR(f->cv, 1.962911e-3, 1e-9);
  EXPECT_NEAR(f->cp1, 0.54766, 1e-9);
  EXPECT_NEAR(f->c8, 14.40272, 1e-4);
  EXPECT_NEAR(f->c19, 0.042004, 1e-6);
  EXPECT_NEAR(f->wake_fraction, 0.274105, 1e-5);
  EXPECT_NEAR(f->thrust_deduction, 0.198376, 1e-5);
  EXPECT_NEAR(*f->relative_rotative_efficiency, 0.992447, 1e-6);
}

TEST(HoltropPropulsion, NeedsThePropellerDiameterAndLeavesEtaREmptyWithoutAreaRatio) {
  HoltropParticulars p = paper_1982_example();
  Result<HoltropPropulsionFactors> f = holtrop_single_screw_factors(p, paper_water(), kV25kn, {});
  ASSERT_TRUE(f.is_ok());
  EXPECT_FALSE(f->relative_rotative_efficiency.has_value());
  p.propeller_diameter_m.reset();
  Result<HoltropPropulsionFactors> none = holtrop_single_screw_factors(p, paper_water(), kV25kn, {});
  ASSERT_FALSE(none.is_ok());
  EXPECT_NE(none.status().message().find("propeller_diameter_m"), std::string::npos);
}

}  // namespace
}  // namespace seaprop
