#include "engine/waves/linear_wave_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "engine/common/constants.h"
#include "engine/waves/dispersion.h"

namespace seaprop {
namespace {

constexpr double kG = 9.80665;

WaveComponent component(double a, double omega, double phase, std::optional<double> depth) {
  return {a, omega, wavenumber_radpm(omega, kG, depth), phase};
}

std::vector<WaveComponent> three_components(std::optional<double> depth) {
  return {component(0.5, 0.7, 0.3, depth), component(0.2, 1.1, 2.0, depth), component(0.1, 1.9, 4.5, depth)};
}

TEST(LinearWaveField, VerticalVelocityAtSurfaceSatisfiesKinematicCondition) {
  // Linearised kinematic free-surface condition in the earth frame, w = ∂ζ/∂t.
  // In the frame moving at U (x = X − U t) this reads w = ∂ζ/∂t|x − U ∂ζ/∂x.
  for (std::optional<double> depth : {std::optional<double>{}, std::optional<double>{6.0}}) {
    const double u_ship = 1.7;
    LinearWaveField field(three_components(depth), u_ship, depth);
    const double x = 3.2, t = 11.3, h = 1e-5;
    const double dzdt = (field.elevation_m(x, t + h) - field.elevation_m(x, t - h)) / (2 * h);
    const double dzdx = (field.elevation_m(x + h, t) - field.elevation_m(x - h, t)) / (2 * h);
    const double w = field.orbital_velocity_mps({x, 0.0, 0.0}, t).z();
    EXPECT_NEAR(w, dzdt - u_ship * dzdx, 1e-8);
  }
}

TEST(LinearWaveField, DeepWaterVelocityDecaysAsExpKz) {
  const WaveComponent c = component(1.0, 1.2, 0.4, std::nullopt);
  LinearWaveField field({c}, 0.0);
  const Eigen::Vector3d top = field.orbital_velocity_mps({2.0, 0.0, 0.0}, 3.0);
  const Eigen::Vector3d deep = field.orbital_velocity_mps({2.0, 0.0, -4.0}, 3.0);
  const double decay = std::exp(-4.0 * c.wavenumber_radpm);
  EXPECT_NEAR(deep.x(), top.x() * decay, 1e-14);
  EXPECT_NEAR(deep.z(), top.z() * decay, 1e-14);
  // Speed magnitude under an Airy wave is aω e^{kz} (circular orbits).
  EXPECT_NEAR(deep.norm(), 1.2 * decay, 1e-14);
}

TEST(LinearWaveField, FiniteDepthUsesCoshAndSinhProfiles) {
  const double h = 5.0;
  const WaveComponent c = component(1.0, 0.9, 0.0, h);
  LinearWaveField field({c}, 0.0, h);
  const double k = c.wavenumber_radpm, z = -2.0;
  // Crest (θ = 0) for u, quarter period (θ = π/2) for w.
  const double u = field.orbital_velocity_mps({0.0, 0.0, z}, 0.0).x();
  const double w = field.orbital_velocity_mps({kPi / (2 * k), 0.0, z}, 0.0).z();
  EXPECT_NEAR(u, -0.9 * std::cosh(k * (z + h)) / std::sinh(k * h), 1e-13);
  EXPECT_NEAR(w, -0.9 * std::sinh(k * (z + h)) / std::sinh(k * h), 1e-13);
  EXPECT_NEAR(field.orbital_velocity_mps({0.0, 0.0, -h}, 0.0).z(), 0.0, 1e-15);  // no flow through the bed
}

TEST(LinearWaveField, HeadSeaCrestHasMaximumHorizontalVelocityTowardsMinusX) {
  // Waves travel towards −x, so under the crest the particles move with the
  // wave: u = −aω, and u is extreme there.
  const WaveComponent c = component(0.3, 1.5, 0.0, std::nullopt);
  LinearWaveField field({c}, 2.0);
  EXPECT_NEAR(field.elevation_m(0.0, 0.0), 0.3, 1e-15);
  EXPECT_NEAR(field.orbital_velocity_mps({0.0, 0.0, 0.0}, 0.0).x(), -0.45, 1e-15);
  for (double x : {-0.2, -0.05, 0.05, 0.2})
    EXPECT_GT(field.orbital_velocity_mps({x, 0.0, 0.0}, 0.0).x(), -0.45);
  // Crest moves towards −x: at a later time the crest is at negative x.
  const double dt = 0.1, omega_e = 1.5 + c.wavenumber_radpm * 2.0;
  EXPECT_NEAR(field.elevation_m(-omega_e * dt / c.wavenumber_radpm, dt), 0.3, 1e-14);
}

TEST(LinearWaveField, PointsAboveWaterlineUseSurfaceValue) {
  LinearWaveField field(three_components(std::nullopt), 1.0);
  const Eigen::Vector3d surface = field.orbital_velocity_mps({1.0, 0.0, 0.0}, 2.0);
  const Eigen::Vector3d above = field.orbital_velocity_mps({1.0, 0.0, 0.4}, 2.0);
  EXPECT_EQ(surface, above);
}

TEST(WeightedMeanOrbitalVelocity, MatchesDirectPerPointSum) {
  for (std::optional<double> depth : {std::optional<double>{}, std::optional<double>{8.0}}) {
    std::vector<WaveComponent> comps;
    for (int i = 0; i < 40; ++i) comps.push_back(component(0.05 + 0.001 * i, 0.5 + 0.04 * i, 0.37 * i, depth));
    LinearWaveField field(comps, 1.3, depth);
    std::vector<Eigen::Vector3d> points;
    std::vector<double> weights;
    for (int j = 0; j < 25; ++j) {
      points.push_back({0.1 + 0.01 * j, 0.02 * j - 0.25, -0.2 - 0.005 * j});
      weights.push_back(1.0 + 0.1 * j);
    }
    auto mean = WeightedMeanOrbitalVelocity::create(field, points, weights);
    ASSERT_TRUE(mean.is_ok()) << mean.status().message();
    for (double t : {0.0, 1.7, 93.25}) {
      Eigen::Vector3d direct = Eigen::Vector3d::Zero();
      double total = 0.0;
      for (std::size_t j = 0; j < points.size(); ++j) {
        direct += weights[j] * field.orbital_velocity_mps(points[j], t);
        total += weights[j];
      }
      direct /= total;
      const Eigen::Vector3d fast = mean->mean_velocity_mps(t);
      EXPECT_LE((fast - direct).norm(), 1e-12 * direct.norm()) << "t = " << t;
    }
  }
}

TEST(WeightedMeanOrbitalVelocity, RejectsMismatchedOrZeroWeights) {
  LinearWaveField field(three_components(std::nullopt), 0.0);
  EXPECT_FALSE(WeightedMeanOrbitalVelocity::create(field, {{0, 0, -1}}, {1.0, 2.0}).is_ok());
  EXPECT_FALSE(WeightedMeanOrbitalVelocity::create(field, {{0, 0, -1}}, {0.0}).is_ok());
  EXPECT_FALSE(WeightedMeanOrbitalVelocity::create(field, {{0, 0, -1}}, {-1.0}).is_ok());
  EXPECT_FALSE(WeightedMeanOrbitalVelocity::create(field, {}, {}).is_ok());
}

// A blade's strips lie on a line: advancing each component's phase and
// attenuation along it (one complex multiplication per point) gives the
// point-by-point velocity to rounding; across the waterline (the z clamp)
// and in finite depth the point-by-point values themselves.
TEST(LinearWaveField, VelocitiesAlongALineAreThePointByPointValues) {
  for (std::optional<double> depth : {std::optional<double>{}, std::optional<double>{6.0}}) {
    LinearWaveField field(three_components(depth), 1.7, depth);
    for (const auto& [start, step] : {std::pair{Eigen::Vector3d(0.1, 0.0, -0.16), Eigen::Vector3d(0.004, 0.0, -0.003)},
                                      std::pair{Eigen::Vector3d(0.1, 0.0, -0.05), Eigen::Vector3d(-0.01, 0.0, 0.02)}}) {
      const bool exact = depth.has_value() || start.z() + 19 * step.z() > 0;
      std::vector<Eigen::Vector3d> along(20);
      field.orbital_velocities_along_line(start, step, along.size(), 2.3, along.data());
      for (std::size_t j = 0; j < along.size(); ++j) {
        const Eigen::Vector3d direct = field.orbital_velocity_mps(start + static_cast<double>(j) * step, 2.3);
        if (exact) {
          EXPECT_EQ(along[j], direct) << j;
        } else {
          EXPECT_NEAR(along[j].x(), direct.x(), 1e-14) << j;
          EXPECT_NEAR(along[j].z(), direct.z(), 1e-14) << j;
          EXPECT_EQ(along[j].y(), 0.0);
        }
      }
    }
  }
}

}  // namespace
}  // namespace seaprop
