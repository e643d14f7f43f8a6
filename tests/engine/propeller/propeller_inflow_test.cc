// Propeller inflow (docs/engine.md §5.2): the disk-mean fast path against the
// exact per-point evaluation, and the rigid-body term.
#include "engine/propeller/propeller_inflow.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/common/constants.h"
#include "engine/waves/regular_wave.h"

namespace seaprop {
namespace {

std::vector<DiskPoint> ring_points() {
  std::vector<DiskPoint> points;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 12; ++j) {
      const double r = 0.02 + 0.01 * i, theta = kTwoPi * j / 12;
      points.push_back({Eigen::Vector3d(0.1, -r * std::sin(theta), -0.144 + r * std::cos(theta)), r / 0.07, theta});
    }
  return points;
}

double weighted_mean(const std::vector<double>& v, const std::vector<double>& w) {
  double s = 0, t = 0;
  for (std::size_t i = 0; i < v.size(); ++i) s += v[i] * w[i], t += w[i];
  return s / t;
}

// The mean axial inflow over the disk is linear in the orbital velocity, so
// the O(components) disk-mean path gives the same V_AD as the exact sum.
TEST(PropellerInflow, DiskMeanPathGivesTheExactMeanInflow) {
  auto wave = RegularWave::from_height_and_wavelength(0.06, 0.187 * 5.577, 9.81);
  ASSERT_TRUE(wave.is_ok());
  LinearWaveField field({wave->component()}, 1.028);
  const auto points = ring_points();
  std::vector<double> weights;
  for (const auto& p : points) weights.push_back(p.radius_ratio);
  PropellerInflow exact(NominalWakeField::uniform(), &field), fast(NominalWakeField::uniform(), &field);
  ASSERT_TRUE(fast.prepare_disk_mean(points, weights).is_ok());
  InflowConditions c;
  c.ship_speed_mps = 1.028;
  c.wave_scale = 0.8;
  c.pose.origin_m = Eigen::Vector3d(-0.013, 0, 0);  // a surge offset keeps the fast path valid
  for (double t : {0.0, 0.1, 0.37, 1.9}) {
    c.time_s = t;
    std::vector<double> a, b;
    exact.axial_inflow_mps(points, Eigen::Vector3d::UnitX(), c, a);
    fast.axial_inflow_mps(points, Eigen::Vector3d::UnitX(), c, b);
    EXPECT_NEAR(weighted_mean(a, weights), weighted_mean(b, weights), 1e-12) << "t = " << t;
  }
}

// Heave velocity does not change the axial inflow of a level disk; a pitch
// rate adds ω × lever arm to the point's velocity, which the water sees
// with the opposite sign.
TEST(PropellerInflow, RigidBodyVelocityEntersWithTheOppositeSign) {
  PropellerInflow inflow(NominalWakeField::uniform(), nullptr);
  DiskPoint p{Eigen::Vector3d(0.1, 0, -0.2), 0.5, 0};
  InflowConditions c;
  c.ship_speed_mps = 1.0;
  c.pose.centre_of_rotation_body_m = Eigen::Vector3d(2.721, 0, 0.0);
  c.pose.angular_velocity_radps = Eigen::Vector3d(0, 0.05, 0);  // pitch rate, bow going down
  const Eigen::Vector3d v = inflow.relative_velocity_mps(p, c);
  const Eigen::Vector3d lever(0.1 - 2.721, 0, -0.2);
  const Eigen::Vector3d point_velocity = Eigen::Vector3d(0, 0.05, 0).cross(lever);
  EXPECT_NEAR(v.x(), -1.0 - point_velocity.x(), 1e-15);
  EXPECT_NEAR(v.z(), -point_velocity.z(), 1e-15);
}

// A blade's strips: the velocities along one disk radius, with position,
// rigid-body velocity and orbital velocity advanced along it, are the
// point-by-point values to rounding, for a heaving and pitching ship.
TEST(PropellerInflow, VelocitiesAlongARadiusAreThePointValues) {
  auto wave = RegularWave::from_height_and_wavelength(0.119, 0.451 * 5.577, 9.81);
  ASSERT_TRUE(wave.is_ok());
  LinearWaveField field({wave->component()}, 1.028);
  auto wake = NominalWakeField::single_screw({0.3, 0.1}, 0.5);
  std::vector<double> r{0.6}, theta{0.3}, weight{1.0};
  wake.scale_to_mean(0.264, r, theta, weight);
  const PropellerInflow inflow(wake, &field);
  const Eigen::Vector3d centre(0.1, 0, -0.144);
  std::vector<double> radii;
  for (int j = 0; j < 20; ++j) radii.push_back(0.0123 + (j + 0.5) * 0.0029);
  const auto points = inflow.radius_points(centre, radii, 0.07);
  InflowConditions c;
  c.ship_speed_mps = 1.028;
  c.wave_scale = 0.7;
  c.time_s = 3.1;
  c.pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitY()));
  c.pose.origin_m = Eigen::Vector3d(-0.01, 0, 0.013);
  c.pose.centre_of_rotation_body_m = Eigen::Vector3d(2.721, 0, 0.314);
  c.pose.linear_velocity_mps = Eigen::Vector3d(0, 0, 0.04);
  c.pose.angular_velocity_radps = Eigen::Vector3d(0, -0.03, 0);
  for (double angle : {0.0, 1.3, 4.0}) {
    const Eigen::Vector3d radial(0, -std::sin(angle), std::cos(angle));
    std::vector<Eigen::Vector3d> along(radii.size());
    inflow.relative_velocities_along_radius(points, radial, angle, c, along.data());
    for (std::size_t j = 0; j < radii.size(); ++j) {
      const Eigen::Vector3d direct = inflow.relative_velocity_mps({centre + radii[j] * radial, radii[j] / 0.07, angle}, c);
      EXPECT_LT((along[j] - direct).norm(), 1e-14 * direct.norm()) << angle << " " << j;
    }
  }
}

}  // namespace
}  // namespace seaprop
