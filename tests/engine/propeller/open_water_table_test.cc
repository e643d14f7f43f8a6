// OpenWaterTable on the DTC propeller's open-water test (docs/validation/cases.md A:
// el Moctar, Shigunov & Zorn 2012, SVA Potsdam, model scale 1:59.407).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include <gtest/gtest.h>

#include "engine/propeller/open_water_table.h"

namespace seaprop {
namespace {

struct DtcRow {
  double j, kt, ten_kq, eta0;
};

// docs/validation/cases.md A, open-water test, as printed (KT and 10KQ to 3 decimals).
const std::vector<DtcRow>& dtc_rows() {
  static const std::vector<DtcRow> rows = {
      {0.00, 0.509, 0.713, 0.000}, {0.05, 0.492, 0.691, 0.057}, {0.10, 0.472, 0.667, 0.113},
      {0.15, 0.450, 0.640, 0.168}, {0.20, 0.427, 0.613, 0.222}, {0.25, 0.403, 0.584, 0.275},
      {0.30, 0.378, 0.554, 0.326}, {0.35, 0.353, 0.524, 0.375}, {0.40, 0.327, 0.493, 0.423},
      {0.45, 0.302, 0.462, 0.468}, {0.50, 0.276, 0.430, 0.511}, {0.55, 0.250, 0.398, 0.551},
      {0.60, 0.225, 0.366, 0.586}, {0.65, 0.199, 0.333, 0.617}, {0.70, 0.172, 0.299, 0.642},
      {0.75, 0.145, 0.264, 0.657}, {0.80, 0.118, 0.228, 0.656}, {0.85, 0.089, 0.191, 0.630},
      {0.90, 0.058, 0.151, 0.553}, {0.95, 0.026, 0.109, 0.361}, {1.00, -0.009, 0.065, -0.209},
  };
  return rows;
}

std::unique_ptr<OpenWaterTable> dtc_table(OpenWaterTable::OutOfRange policy) {
  std::vector<double> j, kt, kq;
  for (const DtcRow& r : dtc_rows()) {
    j.push_back(r.j);
    kt.push_back(r.kt);
    kq.push_back(r.ten_kq / 10);
  }
  auto table = OpenWaterTable::create(j, kt, kq, policy, "DTC open water");
  EXPECT_TRUE(table.is_ok()) << table.status().message();
  return table.is_ok() ? std::move(table).value() : nullptr;
}

TEST(OpenWaterTable, DtcInterpolantPassesThroughEveryMeasuredPoint) {
  auto table = dtc_table(OpenWaterTable::OutOfRange::kError);
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->size(), 21u);
  for (const DtcRow& r : dtc_rows()) {
    Result<OpenWaterPoint> p = table->at(r.j);
    ASSERT_TRUE(p.is_ok()) << p.status().message();
    EXPECT_NEAR(p->kt, r.kt, 1e-15) << "J = " << r.j;
    EXPECT_NEAR(p->kq, r.ten_kq / 10, 1e-15) << "J = " << r.j;
  }
}

TEST(OpenWaterTable, DtcInterpolantIsMonotoneBetweenPoints) {
  // Both measured columns decrease with J; PCHIP (Fritsch–Carlson) keeps that.
  auto table = dtc_table(OpenWaterTable::OutOfRange::kError);
  ASSERT_NE(table, nullptr);
  OpenWaterPoint previous = *table->at(0.0);
  for (int i = 1; i <= 2000; ++i) {
    const double j = i / 2000.0;
    OpenWaterPoint p = *table->at(j);
    EXPECT_LT(p.kt, previous.kt) << "J = " << j;
    EXPECT_LT(p.kq, previous.kq) << "J = " << j;
    previous = p;
  }
}

TEST(OpenWaterTable, DtcEfficiencyColumnAgreesWithKtAndKqColumns) {
  // Independent consistency check of the three printed columns: η0 = J KT /
  // (2π KQ) from the curve versus the printed η0, within 0.002. Where the
  // rounding of the printed KT and 10KQ (±0.0005) alone moves η0 by more
  // than that (small KT or KQ near J = 1), the tolerance is the propagated
  // rounding: |η0|·(0.0005/|KT| + 0.00005/KQ) + 0.0005 (η0's own rounding).
  auto table = dtc_table(OpenWaterTable::OutOfRange::kError);
  ASSERT_NE(table, nullptr);
  for (const DtcRow& r : dtc_rows()) {
    Result<double> eta = table->efficiency(r.j);
    ASSERT_TRUE(eta.is_ok()) << eta.status().message();
    const double kq = r.ten_kq / 10;
    const double rounding =
        r.kt == 0 ? 0 : std::abs(*eta) * (0.0005 / std::abs(r.kt) + 0.00005 / kq) + 0.0005;
    const double difference = *eta - r.eta0;
    if (std::abs(difference) > 0.002) {
      std::cout << "J " << r.j << ": eta0 from KT, KQ = " << *eta << ", printed " << r.eta0
                << ", difference " << difference << " > 0.002; tolerance = propagated"
                << " rounding of the printed KT/10KQ (±" << rounding << ")\n";
    }
    EXPECT_NEAR(*eta, r.eta0, std::max(0.002, rounding)) << "J = " << r.j;
  }
}

TEST(OpenWaterTable, OutOfRangeAdvanceRatioIsAnErrorNamingJAndTheRange) {
  auto table = dtc_table(OpenWaterTable::OutOfRange::kError);
  ASSERT_NE(table, nullptr);
  for (double j : {-0.05, 1.05}) {
    Result<OpenWaterPoint> p = table->at(j);
    ASSERT_FALSE(p.is_ok());
    EXPECT_EQ(p.status().code(), StatusCode::kOutOfRange);
    EXPECT_NE(p.status().message().find("J = " + std::string(j < 0 ? "-0.05" : "1.05")),
              std::string::npos)
        << p.status().message();
    EXPECT_NE(p.status().message().find("[0, 1]"), std::string::npos) << p.status().message();
  }
  EXPECT_EQ(table->at(std::nan("")).status().code(), StatusCode::kInvalidArgument);
}

TEST(OpenWaterTable, LinearPolicyExtrapolatesAlongTheEndSlopes) {
  // End slopes by the three-point rule of Fritsch & Carlson as in SciPy's
  // pchip, hand-computed from the table: at J = 1, KT' = (3·0.05·(−0.7) −
  // 0.05·(−0.64))/0.1 = −0.73 and KQ' = −0.09; at J = 0, KT' = −0.31.
  // So KT(1.05) = −0.009 − 0.73·0.05 = −0.0455, KQ(1.05) = 0.0065 − 0.0045
  // = 0.0020, KT(−0.05) = 0.509 + 0.31·0.05 = 0.5245.
  auto table = dtc_table(OpenWaterTable::OutOfRange::kLinear);
  ASSERT_NE(table, nullptr);
  EXPECT_NEAR(table->at(1.05)->kt, -0.0455, 1e-12);
  EXPECT_NEAR(table->at(1.05)->kq, 0.0020, 1e-12);
  EXPECT_NEAR(table->at(-0.05)->kt, 0.5245, 1e-12);
  // Linear: equal steps beyond the end give equal increments.
  EXPECT_NEAR(table->at(1.10)->kt - table->at(1.05)->kt, table->at(1.05)->kt - table->at(1.0)->kt,
              1e-12);
  // The range stays the measured one: the thrust identity does not extrapolate.
  EXPECT_EQ(table->max_advance_ratio(), 1.0);
  EXPECT_EQ(table->advance_ratio_for_kt(-0.03).status().code(), StatusCode::kOutOfRange);
}

TEST(OpenWaterTable, ThrustIdentityRoundTripsAtManyAdvanceRatios) {
  auto table = dtc_table(OpenWaterTable::OutOfRange::kError);
  ASSERT_NE(table, nullptr);
  for (int i = 0; i <= 100; ++i) {
    const double j = i / 100.0;
    Result<double> back = table->advance_ratio_for_kt(table->at(j)->kt);
    ASSERT_TRUE(back.is_ok()) << back.status().message();
    EXPECT_NEAR(*back, j, 1e-10);
  }
  Result<double> too_high = table->advance_ratio_for_kt(0.6);
  ASSERT_FALSE(too_high.is_ok());
  EXPECT_EQ(too_high.status().code(), StatusCode::kOutOfRange);
  EXPECT_NE(too_high.status().message().find("kt = 0.6"), std::string::npos);
  EXPECT_NE(too_high.status().message().find("[-0.009, 0.509]"), std::string::npos)
      << too_high.status().message();
  EXPECT_EQ(table->advance_ratio_for_kt(-0.02).status().code(), StatusCode::kOutOfRange);
}

TEST(OpenWaterTable, ThesisCalmWaterThrustPutsTheDtcPropellerNearJ050) {
  // docs/validation/cases.md B1: T 14.126 N (Table 11), ρ 998.8 kg/m³, n 11.5 rev/s,
  // D 0.140 m → KT = T/(ρ n² D⁴) (thesis Eq. 38) ≈ 0.278, J ≈ 0.50, effective
  // wake near 0.22 at V = 0.139·sqrt(g·5.577 m) = 1.02796 m/s.
  const double kt = 14.126 / (998.8 * 11.5 * 11.5 * std::pow(0.140, 4));
  EXPECT_NEAR(kt, 0.278, 0.0005);
  auto table = dtc_table(OpenWaterTable::OutOfRange::kError);
  ASSERT_NE(table, nullptr);
  Result<double> j = table->advance_ratio_for_kt(kt);
  ASSERT_TRUE(j.is_ok()) << j.status().message();
  // Linear interpolation between (0.45, 0.302) and (0.50, 0.276) gives
  // 0.4954; the monotone cubic differs by curvature only.
  EXPECT_NEAR(*j, 0.4954, 0.002);
  const double wake = 1 - *j * 11.5 * 0.140 / 1.02796;
  std::cout << "B1: KT " << kt << " -> J " << *j << ", effective wake " << wake << "\n";
  EXPECT_NEAR(wake, 0.22, 0.02);
}

TEST(OpenWaterTable, InvalidColumnsAreRejectedNamingFieldAndIndex) {
  using P = OpenWaterTable::OutOfRange;
  const std::vector<double> j = {0.0, 0.1, 0.25, 0.2, 0.3};
  const std::vector<double> kt = {0.5, 0.45, 0.4, 0.35, 0.3};
  const std::vector<double> kq = {0.07, 0.065, 0.06, 0.055, 0.05};
  auto not_increasing = OpenWaterTable::create(j, kt, kq, P::kError);
  ASSERT_FALSE(not_increasing.is_ok());
  EXPECT_EQ(not_increasing.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(not_increasing.status().message().find(
                "advance_ratio[3]: must be strictly increasing, got 0.2 after 0.25"),
            std::string::npos)
      << not_increasing.status().message();

  const std::vector<double> good_j = {0.0, 0.1, 0.2, 0.3, 0.4};
  auto message = [&](std::vector<double> a, std::vector<double> b, std::vector<double> c) {
    auto r = OpenWaterTable::create(std::move(a), std::move(b), std::move(c), P::kError);
    EXPECT_FALSE(r.is_ok());
    return r.status().message();
  };
  EXPECT_NE(message(good_j, {0.5, 0.4}, kq).find("same length"), std::string::npos);
  EXPECT_NE(message({0, 0.1, 0.2}, {0.5, 0.4, 0.3}, {0.07, 0.06, 0.05}).find("at least 4"),
            std::string::npos);
  EXPECT_NE(message(good_j, {0.5, std::nan(""), 0.4, 0.35, 0.3}, kq).find("kt[1]: must be finite"),
            std::string::npos);
  EXPECT_NE(message(good_j, kt, {0.07, 0.065, 0.0, 0.055, 0.05}).find("kq[2]: must be > 0"),
            std::string::npos);
  EXPECT_NE(message({-0.1, 0.1, 0.2, 0.3, 0.4}, kt, kq).find("advance_ratio[0]: must be >= 0"),
            std::string::npos);
  // A non-thrusting point may have any torque (e.g. turbining beyond J(KT = 0)).
  EXPECT_TRUE(OpenWaterTable::create(good_j, {0.3, 0.2, 0.1, 0.0, -0.1},
                                     {0.04, 0.03, 0.02, 0.01, -0.005}, P::kError)
                  .is_ok());
}

// The DTC table's J column is evenly spaced (0.05, as parsed decimals), so
// the interval is found by division; it must be the one bisection finds at
// every node, just beside it and between nodes, and so give the same values
// as a table whose column is not even (one node moved by 1e-9).
TEST(OpenWaterTable, EvenColumnLookupAgreesWithBisection) {
  std::vector<double> j, kt, kq;
  for (const DtcRow& r : dtc_rows()) {
    j.push_back(r.j);
    kt.push_back(r.kt);
    kq.push_back(r.ten_kq / 10);
  }
  const Pchip even(j, kt);
  auto shifted = j;
  shifted[7] += 1e-9;  // still within half a step: walked, not bisected; a far move is bisected
  auto far = j;
  far[7] += 0.03;
  const Pchip moved(shifted, kt), bisected(far, kt);
  for (int k = -10; k <= 2010; ++k) {
    const double x = k * 0.0005;
    for (double v : {x, std::nextafter(x, -1.0), std::nextafter(x, 2.0)}) {
      auto expected = [&](const std::vector<double>& xs) {
        auto it = std::upper_bound(xs.begin(), xs.end(), v);
        const std::size_t i = it == xs.begin() ? 0 : static_cast<std::size_t>(it - xs.begin()) - 1;
        return std::min(i, xs.size() - 2);
      };
      EXPECT_EQ(even.interval(v), expected(j)) << v;
      EXPECT_EQ(moved.interval(v), expected(shifted)) << v;
      EXPECT_EQ(bisected.interval(v), expected(far)) << v;
    }
  }
  auto table = dtc_table(OpenWaterTable::OutOfRange::kError);
  ASSERT_NE(table, nullptr);
  const Pchip kq_curve(j, kq);
  for (int k = 0; k <= 1000; ++k) {
    auto p = table->at(k * 0.001);
    ASSERT_TRUE(p.is_ok());
    EXPECT_EQ(p->kt, even(k * 0.001));
    EXPECT_EQ(p->kq, kq_curve(k * 0.001));
  }
}

}  // namespace
}  // namespace seaprop
