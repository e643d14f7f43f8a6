// Nominal wake field (docs/engine.md §5.2): shapes and the scaling to the
// effective wake fraction.
#include "engine/propeller/wake_field.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/common/constants.h"

namespace seaprop {
namespace {

// A polar grid with area weights r dr dθ between r/R = 0.2 and 1.
void disk_grid(std::vector<double>& r, std::vector<double>& theta, std::vector<double>& weight) {
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 72; ++j) {
      r.push_back(0.2 + 0.8 * (i + 0.5) / 40);
      theta.push_back(kTwoPi * (j + 0.5) / 72);
      weight.push_back(r.back());
    }
}

TEST(NominalWakeField, ScaledSingleScrewShapeHasTheEffectiveWakeAsItsMean) {
  auto wake = NominalWakeField::single_screw({0.3, 0.1}, 0.5);
  std::vector<double> r, theta, weight;
  disk_grid(r, theta, weight);
  wake.scale_to_mean(0.264, r, theta, weight);
  double sum = 0, total = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    sum += weight[i] * wake.wake_fraction(r[i], theta[i]);
    total += weight[i];
  }
  EXPECT_NEAR(sum / total, 0.264, 1e-14);
  // cos θ term: more wake at the top (θ = 0) than at the bottom (θ = π), and
  // the radial decay (r/R)^−0.5: more wake near the hub.
  EXPECT_GT(wake.wake_fraction(0.7, 0.0), wake.wake_fraction(0.7, kPi));
  EXPECT_NEAR(wake.wake_fraction(0.25, 1.0) / wake.wake_fraction(1.0, 1.0), 2.0, 1e-12);
}

TEST(NominalWakeField, TableIsBilinearAndPeriodicInAngle) {
  auto table = NominalWakeField::table({0.2, 1.0}, {0, 90, 180, 270}, {0.4, 0.2, 0.0, 0.2, 0.2, 0.1, 0.0, 0.1});
  ASSERT_TRUE(table.is_ok()) << table.status().message();
  auto wake = *table;
  std::vector<double> r{0.6}, theta{0.0}, weight{1.0};
  wake.scale_to_mean(0.3, r, theta, weight);  // scale = 0.3 / 0.3 = 1
  EXPECT_NEAR(wake.wake_fraction(0.6, 0.0), 0.3, 1e-15);              // midway between 0.4 and 0.2
  EXPECT_NEAR(wake.wake_fraction(0.2, kPi / 4), 0.3, 1e-15);          // midway between 0° and 90°
  EXPECT_NEAR(wake.wake_fraction(0.2, 7 * kPi / 4), 0.3, 1e-15);      // between 270° and 360° = 0°
  EXPECT_NEAR(wake.wake_fraction(0.2, -kPi / 4), 0.3, 1e-15);
  EXPECT_FALSE(NominalWakeField::table({0.2, 1.0}, {0, 90}, {0.1, 0.2, 0.3}).is_ok());
}

// Evenly spaced axes find their cell by division; the same table with one
// angle moved by 1e-9 rad (so bisection is used) must agree everywhere,
// nodes and wrap-around included, to that perturbation's size.
TEST(NominalWakeField, EvenTableLookupAgreesWithBisection) {
  std::vector<double> radii, angles, values, shifted_angles;
  for (int i = 0; i < 5; ++i) radii.push_back(0.2 + 0.2 * i);
  for (int j = 0; j < 36; ++j) angles.push_back(10.0 * j);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 36; ++j) values.push_back(0.1 + 0.05 * i + 0.2 * std::cos(kTwoPi * j / 36.0 * 3));
  shifted_angles = angles;
  shifted_angles[17] += 1e-9 * 180.0 / kPi;
  auto even = NominalWakeField::table(radii, angles, values);
  auto uneven = NominalWakeField::table(radii, shifted_angles, values);
  ASSERT_TRUE(even.is_ok() && uneven.is_ok());
  std::vector<double> r{0.6}, theta{0.3}, weight{1.0};
  even->scale_to_mean(0.2, r, theta, weight);
  uneven->scale_to_mean(0.2, r, theta, weight);
  for (int k = -400; k <= 800; ++k) {
    const double t = k * kPi / 180.0;  // every degree: the nodes and between them, over three turns
    for (double rr : {0.1, 0.2, 0.37, 0.6, 1.0, 1.2}) {
      EXPECT_NEAR(even->wake_fraction(rr, t), uneven->wake_fraction(rr, t), 1e-7) << rr << " " << k;
    }
  }
}

TEST(NominalWakeField, UnscaledFieldHasNoWake) {
  EXPECT_EQ(NominalWakeField::uniform().wake_fraction(0.5, 0.3), 0.0);
}

// A blade's strips read the wake at fixed radii: with the radius part found
// once the values are wake_fraction()'s bit for bit, for every shape.
TEST(NominalWakeField, WakeAlongABladeIsThePointValueBitForBit) {
  std::vector<double> radii{0.2, 0.45, 0.6, 1.0}, angles, values;
  for (int j = 0; j < 36; ++j) angles.push_back(10.0 * j);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 36; ++j) values.push_back(0.1 + 0.05 * i + 0.2 * std::cos(kTwoPi * j / 36.0 * 3));
  std::vector<NominalWakeField> fields{NominalWakeField::uniform(), NominalWakeField::single_screw({0.3, 0.1}, 0.5),
                                      *NominalWakeField::table(radii, angles, values)};
  const std::vector<double> strips{0.1, 0.2, 0.33, 0.45, 0.71, 0.99, 1.0, 1.1};
  std::vector<double> r{0.6}, theta{0.3}, weight{1.0};
  for (auto& field : fields) {
    field.scale_to_mean(0.25, r, theta, weight);
    const auto cells = field.radial_cells(strips);
    std::vector<double> out(strips.size());
    for (int k = -40; k <= 80; ++k) {
      const double t = k * kPi / 18.0 + 0.01;
      field.wake_fractions(cells, t, out.data());
      for (std::size_t j = 0; j < strips.size(); ++j) EXPECT_EQ(out[j], field.wake_fraction(strips[j], t)) << j << " " << k;
    }
  }
}

}  // namespace
}  // namespace seaprop
