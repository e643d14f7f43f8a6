// The built-in time loop: determinism, checkpoint/resume, phases, speed
// control and surge, and the summary's physics.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/common/constants.h"
#include "engine/common/version.h"
#include "tests/support/test_cases.h"

namespace seaprop {
namespace {

using testing::CsvCollector;
using testing::load_example;
using testing::make_simulation;
using testing::run_to_end;

nlohmann::json summary_of(Simulation& sim) {
  auto text = sim.summary_json();
  EXPECT_TRUE(text.is_ok()) << text.status().message();
  return nlohmann::json::parse(text.is_ok() ? *text : "{}");
}

// A short irregular-sea case: the one that exercises the most state.
v1::CaseSpec short_irregular() {
  return load_example("teu14000_sea_state.yaml", {"numerics.duration_s=90", "numerics.calm_run_in_s=20",
                                                  "environment.irregular.component_count=60"});
}

TEST(Simulation, RepeatRunsGiveTheSameBytes) {
  const auto spec = short_irregular();
  auto a = make_simulation(spec), b = make_simulation(spec);
  CsvCollector ca, cb;
  run_to_end(*a, ca, 997);
  run_to_end(*b, cb, 64);  // batch size must not matter
  EXPECT_EQ(ca.csv(), cb.csv());
  EXPECT_EQ(*a->summary_json(), *b->summary_json());
  EXPECT_GT(ca.rows, 100u);
}

TEST(Simulation, ADifferentSeedGivesADifferentSea) {
  auto spec = short_irregular();
  auto a = make_simulation(spec);
  spec.mutable_environment()->mutable_irregular()->set_seed(spec.environment().irregular().seed() + 1);
  auto b = make_simulation(spec);
  CsvCollector ca, cb;
  run_to_end(*a, ca);
  run_to_end(*b, cb);
  EXPECT_NE(ca.csv(), cb.csv());
}

TEST(Simulation, ResumeFromACheckpointIsBitIdentical) {
  const auto spec = short_irregular();
  auto whole = make_simulation(spec);
  CsvCollector reference;
  run_to_end(*whole, reference, 50);

  auto first = make_simulation(spec);
  CsvCollector resumed;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(first->advance(50, resumed).is_ok());
  const std::string blob = first->checkpoint();
  first.reset();  // the worker that ran it is gone
  auto second = make_simulation(spec);
  ASSERT_TRUE(second->restore(blob).is_ok());
  EXPECT_EQ(second->next_output_step(), 150);
  run_to_end(*second, resumed, 50);
  EXPECT_EQ(resumed.csv(), reference.csv());
  EXPECT_EQ(*second->summary_json(), *whole->summary_json());
  for (std::size_t i = 0; i < resumed.steps.size(); ++i) ASSERT_EQ(resumed.steps[i], static_cast<std::int64_t>(i));
}

TEST(Simulation, BladeResolvedResumeIsBitIdenticalToo) {
  const auto spec = load_example("dtc_waves_case1.yaml", {"model.kind=blade", "numerics.duration_s=6",
                                                          "model.blade_resolved.unsteady_lag_chords=1"});
  auto whole = make_simulation(spec);
  CsvCollector reference, resumed;
  run_to_end(*whole, reference, 300);
  auto first = make_simulation(spec);
  ASSERT_TRUE(first->advance(700, resumed).is_ok());
  auto second = make_simulation(spec);
  ASSERT_TRUE(second->restore(first->checkpoint()).is_ok());
  run_to_end(*second, resumed, 300);
  EXPECT_EQ(resumed.csv(), reference.csv());
}

TEST(Simulation, CheckpointOfAnotherCaseOrTruncatedIsRejected) {
  auto a = make_simulation(short_irregular());
  CsvCollector sink;
  ASSERT_TRUE(a->advance(20, sink).is_ok());
  const std::string blob = a->checkpoint();
  auto other = make_simulation(load_example("dtc_calm.yaml"));
  EXPECT_EQ(other->restore(blob).code(), StatusCode::kFailedPrecondition);
  auto same = make_simulation(short_irregular());
  EXPECT_EQ(same->restore(blob.substr(0, blob.size() - 9)).code(), StatusCode::kDataLoss);
  EXPECT_EQ(same->restore("garbage").code(), StatusCode::kDataLoss);
}

// The header is magic, format, physics version (three little-endian u64),
// then the writer's build version: a checkpoint written under another
// physics version is refused with both versions named, whatever the build.
TEST(Simulation, CheckpointOfAnotherPhysicsVersionIsRefused) {
  auto a = make_simulation(short_irregular());
  CsvCollector sink;
  ASSERT_TRUE(a->advance(20, sink).is_ok());
  std::string blob = a->checkpoint();
  ASSERT_GT(blob.size(), 24u);
  EXPECT_EQ(static_cast<unsigned char>(blob[16]), kPhysicsVersion);  // the version this engine wrote
  auto same = make_simulation(short_irregular());
  ASSERT_TRUE(same->restore(blob).is_ok());

  blob[16] = static_cast<char>(kPhysicsVersion + 1);
  auto newer = make_simulation(short_irregular());
  const Status refused = newer->restore(blob);
  EXPECT_EQ(refused.code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(refused.message().find("physics version " + std::to_string(kPhysicsVersion + 1)), std::string::npos)
      << refused.message();
  EXPECT_NE(refused.message().find(build_version()), std::string::npos) << refused.message();
  EXPECT_EQ(newer->next_output_step(), 0) << "a refused checkpoint leaves the simulation at its start";
}

// Self-propulsion search: once converged, T(1 − t) = R_towed + R_air.
TEST(Simulation, SelfPropulsionBalancesThrustAndResistance) {
  auto sim = make_simulation(load_example("teu14000_sea_trial.yaml", {"numerics.duration_s=20", "numerics.analysis_start_s=5"}));
  CsvCollector sink;
  run_to_end(*sim, sink);
  const auto s = summary_of(*sim);
  const double t = s["propulsive_factors"]["t_input"];
  const double thrust = s["channels"]["thrust"]["mean"];
  const double resistance = double(s["channels"]["resistance_towed"]["mean"]) + double(s["channels"]["resistance_air"]["mean"]);
  EXPECT_NEAR(thrust * (1 - t) / resistance, 1.0, 1e-9);
  bool converged_event = false;
  for (const auto& e : sink.events) converged_event |= e.kind == "self_propulsion_converged";
  EXPECT_TRUE(converged_event);
  EXPECT_EQ(double(s["channels"]["n"]["min"]), double(s["channels"]["n"]["max"]));  // held after the search
}

// Free surge at constant rpm without a balance force: a propeller turning
// faster than the self-propulsion rate accelerates the ship.
TEST(Simulation, FreeSurgeAcceleratesWhenThrustExceedsResistance) {
  auto sim = make_simulation(load_example("dtc_calm.yaml", {"operation.surge=SURGE_FREE",
                                                            "operation.surge_balance=SURGE_BALANCE_NONE",
                                                            "numerics.duration_s=20"}));
  CsvCollector sink;
  run_to_end(*sim, sink);
  const auto s = summary_of(*sim);
  const double v0 = 0.139 * std::sqrt(9.81 * 5.577);
  EXPECT_GT(double(s["channels"]["speed"]["max"]), v0 * 1.01);
  EXPECT_GT(double(s["channels"]["surge"]["max"]), 0.0);
  EXPECT_LT(double(s["channels"]["thrust"]["min"]), double(s["channels"]["thrust"]["max"]));  // J rises, T falls
}

// Phases: waves absent before the calm run-in, a half-cosine ramp, then the
// full regular wave: the first harmonic of the elevation at the CG is H/2.
TEST(Simulation, WaveRampAndFirstHarmonicOfTheElevation) {
  auto sim = make_simulation(load_example("dtc_waves_case2.yaml"));
  CsvCollector sink;
  run_to_end(*sim, sink);
  const auto s = summary_of(*sim);
  EXPECT_NEAR(double(s["channels"]["wave_cg"]["first_harmonic"]["amplitude"]), 0.087 / 2, 1e-6);
  EXPECT_DOUBLE_EQ(double(s["channels"]["wave_cg"]["first_harmonic"]["encounter_periods"]),
                   std::round(double(s["channels"]["wave_cg"]["first_harmonic"]["encounter_periods"])));
  const double we = s["environment"]["omega_e_radps"];
  // ωe = ω + k U for head seas, with λ = 0.303 Lpp in deep water (g = 9.81).
  const double k = kTwoPi / (0.303 * 5.577), omega = std::sqrt(9.81 * k), u = 0.139 * std::sqrt(9.81 * 5.577);
  EXPECT_NEAR(we, omega + k * u, 1e-9);
  // The earth-fixed probe sees the wave at its own frequency ω = √(gk), not
  // at ωe (thesis: ωe = ω − ω²U cos μ/g): there its first harmonic is H/2 too.
  const auto& probe = s["channels"]["wave_probe"]["first_harmonic"];
  EXPECT_NEAR(double(probe["omega_radps"]), omega, 1e-9);
  EXPECT_FALSE(probe.contains("omega_e_radps"));
  EXPECT_NEAR(double(probe["amplitude"]), 0.087 / 2, 1e-4);
  EXPECT_DOUBLE_EQ(double(probe["periods"]), std::round(double(probe["periods"])));
  std::vector<std::string> kinds;
  for (const auto& e : sink.events) kinds.push_back(e.kind);
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), "wave_ramp_start"), kinds.end());
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), "wave_ramp_end"), kinds.end());
}

// Thesis Section 4.2: the AD's eta_R is 1 by construction, and etaH is
// computed from t and w (Eq. 47), etaD = eta0 etaH etaR (Eq. 45).
TEST(Simulation, ActuatorDiskPropulsiveFactorsAreConsistent) {
  auto sim = make_simulation(load_example("dtc_waves_case3.yaml"));
  CsvCollector sink;
  run_to_end(*sim, sink);
  const auto f = summary_of(*sim)["propulsive_factors"];
  EXPECT_NEAR(double(f["etaR"]), 1.0, 1e-9);
  EXPECT_NEAR(double(f["etaH"]), (1 - double(f["t"])) / (1 - double(f["w"])), 1e-12);
  EXPECT_NEAR(double(f["etaD"]), double(f["eta0"]) * double(f["etaH"]) * double(f["etaR"]), 1e-12);
}

TEST(Simulation, InvalidCaseIsRefusedWithTheFieldPath) {
  auto spec = load_example("dtc_calm.yaml");
  spec.mutable_propeller()->set_diameter_m(-0.14);
  auto sim = Simulation::create(spec);
  ASSERT_FALSE(sim.is_ok());
  EXPECT_NE(sim.status().message().find("propeller.diameter_m"), std::string::npos) << sim.status().message();
}

}  // namespace
}  // namespace seaprop
