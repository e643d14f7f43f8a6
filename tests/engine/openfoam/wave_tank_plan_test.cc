// The openfoam backend's WAVE_TANK plan (engine/openfoam/wave_tank_plan.h):
// the case's wave in the tank's depth, the mesh rules and their systematic
// refinement, the gauges and analysis windows, and what the tank refuses.
// No OpenFOAM needed.
#include "engine/openfoam/wave_tank_plan.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/common/constants.h"
#include "tests/support/test_cases.h"

namespace seaprop {
namespace {

Result<OpenFoamCasePlan> try_plan(const std::vector<std::string>& overrides, MeshPreset mesh = MeshPreset::kCoarse) {
  auto model = build_case_model(testing::load_example("wave_tank.yaml", overrides));
  EXPECT_TRUE(model.is_ok()) << model.status().message();
  if (!model.is_ok()) return model.status();
  return plan_openfoam_case(**model, {mesh, 2, "/plugin.so"});
}

OpenFoamCasePlan plan_of(const std::vector<std::string>& overrides = {}, MeshPreset mesh = MeshPreset::kCoarse) {
  auto plan = try_plan(overrides, mesh);
  EXPECT_TRUE(plan.is_ok()) << plan.status().message();
  return plan.is_ok() ? *plan : OpenFoamCasePlan{};
}

TEST(WaveTankPlan, KeepsTheGivenWavelengthInTheTanksDepth) {
  const OpenFoamCasePlan plan = plan_of();
  ASSERT_EQ(plan.domain, OpenFoamDomainKind::kWaveTank);
  const WaveTankPlan& t = plan.wave_tank;
  EXPECT_EQ(t.wave_model, "StokesII");
  EXPECT_DOUBLE_EQ(t.wave_height_m, 0.119);
  EXPECT_DOUBLE_EQ(t.wavelength_m, 2.515);
  EXPECT_NEAR(t.depth_m, 0.8 * 2.515, 1e-12);  // the default rule
  // The period satisfies the finite-depth dispersion relation in the tank.
  const double k = kTwoPi / 2.515, omega = kTwoPi / t.wave_period_s;
  EXPECT_NEAR(omega * omega, 9.81 * k * std::tanh(k * t.depth_m), 1e-9);
  // Deep water at k h = 5.03: c_g = ω/(2k) to 1e-4.
  EXPECT_NEAR(t.group_velocity_mps / (0.5 * omega / k), 1.0, 1e-3);
  EXPECT_NEAR(t.ramp_time_s, 2.0 * t.wave_period_s, 1e-12);  // numerics.wave_ramp_periods 2
}

TEST(WaveTankPlan, AGivenPeriodIsKeptAndTheDepthCanBeSet) {
  const OpenFoamCasePlan plan = plan_of({"environment.regular.period_s=1.2", "openfoam.tank_depth_m=0.5",
                                         "openfoam.wave_theory=STOKES_I"});
  const WaveTankPlan& t = plan.wave_tank;
  EXPECT_DOUBLE_EQ(t.wave_period_s, 1.2);
  EXPECT_DOUBLE_EQ(t.depth_m, 0.5);
  EXPECT_EQ(t.wave_model, "StokesI");
  const double k = kTwoPi / t.wavelength_m, omega = kTwoPi / 1.2;
  EXPECT_NEAR(omega * omega, 9.81 * k * std::tanh(k * 0.5), 1e-9);
  EXPECT_LT(t.wavelength_m, 9.81 * 1.2 * 1.2 / kTwoPi);  // shorter than in deep water
}

TEST(WaveTankPlan, MeshRulesAndTheirRefinement) {
  const OpenFoamCasePlan coarse = plan_of();
  const WaveTankPlan& t = coarse.wave_tank;
  EXPECT_NEAR(t.length_m, 4 * 2.515, 1e-12);
  EXPECT_EQ(t.x_cells, 336);  // λ/84
  ASSERT_EQ(t.z_segments.size(), 4u);
  EXPECT_EQ(t.z_segments[1].cells, 16);  // H/16 over depth − H .. depth, and again above
  EXPECT_EQ(t.z_segments[2].cells, 16);
  double height = 0;
  long long z_cells = 0;
  for (const auto& s : t.z_segments) height += s.length_m, z_cells += s.cells;
  EXPECT_NEAR(height, t.depth_m + 3.4 * 0.119, 1e-12);
  EXPECT_EQ(coarse.cell_count(), 336 * z_cells);
  // Below the band the cells grow from H/16 by at most 15 % per cell.
  const GradedSegment& below = t.z_segments[0];
  EXPECT_LE(std::pow(1.0 / below.expansion, 1.0 / (below.cells - 1)), 1.15 + 1e-9);

  const OpenFoamCasePlan medium = plan_of({}, MeshPreset::kMedium);
  EXPECT_EQ(medium.wave_tank.x_cells, 504);
  EXPECT_EQ(medium.wave_tank.z_segments[1].cells, 24);
  EXPECT_DOUBLE_EQ(medium.wave_tank.z_segments[0].expansion, below.expansion);
}

TEST(WaveTankPlan, GaugesAndWindows) {
  const OpenFoamCasePlan plan = plan_of();
  const WaveTankPlan& t = plan.wave_tank;
  ASSERT_EQ(t.gauge_x_m.size(), 31u);
  // Every λ/8, each moved to the centre of the column of cells holding it.
  const double dx = t.length_m / t.x_cells;
  for (std::size_t i = 0; i < t.gauge_x_m.size(); ++i) {
    EXPECT_NEAR(t.gauge_x_m[i], 2.515 * (i + 1) / 8, 0.5 * dx + 1e-12) << i;
    const double columns = t.gauge_x_m[i] / dx - 0.5;
    EXPECT_NEAR(columns, std::round(columns), 1e-9) << i;
  }
  EXPECT_NEAR(t.gauge_x_m[t.mid_gauge], 2 * 2.515, 0.5 * dx + 1e-12);
  EXPECT_NEAR(t.gauge_x_m[t.reflection_first_gauge], 1.5 * 2.515, 0.5 * dx + 1e-12);
  EXPECT_NEAR(t.gauge_x_m[t.reflection_last_gauge], 2.5 * 2.515, 0.5 * dx + 1e-12);
  EXPECT_LT(t.gauge_x_m[t.reflection_last_gauge], t.sponge_start_m + dx);  // where the damping starts from 0
  const double cg = t.group_velocity_mps, mid = t.gauge_x_m[t.mid_gauge];
  EXPECT_NEAR(t.incident_window_start_s, t.ramp_time_s + mid / cg + t.wave_period_s, 1e-12);
  EXPECT_NEAR(t.incident_window_end_s, (8 * 2.515 - mid) / cg, 1e-12);
  EXPECT_NEAR(t.reflection_window_start_s,
              t.ramp_time_s + (8 * 2.515 - t.gauge_x_m[t.reflection_first_gauge]) / cg + t.wave_period_s, 1e-12);
  // The example runs long enough for 4 incident and 2 reflected periods.
  EXPECT_GE((t.incident_window_end_s - t.incident_window_start_s) / t.wave_period_s, 4.0);
  EXPECT_GE((plan.end_time_s - t.reflection_window_start_s) / t.wave_period_s, 2.0);
  EXPECT_NEAR(t.max_time_step_s, 0.005, 1e-15);  // T/250 rounded down to 2 digits
  EXPECT_DOUBLE_EQ(plan.max_courant, 0.5);
}

TEST(WaveTankPlan, RefusesWhatTheTankCannotHonour) {
  auto calm = try_plan({"environment.calm={}"});
  ASSERT_FALSE(calm.is_ok());
  EXPECT_NE(calm.status().message().find("environment: not supported by the openfoam backend (WAVE_TANK needs "
                                         "environment.regular"),
            std::string::npos)
      << calm.status().message();
  auto several = try_plan({"numerics.time_step_s=0.001", "openfoam.load_ramp_s=0.1", "numerics.output_rate_hz=50"});
  ASSERT_FALSE(several.is_ok());
  for (const char* field : {"numerics.time_step_s: not supported", "openfoam.load_ramp_s: not supported",
                            "numerics.output_rate_hz: not supported"})
    EXPECT_NE(several.status().message().find(field), std::string::npos) << several.status().message();
  auto shallow = try_plan({"openfoam.tank_depth_m=0.2"});
  ASSERT_FALSE(shallow.is_ok());
  EXPECT_NE(shallow.status().message().find("openfoam.tank_depth_m: 0.2 m is below 0.1 λ"), std::string::npos)
      << shallow.status().message();
}

}  // namespace
}  // namespace seaprop
