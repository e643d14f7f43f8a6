// Ittc57Resistance: CT = (1+k)CF + CW + CA (engine/resistance/ittc57_resistance.h).
#include <gtest/gtest.h>

#include "engine/resistance/ittc57_resistance.h"

namespace seaprop {
namespace {

FluidProperties sva_tank() {
  FluidProperties f;
  f.water_density_kgpm3 = 998.8;  // DTC resistance test (docs/validation/cases.md A)
  f.kinematic_viscosity_m2ps = 1.090e-6;
  return f;
}

TEST(Ittc57Resistance, ReproducesTheDtcMeasuredResistanceFromItsOwnCoefficients) {
  // el Moctar et al. (2012), DTC row vM = 1.335 m/s: CW·1e4 = 1.932, k = 0.094,
  // S = 6.243 m², Lpp 5.976 m; measured RT = 20.34 N, CT·1e3 = 3.661.
  Result<Ittc57Resistance> m = Ittc57Resistance::create({5.976, 6.243, 0.094, 1.932e-4, 0.0, "DTC row 1"}, sva_tank());
  ASSERT_TRUE(m.is_ok()) << m.status().message();
  EXPECT_NEAR(*m->total_coefficient(1.335), 3.661e-3, 0.002 * 3.661e-3);
  EXPECT_NEAR(*m->towed_resistance_n(1.335), 20.34, 0.002 * 20.34);
}

TEST(Ittc57Resistance, CorrelationAllowanceAddsItsShareOfTheDynamicPressure) {
  Result<Ittc57Resistance> a = Ittc57Resistance::create({5.976, 6.243, 0.094, 1.932e-4, 0.0, ""}, sva_tank());
  Result<Ittc57Resistance> b = Ittc57Resistance::create({5.976, 6.243, 0.094, 1.932e-4, 2e-4, ""}, sva_tank());
  ASSERT_TRUE(a.is_ok() && b.is_ok());
  // ½·998.8·1.5²·6.243·2e-4 = 1.402989 N
  EXPECT_NEAR(*b->towed_resistance_n(1.5) - *a->towed_resistance_n(1.5), 1.402989, 1e-6);
}

TEST(Ittc57Resistance, RejectsBadSpecNamingTheField) {
  Result<Ittc57Resistance> m = Ittc57Resistance::create({5.976, 0.0, 0.094, 1.932e-4, 0.0, ""}, sva_tank());
  ASSERT_FALSE(m.is_ok());
  EXPECT_NE(m.status().message().find("wetted_surface_m2"), std::string::npos);
}

}  // namespace
}  // namespace seaprop
