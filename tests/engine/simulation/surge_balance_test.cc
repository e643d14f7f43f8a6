// Free surge balanced as a model test (engine/simulation/surge_balance.h):
// equilibrium at the case speed in calm water, the speed loss in waves, the
// linearised time constant against the simulated relaxation, and the rules.
#include "engine/simulation/surge_balance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "tests/support/test_cases.h"

namespace seaprop {
namespace {

using testing::CsvCollector;
using testing::load_example;
using testing::make_simulation;

// The summary and the speed channel of a run.
struct SpeedRun {
  nlohmann::json summary;
  std::vector<double> times, speeds;
};

SpeedRun run_case(const v1::CaseSpec& spec) {
  testing::RecordedRun recorded = testing::run_recorded(spec);
  SpeedRun run{recorded.summary, {}, {}};
  const auto speed = recorded.series.channel_index("speed");
  EXPECT_TRUE(speed.has_value());
  if (!speed) return run;
  run.times = recorded.series.times_s;
  run.speeds = recorded.series.column(*speed);
  return run;
}

// The bar: in calm water the balanced ship holds the case speed
// within 0.1 % from its release (the DTC at Fn 0.139 and 11.5 rev/s, whose
// model thrust exceeds its resistance: unbalanced, it accelerates by 4 %).
TEST(SurgeBalance, TheDtcInCalmWaterHoldsTheCaseSpeedWithinATenthOfAPercent) {
  const SpeedRun run = run_case(load_example("dtc_calm.yaml", {"operation.surge=SURGE_FREE", "numerics.duration_s=20"}));
  const auto& surge = run.summary["surge"];
  ASSERT_TRUE(surge.is_object()) << run.summary.dump(1);
  std::printf("DTC calm, free surge: F_B = %.4f N over [%.3f, %.3f] s, drift %.5f %%, tau %.2f s\n",
              double(surge["balance_force_N"]), double(surge["balance_window_s"][0]),
              double(surge["balance_window_s"][1]), double(surge["calm_drift_percent"]),
              double(surge["time_constant_s"]));
  EXPECT_EQ(surge["balance"], "towing_force");
  EXPECT_LT(double(surge["calm_drift_percent"]), 0.1);
  // The force is what the held ship lacked: R_towed + R_air − T(1 − t) at
  // the case speed, read back from the recorded channels.
  const auto& ch = run.summary["channels"];
  const double t = run.summary["propulsive_factors"]["t_input"];
  const double lack = double(ch["resistance_towed"]["mean"]) + double(ch["resistance_air"]["mean"]) -
                      double(ch["thrust"]["mean"]) * (1 - t);
  EXPECT_NEAR(double(surge["balance_force_N"]), lack, 1e-3 * std::abs(lack) + 1e-9);
  EXPECT_LT(double(surge["balance_force_N"]), 0.0);  // the DTC's model thrust exceeds its resistance here
}

// The linearised time constant (m + A11)/(−d net/dU) against the relaxation
// the time loop itself produces: unbalanced, the DTC runs from the case speed
// to its own equilibrium; the time to 1 − 1/e of the change is τ.
TEST(SurgeBalance, TheLinearisedTimeConstantMatchesTheSimulatedRelaxation) {
  const SpeedRun run = run_case(load_example("dtc_calm.yaml", {"operation.surge=SURGE_FREE",
                                                          "operation.surge_balance=SURGE_BALANCE_NONE",
                                                          "numerics.duration_s=150", "numerics.analysis_start_s=140"}));
  const double tau = run.summary["surge"]["time_constant_s"];
  const double u0 = run.summary["surge"]["case_speed_mps"];
  double released = -1;
  for (const auto& e : run.summary["events"])
    if (e["kind"] == "surge_released") released = e["time_s"];
  ASSERT_GE(released, 0.0);
  const double final_speed = run.speeds.back();
  std::size_t i = 0;
  while (i < run.speeds.size() && std::abs(run.speeds[i] - u0) < (1 - std::exp(-1.0)) * std::abs(final_speed - u0)) ++i;
  ASSERT_LT(i, run.speeds.size());
  const double measured = run.times[i] - released;
  std::printf("DTC calm, no balance: speed %.4f -> %.4f m/s; tau linearised %.2f s, simulated %.2f s\n", u0,
              final_speed, tau, measured);
  EXPECT_GT(final_speed, u0 * 1.01);
  EXPECT_NEAR(measured / tau, 1.0, 0.1);  // the change is ~4 %: nearly linear
}

// In DTC case 3 the balanced ship slows by the waves' added resistance: the
// settled speed loss (long run) agrees with R_aw / (−d net/dU).
TEST(SurgeBalance, WavesSlowTheBalancedShipByTheirAddedResistance) {
  const SpeedRun run = run_case(load_example("dtc_waves_case3.yaml", {"operation.surge=SURGE_FREE", "numerics.duration_s=120",
                                                                 "numerics.analysis_start_s=90"}));
  const auto& surge = run.summary["surge"];
  const double loss = surge["speed_loss_percent"], estimate = surge["steady_speed_loss_estimate_percent"];
  std::printf("DTC case 3, free surge: loss %.3f %% (linear estimate %.3f %%), R_aw %.3f N, tau %.2f s, drift %.4f %%\n",
              loss, estimate, double(surge["added_resistance_mean_N"]), double(surge["time_constant_s"]),
              double(surge["calm_drift_percent"]));
  EXPECT_GT(loss, 0.0);
  EXPECT_NEAR(loss / estimate, 1.0, 0.15);
  EXPECT_LT(double(surge["calm_drift_percent"]), 0.1);
}

TEST(SurgeBalance, TheBalanceOnAFixedSpeedRunIsRefusedNamingTheField) {
  auto spec = load_example("dtc_calm.yaml", {"operation.surge_balance=SURGE_BALANCE_TOWING_FORCE"});
  auto sim = Simulation::create(spec, testing::example_options());
  ASSERT_FALSE(sim.is_ok());
  EXPECT_NE(sim.status().message().find("operation.surge_balance"), std::string::npos) << sim.status().message();
}

// Waves that start before two shaft revolutions have been measured would
// put wave forces into the balance: the run stops and says what to change.
TEST(SurgeBalance, WavesBeforeTheBalanceIsMeasuredStopTheRunWithTheRemedy) {
  auto sim = make_simulation(load_example("dtc_waves_case3.yaml", {"operation.surge=SURGE_FREE",
                                                                   "numerics.calm_run_in_s=0.55"}));
  ASSERT_NE(sim, nullptr);
  CsvCollector sink;
  Status status = Status::ok();
  while (!sim->finished() && status.is_ok()) status = sim->advance(1000, sink);
  ASSERT_FALSE(status.is_ok());
  EXPECT_NE(status.message().find("calm_run_in_s"), std::string::npos) << status.message();
}

TEST(SurgeBalance, TheWindowSpansWholeRevolutionsAndAveragesTheNetForce) {
  SurgeBalance balance;
  const double rps = 10, dt = 0.01;  // 10 steps per revolution
  int steps = 0;
  while (!balance.add_step(steps * dt, steps % 2 == 0 ? 3.0 : 1.0, rps, dt)) ++steps;
  EXPECT_EQ(steps + 1, 20);  // two revolutions
  EXPECT_DOUBLE_EQ(balance.balance_force_n(), -2.0);
  EXPECT_DOUBLE_EQ(*balance.end_s(), 19 * dt);
}

}  // namespace
}  // namespace seaprop
