// ITTC-57 friction line, ITTC-78 allowances and scaling (engine/resistance/ittc.h).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/resistance/ittc.h"

namespace seaprop {
namespace {

// DTC resistance test at SVA, el Moctar, Shigunov & Zorn (2012), Ship
// Technology Research 59(3), as tabulated in docs/validation/cases.md section A:
// Re·1e-6 and CF·1e3 columns.
struct DtcRow {
  double re_millions, cf_thousandths;
};
constexpr DtcRow kDtcRows[] = {{7.319, 3.170}, {7.681, 3.142}, {8.054, 3.116},
                               {8.415, 3.092}, {8.783, 3.069}, {9.145, 3.047}};

TEST(Ittc57Friction, MatchesTheDtcTableCfColumnWithinPointTwoPercent) {
  for (const DtcRow& row : kDtcRows) {
    Result<double> cf = friction_coefficient_ittc57(row.re_millions * 1e6);
    ASSERT_TRUE(cf.is_ok()) << cf.status().message();
    EXPECT_NEAR(*cf * 1e3, row.cf_thousandths, 0.002 * row.cf_thousandths) << "Re = " << row.re_millions << "e6";
  }
}

TEST(Ittc57Friction, RejectsReynoldsNumbersWhereTheLineIsUndefined) {
  for (double re : {0.0, -1e6, 100.0, std::nan("")}) {
    Result<double> cf = friction_coefficient_ittc57(re);
    ASSERT_FALSE(cf.is_ok());
    EXPECT_NE(cf.status().message().find("reynolds"), std::string::npos) << cf.status().message();
  }
}

TEST(Ittc78Allowances, RoughnessAndAirAllowancesMatchHandValues) {
  // Hand: ΔCF = [105 (150e-6/355)^(1/3) − 0.64]e-3 = 1.47911e-4 (L = 355 m, the DTC ship).
  Result<double> dcf = roughness_allowance_ittc78(355.0);
  ASSERT_TRUE(dcf.is_ok());
  EXPECT_NEAR(*dcf, 1.47911e-4, 1e-8);
  // Hand: CAA = 0.001 · 1000/22032 = 4.5388e-5.
  Result<double> caa = air_resistance_allowance_ittc78(1000.0, 22032.0);
  ASSERT_TRUE(caa.is_ok());
  EXPECT_NEAR(*caa, 4.5388e-5, 1e-9);
  EXPECT_FALSE(roughness_allowance_ittc78(-1.0).is_ok());
  EXPECT_FALSE(air_resistance_allowance_ittc78(1.0, 0.0).is_ok());
}

const ScaleConditions kDtcModel{59.407, 5.976, 6.243, 998.8, 1.090e-6};  // docs/validation/cases.md A
const ScaleConditions kDtcShip{1.0, 355.0, 22032.0, 1025.0, 1.1892e-6};  // full scale, sea water

TEST(Ittc78Scaling, DtcModelPointToFullScaleMatchesHandComputation) {
  // Hand computation (independent script), first DTC row, k = 0.094, AT = 1000 m²:
  //   CTM = 20.34/(½·998.8·1.335²·6.243) = 3.66055e-3 (the table prints 3.661)
  //   CFM = 3.16950e-3, CR = CTM − 1.094 CFM = 1.93116e-4 (table CW·1e4 = 1.932)
  //   VS = 1.335 √(355/5.976) = 10.2894 m/s, CFS = 1.33784e-3
  //   CTS = 1.094 CFS + CR + ΔCF(1.47911e-4) + CAA(4.5388e-5) = 1.85001e-3
  //   RS = ½·1025·VS²·22032·CTS = 2.21158e6 N
  Result<ScaledResistance> r =
      scale_resistance_ittc78(1.335, 20.34, kDtcModel, kDtcShip, {0.094, kIttcHullRoughness_m, 1000.0});
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  EXPECT_NEAR(r->ct_from, 3.66055e-3, 1e-8);
  EXPECT_NEAR(r->cr, 1.93116e-4, 1e-8);
  EXPECT_NEAR(r->speed_mps, 10.2894, 1e-4);
  EXPECT_NEAR(r->cf_to, 1.33784e-3, 1e-8);
  EXPECT_NEAR(r->ct_to, 1.85001e-3, 1e-8);
  EXPECT_NEAR(r->resistance_n, 2.21158e6, 10.0);
}

TEST(Ittc78Scaling, ModelToShipAndBackIsTheIdentity) {
  const Ittc78Options o{0.094, kIttcHullRoughness_m, 1000.0};
  Result<ScaledResistance> up = scale_resistance_ittc78(1.5, 25.0, kDtcModel, kDtcShip, o);
  ASSERT_TRUE(up.is_ok());
  Result<ScaledResistance> down = scale_resistance_ittc78(up->speed_mps, up->resistance_n, kDtcShip, kDtcModel, o);
  ASSERT_TRUE(down.is_ok());
  EXPECT_NEAR(down->speed_mps, 1.5, 1e-12);
  EXPECT_NEAR(down->resistance_n, 25.0, 1e-9);
}

TEST(Ittc78Scaling, RejectsScalesThatDescribeDifferentShips) {
  ScaleConditions wrong = kDtcShip;
  wrong.length_m = 300.0;
  Result<ScaledResistance> r = scale_resistance_ittc78(1.335, 20.34, kDtcModel, wrong, {0.094});
  ASSERT_FALSE(r.is_ok());
  EXPECT_NE(r.status().message().find("length_m x scale_ratio"), std::string::npos) << r.status().message();
}

TEST(Ittc78WakeScaling, DtcModelWakeToFullScaleMatchesHandComputation) {
  // DTC propulsion test, first row: t = 0.081, wT = 0.264 (docs/validation/cases.md A).
  // Hand: wTS = 0.121 + (0.264 − 0.121)·(1.094·1.33784e-3 + 1.47911e-4)/(1.094·3.16950e-3) = 0.187460
  Result<double> w = scale_wake_ittc78(0.264, 0.081, 1.335, kDtcModel, kDtcShip, {0.094});
  ASSERT_TRUE(w.is_ok()) << w.status().message();
  EXPECT_NEAR(*w, 0.187460, 1e-5);
}

TEST(Ittc78WakeScaling, BetweenModelScalesUsesNoRoughnessAllowance) {
  // 1:59.407 → 1:63.65 in the same water: only the CF ratio acts (ΔCF = 0).
  const ScaleConditions thesis_model{63.65, 5.577, 5.438, 998.8, 1.090e-6};
  Result<double> w = scale_wake_ittc78(0.264, 0.081, 1.335, kDtcModel, thesis_model, {0.094});
  ASSERT_TRUE(w.is_ok()) << w.status().message();
  const double v_to = 1.335 * std::sqrt(5.577 / 5.976);
  const double cf_from = 0.075 / std::pow(std::log10(1.335 * 5.976 / 1.090e-6) - 2, 2);
  const double cf_to = 0.075 / std::pow(std::log10(v_to * 5.577 / 1.090e-6) - 2, 2);
  EXPECT_NEAR(*w, 0.121 + 0.143 * cf_to / cf_from, 1e-12);
  EXPECT_GT(*w, 0.264);  // the smaller model has the thicker boundary layer
}

}  // namespace
}  // namespace seaprop
