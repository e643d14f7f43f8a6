// Blade-resolved propeller (thesis Section 3.2, Algorithm 2): kinematics,
// open-water consistency in uniform inflow, blade-rate and shaft-rate
// content (issue 5 bar).
#include "engine/propeller/blade_resolved_propeller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/analysis/harmonics.h"
#include "engine/common/constants.h"
#include "engine/propeller/open_water_table.h"
#include "tests/support/test_cases.h"

namespace seaprop {
namespace {

using testing::load_example;
using testing::run_summary;

// Runs the DTC calm case with the blade model and returns (times, column).
struct Recorded {
  std::vector<double> t, thrust, torque;
};
Recorded record(const std::vector<std::string>& overrides) {
  std::vector<std::string> all = {"model.kind=blade", "numerics.duration_s=3", "numerics.analysis_start_s=1"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  auto sim = testing::make_simulation(load_example("dtc_calm.yaml", all));
  struct Sink final : SampleSink {
    Recorded r;
    Status write(const SampleBatch& b) override {
      for (std::size_t i = 0; i < b.size(); ++i) {
        if (b.times_s[i] < 1.0) continue;
        r.t.push_back(b.times_s[i]);
        r.thrust.push_back(b.value(i, 0));
        r.torque.push_back(b.value(i, 1));
      }
      return Status::ok();
    }
  } sink;
  testing::run_to_end(*sim, sink);
  return sink.r;
}

// Uniform inflow: every strip is at the disk's J, so the blade model reads
// the open-water curve exactly and its eta_R is 1.
TEST(BladeResolvedPropeller, UniformInflowReproducesTheOpenWaterCurve) {
  const auto s = run_summary(load_example("dtc_calm.yaml", {"model.kind=blade", "propeller.wake.uniform={}"}));
  const double j = s["channels"]["J"]["mean"];
  // DTC table (PCHIP) around J = 0.47 by the AD-independent route: the same
  // curve evaluated through the thrust identity must return the same J.
  EXPECT_NEAR(double(s["propulsive_factors"]["J_thrust_identity"]) / j, 1.0, 1e-3);
  EXPECT_NEAR(double(s["propulsive_factors"]["etaR"]), 1.0, 1e-3);
  // Speed 0.139√(g Lpp), wake 0.264, n 11.5, D 0.14: J by hand.
  EXPECT_NEAR(j, 0.139 * std::sqrt(9.81 * 5.577) * (1 - 0.264) / (11.5 * 0.14), 1e-9);
}

// A wake with a 5th circumferential harmonic: each of the 5 blades meets it
// in phase, so the total thrust oscillates at the blade rate z·n and the
// averaging over the non-linear curve moves eta_R away from 1.
TEST(BladeResolvedPropeller, FifthHarmonicWakeGivesBladeRateThrustAndEtaRNotOne) {
  const auto r = record({"propeller.wake.single_screw.cosine_harmonics=0,0,0,0,0.5"});
  const double n = 11.5;
  const double blade_rate = harmonic_at(r.t, r.thrust, kTwoPi * 5 * n).amplitude;
  for (double multiple : {1.0, 2.0, 3.0, 4.0, 6.0})
    EXPECT_GT(blade_rate, 20 * harmonic_at(r.t, r.thrust, kTwoPi * multiple * n).amplitude) << multiple << " n";
  EXPECT_GT(blade_rate, 0.01 * signal_statistics(r.thrust).mean);
  const auto s = run_summary(load_example("dtc_calm.yaml", {"model.kind=blade",
                                                            "propeller.wake.single_screw.cosine_harmonics=0,0,0,0,0.5"}));
  EXPECT_GT(std::abs(double(s["propulsive_factors"]["etaR"]) - 1.0), 1e-4);
}

// One blade with 2 % more pitch: the load pattern turns with the shaft, a
// shaft-rate (1·n) component appears in torque (thesis Figure 44). In a
// wake with a first harmonic the deviated blade's extra torque varies with
// the curve's slope around the disk, so the peak is small (second order in
// this quasi-steady model) but absent for identical blades.
TEST(BladeResolvedPropeller, PitchDeviationPutsAShaftRatePeakIntoTorque) {
  const auto clean = record({"propeller.wake.uniform={}"});
  const auto deviated = record({"model.blade_resolved.pitch_deviation=0.02",
                                "propeller.wake.single_screw.cosine_harmonics=0.3"});
  const auto wake_only = record({"propeller.wake.single_screw.cosine_harmonics=0.3"});
  const double omega = kTwoPi * 11.5;
  EXPECT_LT(harmonic_at(clean.t, clean.torque, omega).amplitude, 1e-9);
  EXPECT_LT(harmonic_at(wake_only.t, wake_only.torque, omega).amplitude, 1e-9);  // symmetric blades cancel
  const double shaft_rate = harmonic_at(deviated.t, deviated.torque, omega).amplitude;
  EXPECT_GT(shaft_rate, 5e-5 * signal_statistics(deviated.torque).mean);
  EXPECT_GT(shaft_rate, 1e4 * harmonic_at(wake_only.t, wake_only.torque, omega).amplitude);
}

// Algorithm 2 for prescribed heave and pitch histories: every strip stays at
// its radius in the moving disk plane, and the blade angle relative to the
// hull advances exactly by the angle increment each step.
TEST(BladeResolvedPropeller, Algorithm2KeepsStripsOnTheMovingDiskAndAdvancesByTheIncrement) {
  std::vector<double> j, kt, kq;
  for (int i = 0; i <= 20; ++i) {  // a linear stand-in curve; the kinematics do not depend on it
    j.push_back(0.05 * i);
    kt.push_back(0.5 - 0.5 * 0.05 * i);
    kq.push_back(0.07 - 0.06 * 0.05 * i);
  }
  auto curve = OpenWaterTable::create(j, kt, kq, OpenWaterTable::OutOfRange::kError);
  ASSERT_TRUE(curve.is_ok());
  PropellerInflow inflow(NominalWakeField::uniform(), nullptr);
  PropellerModelContext c;
  c.geometry.diameter_m = 0.14;
  c.geometry.hub_diameter_ratio = 0.176;
  c.geometry.blade_count = 5;
  c.geometry.centre_body_m = Eigen::Vector3d(0.1, 0, -0.144);
  c.fluid.water_density_kgpm3 = 998.8;
  c.open_water = curve->get();
  c.inflow = &inflow;
  const double increment = 2.0 * kPi / 180.0, n = 11.5;
  c.time_step_s = increment / (kTwoPi * n);
  BladeResolvedSettings settings;
  settings.time_step_s = c.time_step_s;
  auto propeller = BladeResolvedPropeller::create(c, settings);
  ASSERT_TRUE(propeller.is_ok()) << propeller.status().message();
  auto& p = **propeller;
  const SpeedGovernor fixed(SpeedGovernor::Mode::kFixedRps, n);
  for (int step = 0; step < 200; ++step) {
    const double t = step * c.time_step_s;
    InflowConditions conditions;
    conditions.time_s = t;
    conditions.ship_speed_mps = 1.0;
    conditions.pose.centre_of_rotation_body_m = Eigen::Vector3d(2.721, 0, 0);
    const double heave = 0.02 * std::sin(7.5 * t), pitch = 0.03 * std::sin(7.5 * t + 0.4);
    const Eigen::Quaterniond orientation(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
    const Eigen::Vector3d cg(2.721, 0, 0);
    conditions.pose.orientation = orientation;
    conditions.pose.origin_m = cg + Eigen::Vector3d(0, 0, heave) - orientation * cg;  // rotation about the CG
    const Eigen::Vector3d centre = conditions.pose.to_reference(c.geometry.centre_body_m);
    const Eigen::Vector3d axis = conditions.pose.rotate(Eigen::Vector3d::UnitX());
    for (int blade = 0; blade < 5; ++blade)
      for (int strip = 0; strip < 20; strip += 7) {
        const Eigen::Vector3d rel = p.strip_position(blade, strip, conditions.pose) - centre;
        const double r = p.strip_radius_m(strip);
        ASSERT_NEAR(rel.dot(axis) / r, 0.0, 1e-12);
        ASSERT_NEAR(rel.norm() / r, 1.0, 1e-12);
      }
    const double before = p.rotation_angle_rad();
    ASSERT_TRUE(p.solve(conditions, fixed, true).is_ok());
    ASSERT_NEAR(p.rotation_angle_rad() - before, increment, 1e-12 * increment);
    // Relative to the hull, blade 0 sits at the accumulated angle.
    const Eigen::Vector3d blade0 = conditions.pose.orientation.inverse() * (p.strip_position(0, 10, conditions.pose) - centre);
    const double hull_angle = std::atan2(-blade0.y(), blade0.z());  // from the top towards starboard
    ASSERT_NEAR(std::remainder(hull_angle - p.rotation_angle_rad(), kTwoPi), 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace seaprop
