// Validation: the 14 000 TEU ship at full scale (THESIS_CASES.md C), from
// particulars with Holtrop & Mennen and a Wageningen B5-43 whose pitch is
// chosen by a documented rule (through the thesis's open-water verification
// point), never by the power it produces.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "engine/propeller/bseries_open_water.h"
#include "tests/support/test_cases.h"

namespace seaprop {
namespace {

using testing::load_example;
using testing::run_summary;

// The example's P/D is the rule's result: B5-43 with KT(0.7) = 0.1708
// (thesis Table 2, fine grid).
TEST(Teu14000Validation, ExamplePitchRatioFollowsTheVerificationPointRule) {
  auto pitch = bseries_pitch_ratio_for_kt(5, 0.43, 0.7, 0.1708);
  ASSERT_TRUE(pitch.is_ok()) << pitch.status().message();
  for (const char* file : {"teu14000_sea_trial.yaml", "teu14000_sea_state.yaml"})
    EXPECT_NEAR(load_example(file).propeller().pitch_ratio(), *pitch, 5e-5) << file;
}

// Sea trial (Tables 3-4): 21.908 kn, measured 87 rpm and 38 200 kW.
TEST(Teu14000Validation, SeaTrialDeliveredPowerIsReportedAgainstTheMeasurement) {
  const auto sp = run_summary(load_example("teu14000_sea_trial.yaml"));
  const auto fixed = run_summary(load_example("teu14000_sea_trial.yaml", {"operation.propeller_speed.fixed_rpm=87"}));
  const double pd_sp = double(sp["channels"]["power"]["mean"]) / 1e3;
  const double pd_fixed = double(fixed["channels"]["power"]["mean"]) / 1e3;
  const double n_sp = 60.0 * double(sp["channels"]["n"]["mean"]);
  std::printf("\n14 000 TEU sea trial, 21.908 kn, calm water (AD, Holtrop, B5-43 P/D 0.952)\n");
  std::printf("  %-44s %12s %12s %8s\n", "quantity", "reference", "engine", "diff");
  auto row = [](const char* q, double ref, double eng) {
    std::printf("  %-44s %12.1f %12.1f %+7.1f %%\n", q, ref, eng, 100 * (eng - ref) / ref);
  };
  row("PD at the self-propulsion point, kW", 38200, pd_sp);
  row("n at the self-propulsion point, rpm", 87, n_sp);
  row("PD at the measured 87 rpm (thesis's way), kW", 38200, pd_fixed);
  row("thesis AD CFD PD at 87 rpm, kW", 40257.8, pd_fixed);
  row("T at the self-propulsion point, kN", 2979.09, double(sp["channels"]["thrust"]["mean"]) / 1e3);
  row("R towed + air, kN (thesis RT)", 2977.63,
      (double(sp["channels"]["resistance_towed"]["mean"]) + double(sp["channels"]["resistance_air"]["mean"])) / 1e3);
  std::printf(
      "  analysis: the power needed for the trial speed is close to the measurement, but the B5-43 through the\n"
      "  thesis's open-water point absorbs that power at a lower rate than the real propeller (with boss-cap fins):\n"
      "  at the measured 87 rpm it is overloaded and PD is far too high. The full-scale data are not mutually\n"
      "  consistent (THESIS_CASES.md C): the verification point and the operating points cannot lie on one curve.\n"
      "  Holtrop's w and t (%.3f, %.3f) also exceed the thesis's calm-water CFD values (0.208, 0.138).\n",
      double(sp["propulsive_factors"]["w_input"]), double(sp["propulsive_factors"]["t_input"]));
  // The aim (issue): within 10 % of the measured power for the trial speed.
  EXPECT_NEAR(pd_sp / 38200, 1.0, 0.10);
  EXPECT_GT(pd_fixed, pd_sp);
}

// Representative sea state (Tables 5-8). Heave and pitch are held in this
// engine version, so the statistics are reported, not asserted beyond sense.
TEST(Teu14000Validation, RepresentativeSeaStatePowerStatisticsAreReported) {
  const auto s = run_summary(load_example("teu14000_sea_state.yaml"));
  const auto& power = s["channels"]["power"];
  std::printf("\n14 000 TEU representative sea state (PM H1/3 1.31 m, Tz 5.5 s, 19.8 kn, AD, no motions)\n");
  std::printf("  %-30s %12s %12s %12s\n", "", "mean", "sigma", "p-p");
  std::printf("  %-30s %12.1f %12.1f %12.1f\n", "PD measured, kW (Table 7)", 33028.79, 195.929, 721.98);
  std::printf("  %-30s %12.1f %12.1f %12.1f\n", "PD thesis CFD, kW (Table 7)", 34388.79, 386.0, 1751.92);
  std::printf("  %-30s %12.1f %12.1f %12.1f\n", "PD engine, kW", double(power["mean"]) / 1e3, double(power["std"]) / 1e3,
              double(power["p2p"]) / 1e3);
  std::printf("  n: engine %.2f rpm (self-propulsion), measured 83 rpm\n", 60.0 * double(s["channels"]["n"]["mean"]));
  const auto& env = s["environment"];
  std::printf("  wave record (earth-fixed probe): H1/3 %.3f m (theory %.3f), Tz %.3f s (theory %.3f); thesis Table 5\n"
              "  CFD: 1.23 m, 7.78 s against its theory 1.31 m, 6.359 s\n",
              double(env["record_at_probe"]["H13_m"]), double(env["theory"]["H13_m"]), double(env["record_at_probe"]["Tz_s"]),
              double(env["theory"]["Tz_s"]));
  EXPECT_GT(double(power["std"]), 0.0);
  EXPECT_NEAR(double(env["record_at_probe"]["H13_m"]) / 1.31, 1.0, 0.15);
}

}  // namespace
}  // namespace seaprop
