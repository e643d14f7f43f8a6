// Hull boundary-layer wake (engine/propeller/hull_boundary_layer_wake.h):
// the power-law defect at the exact cross-flow distance to simple surfaces
// ahead of the disk, the shadow of a skeg, the thickness solved for the disk
// mean against an independent quadrature, the flat-plate thickness against a
// hand calculation, and the errors.
#include "engine/propeller/hull_boundary_layer_wake.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/common/constants.h"

namespace seaprop {
namespace {

PropellerGeometry disk(double centre_z_m) {
  PropellerGeometry g;
  g.diameter_m = 0.2;
  g.hub_diameter_ratio = 0.2;
  g.blade_count = 5;
  g.centre_body_m = Eigen::Vector3d(0.0, 0.0, centre_z_m);
  return g;
}

// A horizontal plate at height z, far larger than the disk: across the flow
// (it projects onto the disk plane as a line), a point below it is z − p.z
// from it.
TriangleMesh plate_at(double z) {
  TriangleMesh m;
  const double s = 50.0;
  m.vertices = {{-s, -s, z}, {s, -s, z}, {s, s, z}, {-s, -s, z}, {s, s, z}, {-s, s, z}};
  return m;
}

// One small triangle ahead of the disk on its axis: every point at radius r
// is sqrt(r² + (ε L)²) from it with the spreading rate ε, whatever its angle.
TriangleMesh speck_ahead(double z, double distance_ahead_m) {
  TriangleMesh m;
  const double e = 1e-9;
  m.vertices = {{distance_ahead_m, 0, z}, {distance_ahead_m, e, z}, {distance_ahead_m, 0, z + e}};
  return m;
}

double theta_deg(double deg) { return deg * kPi / 180.0; }

TEST(HullBoundaryLayerWake, FollowsTheSeventhPowerDefectAtTheDistanceToAPlateAbove) {
  const double plate_z = -0.01, centre_z = -0.13;  // the disk's top 0.02 m below the plate
  HullBoundaryLayerWakeOptions options;
  options.mean_wake_fraction = 0.25;
  auto wake = hull_boundary_layer_wake(plate_at(plate_z), disk(centre_z), options);
  ASSERT_TRUE(wake.is_ok()) << wake.status().message();
  const double delta = wake->thickness_m;
  EXPECT_NEAR(wake->nearest_hull_distance_m, 0.02, 1e-12);
  EXPECT_NEAR(wake->farthest_hull_distance_m, 0.22, 1e-12);
  // On the grid's points (r/R = 0.2 + 0.08 i, θ = 4° j) the table is the
  // profile itself: w = 1 − (d/δ)^(1/7), d = (plate − centre) − r cos θ
  // (to 1e-9: the table is scaled to the exact mean, δ is solved to 1e-10).
  for (double rr : {0.2, 0.6, 1.0}) {
    for (double deg : {0.0, 60.0, 120.0, 180.0}) {
      const double d = (plate_z - centre_z) - rr * 0.1 * std::cos(theta_deg(deg));
      const double expected = 1.0 - std::pow(std::min(d / delta, 1.0), 1.0 / 7.0);
      EXPECT_NEAR(wake->field.wake_fraction(rr, theta_deg(deg)), expected, 1e-9) << rr << " " << deg;
    }
  }
  // The top of the disk, nearest the plate, has the most wake; port and
  // starboard mirror each other.
  EXPECT_GT(wake->field.wake_fraction(1.0, 0.0), wake->field.wake_fraction(1.0, kPi));
  EXPECT_NEAR(wake->field.wake_fraction(0.7, theta_deg(72)), wake->field.wake_fraction(0.7, theta_deg(288)), 1e-12);
}

TEST(HullBoundaryLayerWake, ThicknessGivesTheDiskMeanByAnIndependentQuadrature) {
  // Axisymmetric: w depends on r only, w(r) = 1 − (sqrt(r² + (ε L)²)/δ)^(1/7)
  // while δ exceeds the distance. The disk mean with δ from the solver,
  // integrated by Simpson's rule over 2 000 intervals of r (not the solver's
  // 11-point trapezoid), must be the requested 0.2 to the trapezoid's error
  // (second order; 2.2e-4 here, where r^(1/7) bends most near the hub).
  const double ahead = 0.05;
  HullBoundaryLayerWakeOptions options;
  options.mean_wake_fraction = 0.2;
  options.spreading_rate = 0.2;  // ε L = 0.01 m
  const PropellerGeometry g = disk(-0.5);
  auto wake = hull_boundary_layer_wake(speck_ahead(-0.5, ahead), g, options);
  ASSERT_TRUE(wake.is_ok()) << wake.status().message();
  const double delta = wake->thickness_m, r_hub = 0.02, r_tip = 0.1;
  const double stretched_ahead = 0.2 * ahead;
  ASSERT_GT(delta, std::hypot(stretched_ahead, r_tip));  // the whole disk inside the layer
  EXPECT_NEAR(wake->nearest_hull_distance_m, std::hypot(stretched_ahead, r_hub), 1e-8);
  auto integrand = [&](double r, bool weighted_wake) {
    const double w = 1.0 - std::pow(std::hypot(stretched_ahead, r) / delta, 1.0 / 7.0);
    return weighted_wake ? w * r : r;
  };
  const int n = 2000;
  double wake_integral = 0, area_integral = 0;
  for (int i = 0; i <= n; ++i) {
    const double r = r_hub + (r_tip - r_hub) * i / n;
    const double c = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    wake_integral += c * integrand(r, true);
    area_integral += c * integrand(r, false);
  }
  EXPECT_NEAR(wake_integral / area_integral, 0.2, 5e-4);
  for (double deg : {0.0, 90.0, 200.0}) {  // the speck's 1e-9 m size leaves 1e-9 of angle dependence
    EXPECT_NEAR(wake->field.wake_fraction(0.6, theta_deg(deg)), wake->field.wake_fraction(0.6, 0.0), 1e-8);
  }
}

// A thin vertical skeg on the centre plane from 0.02 m ahead of the disk,
// below the hub: the points straight behind it are ε × 0.02 m from it (the
// centreline wake peak); abeam of it, d is the offset from its near edge; a
// skeg behind the disk casts no shadow.
TEST(HullBoundaryLayerWake, SkegAheadShadowsThePointsBehindIt) {
  const double centre_z = -0.3, ahead_from = 0.02, ahead_to = 0.15;
  TriangleMesh skeg;
  const double top = centre_z - 0.03, bottom = centre_z - 0.2;
  skeg.vertices = {{ahead_from, 0, top}, {ahead_to, 0, top}, {ahead_to, 0, bottom},
                   {ahead_from, 0, top}, {ahead_to, 0, bottom}, {ahead_from, 0, bottom}};
  HullBoundaryLayerWakeOptions options;
  options.mean_wake_fraction = 0.2;
  options.spreading_rate = 0.01;
  auto wake = hull_boundary_layer_wake(skeg, disk(centre_z), options);
  ASSERT_TRUE(wake.is_ok()) << wake.status().message();
  const double delta = wake->thickness_m, gap = 0.01 * ahead_from;
  auto profile = [&](double d) { return 1.0 - std::pow(std::min(d / delta, 1.0), 1.0 / 7.0); };
  // 0.06 m below the centre, straight behind the skeg (sin π · 0.06 ≈ 7e-18 m
  // across is round-off).
  EXPECT_NEAR(wake->field.wake_fraction(0.6, kPi), profile(gap), 1e-9);
  // At the grid angle θ = 92° (just below starboard) and r/R 0.6 the point
  // is 0.06 sin θ to starboard and 0.06 |cos θ| below the centre, above the
  // skeg's top edge (0.03 m below it): d is the distance to that edge's
  // nearest end, 0.02 m ahead.
  const double theta = theta_deg(92), up = 0.06 * std::cos(theta), across = 0.06 * std::sin(theta);
  const double d = std::sqrt(across * across + (up + 0.03) * (up + 0.03) + gap * gap);
  EXPECT_NEAR(wake->field.wake_fraction(0.6, theta), profile(d), 1e-9);
  EXPECT_LT(wake->field.wake_fraction(1.0, 0.0), wake->field.wake_fraction(1.0, kPi));

  TriangleMesh behind = skeg;
  for (auto& v : behind.vertices) v.x() = -v.x();
  auto none = hull_boundary_layer_wake(behind, disk(centre_z), options);
  ASSERT_FALSE(none.is_ok());
  EXPECT_NE(none.status().message().find("ahead of the disk"), std::string::npos) << none.status().message();
}

TEST(HullBoundaryLayerWake, FlatPlateThicknessMatchesAHandCalculation) {
  // x = 1 m, U = 1 m/s, ν = 1e-6 m²/s: Re = 10⁶, Re^(−1/5) = 10^(−1.2) =
  // 0.0630957, δ = 0.37 × 0.0630957 = 0.0233454 m.
  EXPECT_NEAR(flat_plate_boundary_layer_thickness_m(1.0, 1.0, 1e-6), 0.0233454, 1e-7);
}

TEST(HullBoundaryLayerWake, RefusesAHullAboveTheWaterAndNoWake) {
  HullBoundaryLayerWakeOptions options;
  options.mean_wake_fraction = 0.2;
  auto dry = hull_boundary_layer_wake(plate_at(0.5), disk(-0.3), options);
  ASSERT_FALSE(dry.is_ok());
  EXPECT_NE(dry.status().message().find("below the calm waterline"), std::string::npos);

  options.mean_wake_fraction = 0.0;
  auto no_wake = hull_boundary_layer_wake(plate_at(-0.01), disk(-0.3), options);
  ASSERT_FALSE(no_wake.is_ok());
  EXPECT_NE(no_wake.status().message().find("wake fraction in (0, 1)"), std::string::npos);
}

}  // namespace
}  // namespace seaprop
