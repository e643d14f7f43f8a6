// case_hydrostatics() (seakeeping/frequency_domain_analysis.h), the check
// mode of docs/engine.md §3: the DTC example's displacement against the thesis's
// Table 9 mass, and the equilibrium draughts against first-order
// hydrostatics (sinkage Δm/(ρ Awp), trim angle M/(ρ g ∇ GM_L)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/seakeeping/frequency_domain_analysis.h"
#include "tests/support/test_cases.h"

namespace seaprop {
namespace {

using testing::load_example;

constexpr double kDtcTable9MassKg = 672.6;  // thesis Table 9 (docs/validation/cases.md B), the example's hull.mass_kg
constexpr double kDtcLcgM = 2.721;          // Table 9, the example's hull.lcg_m
constexpr double kDtcLppM = 5.577;

ShipResponseContext example_context() {
  ShipResponseContext context;
  context.case_directory = std::string(SEAPROP_SOURCE_DIR) + "/examples";
  return context;
}

CaseHydrostatics dtc_at_rest(const std::vector<std::string>& overrides, bool solve_equilibrium) {
  Result<CaseHydrostatics> r =
      case_hydrostatics(load_example("dtc_waves_case1.yaml", overrides), example_context(), solve_equilibrium);
  EXPECT_TRUE(r.is_ok()) << r.status().message();
  return r.is_ok() ? *r : CaseHydrostatics{};
}

bool has_note(const std::vector<std::string>& notes, const std::string& start) {
  return std::any_of(notes.begin(), notes.end(), [&](const std::string& n) { return n.rfind(start, 0) == 0; });
}

TEST(CaseHydrostatics, DtcExampleDisplacesTable9MassAtItsDraughts) {
  const CaseHydrostatics r = dtc_at_rest({}, false);
  std::printf("DTC at T = 0.228 m: displacement %.3f kg (Table 9: %.1f kg), LCB %.4f m (LCG %.3f m), lever %+.5f m\n",
              r.hydrostatics.displacement_kg, kDtcTable9MassKg, r.hydrostatics.centre_of_buoyancy_m.x(), kDtcLcgM,
              r.check.lever_m);
  EXPECT_NEAR(r.hydrostatics.displacement_kg / kDtcTable9MassKg, 1.0, 0.01);
  EXPECT_DOUBLE_EQ(r.mass_kg, kDtcTable9MassKg);
  EXPECT_DOUBLE_EQ(r.check.mass_kg, kDtcTable9MassKg);
  EXPECT_DOUBLE_EQ(r.check.lcg_m, kDtcLcgM);
  EXPECT_LT(std::abs(r.check.imbalance_fraction), 0.01);
  EXPECT_LT(std::abs(r.check.lever_m), 0.005 * kDtcLppM);
  EXPECT_FALSE(r.equilibrium.has_value());
  EXPECT_TRUE(has_note(r.notes, "geometry: STL")) << "the geometry note of the frequency-domain build";

  // The same hull, mass and CG as the frequency-domain build.
  auto analysis = FrequencyDomainAnalysis::build(load_example("dtc_waves_case1.yaml"), example_context());
  ASSERT_TRUE(analysis.is_ok()) << analysis.status().message();
  EXPECT_EQ((*analysis)->hydrostatics().volume_m3, r.hydrostatics.volume_m3);
  EXPECT_EQ((*analysis)->hydrostatics().c55_nm, r.hydrostatics.c55_nm);
  for (const std::string& n : (*analysis)->notes())
    EXPECT_EQ(n.find(" vs mass "), std::string::npos) << "a balanced case gets no imbalance note: " << n;
}

// ΔT ≈ Δm/(ρ Awp) to first order (wall-sided over the sinkage); the DTC's
// flare above the waterline makes the exact sinkage slightly smaller.
TEST(CaseHydrostatics, HeavierCaseSinksByTheAddedMassOverRhoAwp) {
  const double mass = 1.05 * kDtcTable9MassKg;
  const CaseHydrostatics r = dtc_at_rest({"hull.mass_kg=" + std::to_string(mass)}, true);
  ASSERT_TRUE(r.equilibrium.has_value());
  const CaseEquilibrium& e = *r.equilibrium;
  const double first_order = (mass - r.hydrostatics.displacement_kg) / (r.density_kgpm3 * r.hydrostatics.waterplane_area_m2);
  std::printf("mass +5 %%: TA %.5f m, TF %.5f m, sinkage %.5f m (first order %.5f m), lever %.2e m\n",
              e.draughts.aft_m, e.draughts.fore_m, e.sinkage_m, first_order, e.check.lever_m);
  EXPECT_GT(e.draughts.aft_m, r.draughts.aft_m);
  EXPECT_GT(e.draughts.fore_m, r.draughts.fore_m);
  EXPECT_NEAR(e.hydrostatics.displacement_kg / mass, 1.0, 1e-6);
  EXPECT_LT(std::abs(e.check.lever_m), 1e-6 * kDtcLppM);
  EXPECT_NEAR(e.sinkage_m / first_order, 1.0, 0.05);

  // The frequency-domain build of the same case says that it does not float.
  auto analysis = FrequencyDomainAnalysis::build(load_example("dtc_waves_case1.yaml", {"hull.mass_kg=" + std::to_string(mass)}),
                                                 example_context());
  ASSERT_TRUE(analysis.is_ok()) << analysis.status().message();
  EXPECT_TRUE(has_note((*analysis)->notes(), "hydrostatics: displacement 672.35 kg vs mass 706.23 kg (-4.80 %)"));
}

// θ ≈ M/(ρ g ∇ GM_L) with M the trimming moment at the case's draughts
// (small-angle hydrostatics, e.g. Rawson & Tupper, Basic Ship Theory §4).
TEST(CaseHydrostatics, LcgAftTrimsByTheSternByMomentOverRhoGVolumeGml) {
  const double lcg = kDtcLcgM - 0.01 * kDtcLppM;
  const CaseHydrostatics r = dtc_at_rest({"hull.lcg_m=" + std::to_string(lcg)}, true);
  ASSERT_TRUE(r.equilibrium.has_value());
  const CaseEquilibrium& e = *r.equilibrium;
  const Hydrostatics& h = r.hydrostatics;
  const double first_order =
      r.check.trimming_moment_nm / (r.density_kgpm3 * r.gravity_mps2 * h.volume_m3 * h.gm_longitudinal_m);
  std::printf("LCG 1 %% Lpp aft: TA %.5f m, TF %.5f m, trim %.4e rad (first order %.4e rad), imbalance %.1e\n",
              e.draughts.aft_m, e.draughts.fore_m, e.trim_change_rad, first_order, e.check.imbalance_fraction);
  EXPECT_GT(e.draughts.aft_m, e.draughts.fore_m);
  EXPECT_LT(e.trim_change_rad, 0.0);  // + bow down
  EXPECT_NEAR(e.trim_change_rad / first_order, 1.0, 0.10);
  EXPECT_NEAR(e.trim_change_m, (e.draughts.fore_m - e.draughts.aft_m), 1e-12);  // the case is on even keel
  EXPECT_NEAR(e.hydrostatics.displacement_kg / kDtcTable9MassKg, 1.0, 1e-6);
  EXPECT_LT(std::abs(e.check.lever_m), 1e-6 * kDtcLppM);
}

// The parametric hull's mesh ends at its deck z = T: it may rise, not sink.
TEST(CaseHydrostatics, ParametricHullCannotSinkAboveItsDeck) {
  const v1::CaseSpec trial = load_example("teu14000_sea_trial.yaml", {"hull.displacement_volume_m3=101795"});
  Result<CaseHydrostatics> heavier = case_hydrostatics(trial, example_context(), true);
  ASSERT_FALSE(heavier.is_ok());
  EXPECT_EQ(heavier.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(heavier.status().message().find("parametric hull ends at its deck"), std::string::npos)
      << heavier.status().message();

  Result<CaseHydrostatics> lighter =
      case_hydrostatics(load_example("teu14000_sea_trial.yaml", {"hull.displacement_volume_m3=92000"}),
                        example_context(), true);
  ASSERT_TRUE(lighter.is_ok()) << lighter.status().message();
  EXPECT_TRUE(has_note(lighter->notes, "geometry: parametric hull"));
  EXPECT_LT(lighter->equilibrium->sinkage_m, 0.0);
  EXPECT_NEAR(lighter->equilibrium->hydrostatics.volume_m3 / 92000, 1.0, 1e-6);
}

}  // namespace
}  // namespace seaprop
