// Air resistance in head wind (engine/resistance/air_resistance.h).
#include <gtest/gtest.h>

#include "engine/resistance/air_resistance.h"

namespace seaprop {
namespace {

TEST(AirResistance, HeadWindMatchesHandValue) {
  // Hand: ½·1.225·0.8·1200·(12 + 10)² = 284 592 N.
  Result<double> r = air_resistance_n({0.8, 1200.0}, 1.225, 12.0, 10.0);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  EXPECT_NEAR(*r, 284592.0, 1e-6);
}

TEST(AirResistance, FollowingWindFasterThanTheShipPushes) {
  // Relative speed 12 − 15 = −3 m/s: −½·1.225·0.8·1200·9 = −5292 N.
  Result<double> r = air_resistance_n({0.8, 1200.0}, 1.225, 12.0, -15.0);
  ASSERT_TRUE(r.is_ok());
  EXPECT_NEAR(*r, -5292.0, 1e-9);
}

TEST(AirResistance, RejectsBadInputNamingTheParameter) {
  EXPECT_NE(air_resistance_n({-0.8, 1200.0}, 1.225, 12.0, 0.0).status().message().find("drag_coefficient_cx"),
            std::string::npos);
  EXPECT_NE(air_resistance_n({0.8, 1200.0}, 0.0, 12.0, 0.0).status().message().find("air_density_kgpm3"),
            std::string::npos);
}

}  // namespace
}  // namespace seaprop
