// Wageningen B-series open-water curve: the polynomial, its embedded
// coefficients, the Reynolds correction, validity ranges, and the rule that
// picks the 14 000 TEU ship's propeller from the thesis's open-water point.
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/common/constants.h"
#include "engine/propeller/bseries_coefficients.h"
#include "engine/propeller/bseries_open_water.h"

namespace seaprop {
namespace {

std::unique_ptr<BSeriesOpenWater> make(const BSeriesParameters& p) {
  auto curve = BSeriesOpenWater::create(p);
  EXPECT_TRUE(curve.is_ok()) << curve.status().message();
  return curve.is_ok() ? std::move(curve).value() : nullptr;
}

TEST(BSeriesOpenWater, B4_70_AtPitchRatio1_MatchesPublishedCheckValue) {
  // docs/reference_formulas.md check value: B4-70, P/D 1.0, J 0.5 → KT 0.27103, 10KQ 0.43433.
  auto b = make({.blade_count = 4, .pitch_ratio = 1.0, .expanded_area_ratio = 0.70});
  ASSERT_NE(b, nullptr);
  Result<OpenWaterPoint> k = b->at(0.5);
  ASSERT_TRUE(k.is_ok()) << k.status().message();
  EXPECT_NEAR(k->kt, 0.27103, 5e-5);
  EXPECT_NEAR(10 * k->kq, 0.43433, 5e-5);
}

struct CsvRow {
  double c;
  int s, t, u, v;
};

std::vector<CsvRow> read_coefficients(const std::string& name) {
  std::ifstream in(std::string(SEAPROP_DATA_DIR) + "/bseries/" + name);
  EXPECT_TRUE(in.good()) << "cannot open " << name;
  std::vector<CsvRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("C,", 0) == 0) continue;
    std::istringstream fields(line);
    CsvRow r{};
    char comma = 0;
    fields >> r.c >> comma >> r.s >> comma >> r.t >> comma >> r.u >> comma >> r.v;
    EXPECT_FALSE(fields.fail()) << name << ": cannot parse '" << line << "'";
    rows.push_back(r);
  }
  return rows;
}

void expect_terms_equal(std::span<const BSeriesTerm> embedded, const std::string& csv) {
  const std::vector<CsvRow> rows = read_coefficients(csv);
  ASSERT_EQ(embedded.size(), rows.size()) << csv;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(csv + " row " + std::to_string(i));
    EXPECT_EQ(embedded[i].c, rows[i].c);  // same decimal text → same double
    EXPECT_EQ(embedded[i].s, rows[i].s);
    EXPECT_EQ(embedded[i].t, rows[i].t);
    EXPECT_EQ(embedded[i].u, rows[i].u);
    EXPECT_EQ(embedded[i].v, rows[i].v);
  }
}

TEST(BSeriesCoefficients, EmbeddedTermsEqualTheSharedCsvFilesRowByRow) {
  EXPECT_EQ(bseries_kt_terms().size(), 39u);  // Oosterveld & van Oossanen 1975
  EXPECT_EQ(bseries_kq_terms().size(), 47u);
  expect_terms_equal(bseries_kt_terms(), "kt.csv");
  expect_terms_equal(bseries_kq_terms(), "kq.csv");
}

TEST(BSeriesReynoldsCorrection, AtReferenceReynoldsNumberIsNegligibleButNotZero) {
  // L = log10(2e6) − 0.301 = 6.00003 (not 0): the fitted ΔKT, ΔKQ nearly
  // vanish at the polynomial's own Rn. Hand evaluation of the
  // docs/reference_formulas.md polynomials for B4-70, P/D 1, J 0.5:
  // ΔKT = −7.0264e-5, ΔKQ = −3.8225e-6 (0.03 % of KT, 0.01 % of KQ).
  const BSeriesReynoldsCorrection d = bseries_reynolds_correction(4, 1.0, 0.70, 0.5, 2e6);
  std::cout << "Rn 2e6: L = " << std::log10(2e6) - 0.301 << ", dKT = " << d.delta_kt
            << ", dKQ = " << d.delta_kq << "\n";
  EXPECT_NEAR(d.delta_kt, -7.0264e-5, 1e-8);
  EXPECT_NEAR(d.delta_kq, -3.8225e-6, 1e-9);
  EXPECT_LT(std::abs(d.delta_kt), 1e-3 * 0.27103);
  EXPECT_LT(std::abs(d.delta_kq), 1e-3 * 0.043433);
}

TEST(BSeriesReynoldsCorrection, AtFullScaleRaisesThrustAndLowersTorque) {
  // Expected signs: a higher Rn lowers the section drag, which raises KT and
  // lowers KQ (ITTC 1978 performance prediction method, ΔKT = −ΔCD·0.3·(P/D)
  // ·cz/D, ΔKQ = ΔCD·0.25·cz/D with ΔCD = CD,model − CD,ship > 0).
  // Hand evaluation for B4-70, P/D 1, J 0.5, Rn 3e7 (L = 7.17612):
  // ΔKT = +4.8335e-4, ΔKQ = −1.24603e-3.
  const BSeriesReynoldsCorrection d = bseries_reynolds_correction(4, 1.0, 0.70, 0.5, 3e7);
  EXPECT_NEAR(d.delta_kt, 4.8335e-4, 1e-8);
  EXPECT_NEAR(d.delta_kq, -1.24603e-3, 1e-8);

  auto model = make({.blade_count = 4, .pitch_ratio = 1.0, .expanded_area_ratio = 0.70});
  auto ship = make({.blade_count = 4, .pitch_ratio = 1.0, .expanded_area_ratio = 0.70,
                    .reynolds_number_075 = 3e7});
  ASSERT_NE(model, nullptr);
  ASSERT_NE(ship, nullptr);
  EXPECT_NEAR(ship->at(0.5)->kt - model->at(0.5)->kt, d.delta_kt, 1e-15);
  EXPECT_NEAR(ship->at(0.5)->kq - model->at(0.5)->kq, d.delta_kq, 1e-15);
  EXPECT_GT(*ship->efficiency(0.5), *model->efficiency(0.5));
}

TEST(BSeriesOpenWater, BelowReferenceReynoldsNumberTheCurveIsUncorrected) {
  auto plain = make({.blade_count = 4, .pitch_ratio = 1.0, .expanded_area_ratio = 0.70});
  auto low = make({.blade_count = 4, .pitch_ratio = 1.0, .expanded_area_ratio = 0.70,
                   .reynolds_number_075 = 5e5});
  ASSERT_NE(low, nullptr);
  EXPECT_EQ(low->at(0.5)->kt, plain->at(0.5)->kt);
  EXPECT_EQ(low->at(0.5)->kq, plain->at(0.5)->kq);
}

TEST(BSeriesOpenWater, RangeEndsWhereThrustVanishes) {
  auto b = make({.blade_count = 4, .pitch_ratio = 1.0, .expanded_area_ratio = 0.70});
  ASSERT_NE(b, nullptr);
  const double j_max = b->max_advance_ratio();
  EXPECT_EQ(b->min_advance_ratio(), 0.0);
  // A P/D 1 propeller stops thrusting a little below J = P/D (slip).
  EXPECT_GT(j_max, 0.9);
  EXPECT_LT(j_max, 1.2);
  EXPECT_NEAR(b->at(j_max)->kt, 0.0, 1e-12);
  EXPECT_GT(b->at(j_max - 0.01)->kt, 0.0);
  Result<OpenWaterPoint> beyond = b->at(j_max + 0.01);
  ASSERT_FALSE(beyond.is_ok());
  EXPECT_EQ(beyond.status().code(), StatusCode::kOutOfRange);
  EXPECT_NE(beyond.status().message().find("advance ratio J"), std::string::npos);
  EXPECT_EQ(b->at(-0.01).status().code(), StatusCode::kOutOfRange);
}

TEST(BSeriesOpenWater, ParametersOutsideTheSeriesAreRejectedByName) {
  struct Case {
    BSeriesParameters p;
    const char* name;
  };
  const Case cases[] = {
      {{.blade_count = 8, .pitch_ratio = 1.0, .expanded_area_ratio = 0.7}, "blade_count"},
      {{.blade_count = 1, .pitch_ratio = 1.0, .expanded_area_ratio = 0.7}, "blade_count"},
      {{.blade_count = 4, .pitch_ratio = 1.5, .expanded_area_ratio = 0.7}, "pitch_ratio"},
      {{.blade_count = 4, .pitch_ratio = 0.4, .expanded_area_ratio = 0.7}, "pitch_ratio"},
      {{.blade_count = 4, .pitch_ratio = 1.0, .expanded_area_ratio = 0.25}, "expanded_area_ratio"},
      {{.blade_count = 4, .pitch_ratio = 1.0, .expanded_area_ratio = 1.1}, "expanded_area_ratio"},
      {{.blade_count = 4, .pitch_ratio = std::nan(""), .expanded_area_ratio = 0.7}, "pitch_ratio"},
      {{.blade_count = 4, .pitch_ratio = 1.0, .expanded_area_ratio = 0.7,
        .reynolds_number_075 = -1.0},
       "reynolds_number_075"},
  };
  for (const Case& c : cases) {
    auto r = BSeriesOpenWater::create(c.p);
    ASSERT_FALSE(r.is_ok()) << c.name;
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(r.status().message().find(c.name), std::string::npos) << r.status().message();
  }
}

TEST(BSeriesReynoldsNumber, UsesTheSeriesChordAndTheRelativeVelocityAt075R) {
  // D 1 m, z 4, AE/A0 0.5, n 10 rev/s, VA 3 m/s, ν 1e-6:
  // c0.75 = 2.073·0.5·1/4 = 0.259125 m; Vr = sqrt(3² + (0.75π·10)²) = 23.75216 m/s;
  // Rn = 0.259125·23.75216/1e-6 = 6.15478e6 (hand computation).
  Result<double> rn = reynolds_number_075(1.0, 4, 0.5, 10.0, 3.0, 1e-6);
  ASSERT_TRUE(rn.is_ok()) << rn.status().message();
  EXPECT_NEAR(*rn, 6.15478e6, 10.0);
  // With a given chord of 0.05 m: 0.05·23.75216/1e-6 = 1.187608e6.
  EXPECT_NEAR(*reynolds_number_075(1.0, 4, 0.5, 10.0, 3.0, 1e-6, 0.05), 1.187608e6, 1.0);
  Result<double> bad = reynolds_number_075(1.0, 4, 0.5, 10.0, 3.0, 0.0);
  ASSERT_FALSE(bad.is_ok());
  EXPECT_NE(bad.status().message().find("kinematic_viscosity_m2ps"), std::string::npos);
}

TEST(BSeriesPitchRule, B5_43ThroughThesisVerificationPointHasPitchRatioNear095) {
  // Thesis Table 2 (fine grid): J 0.7, KT 0.1708, KQ 0.0286; z 5, AE/A0 0.43
  // (Table 1). docs/validation/cases.md C: such a B5-43 has P/D ≈ 0.95 and is about
  // 6 % less efficient at J 0.62 than the thesis's η0 0.651 (Table 8).
  constexpr double kJ0 = 0.7, kKt0 = 0.1708, kKq0Thesis = 0.0286;
  constexpr double kJRss = 0.62, kEta0Thesis = 0.651;
  Result<double> pd = bseries_pitch_ratio_for_kt(5, 0.43, kJ0, kKt0);
  ASSERT_TRUE(pd.is_ok()) << pd.status().message();
  EXPECT_NEAR(*pd, 0.95, 0.005);

  auto b = make({.blade_count = 5, .pitch_ratio = *pd, .expanded_area_ratio = 0.43});
  ASSERT_NE(b, nullptr);
  EXPECT_NEAR(b->at(kJ0)->kt, kKt0, 1e-10);
  const double kq0 = b->at(kJ0)->kq;
  const double eta_at_j0 = *b->efficiency(kJ0);
  const double eta_rss = *b->efficiency(kJRss);
  const double thesis_eta_at_j0 = kJ0 * kKt0 / (kTwoPi * kKq0Thesis);
  const double deficit = 1 - eta_rss / kEta0Thesis;
  std::cout << "B5-43 through (J 0.7, KT 0.1708): P/D = " << *pd << "\n"
            << "  J 0.70: KT " << b->at(kJ0)->kt << ", KQ " << kq0 << " (thesis 0.0286, "
            << 100 * (kq0 / kKq0Thesis - 1) << " %), eta0 " << eta_at_j0 << " (thesis point "
            << thesis_eta_at_j0 << ")\n"
            << "  J 0.62: KT " << b->at(kJRss)->kt << ", KQ " << b->at(kJRss)->kq << ", eta0 "
            << eta_rss << " vs thesis 0.651: " << -100 * deficit << " %\n";
  // "About 6 %" in docs/validation/cases.md: accept 4–9 %.
  EXPECT_GT(deficit, 0.04);
  EXPECT_LT(deficit, 0.09);
}

TEST(BSeriesPitchRule, UnreachableThrustIsReportedWithTheAttainableRange) {
  Result<double> pd = bseries_pitch_ratio_for_kt(5, 0.43, 0.7, 0.6);
  ASSERT_FALSE(pd.is_ok());
  EXPECT_EQ(pd.status().code(), StatusCode::kOutOfRange);
  EXPECT_NE(pd.status().message().find("spans"), std::string::npos) << pd.status().message();
  EXPECT_EQ(bseries_pitch_ratio_for_kt(5, 0.43, 0.7, -0.1).status().code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(bseries_pitch_ratio_for_kt(9, 0.43, 0.7, 0.17).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(BSeriesOpenWater, ThrustIdentityRoundTripsAcrossTheRange) {
  const BSeriesParameters members[] = {
      {.blade_count = 4, .pitch_ratio = 1.0, .expanded_area_ratio = 0.70},
      {.blade_count = 5, .pitch_ratio = 0.95, .expanded_area_ratio = 0.43,
       .reynolds_number_075 = 1e8},
      {.blade_count = 3, .pitch_ratio = 1.4, .expanded_area_ratio = 0.35},
  };
  for (const BSeriesParameters& p : members) {
    auto b = make(p);
    ASSERT_NE(b, nullptr);
    SCOPED_TRACE(b->source());
    for (int i = 0; i <= 40; ++i) {
      const double j = b->max_advance_ratio() * i / 40.0;
      Result<double> back = b->advance_ratio_for_kt(b->at(j)->kt);
      ASSERT_TRUE(back.is_ok()) << back.status().message();
      EXPECT_NEAR(*back, j, 1e-10);
    }
    EXPECT_EQ(b->advance_ratio_for_kt(b->at(0.0)->kt + 0.01).status().code(),
              StatusCode::kOutOfRange);
    EXPECT_EQ(b->advance_ratio_for_kt(-0.01).status().code(), StatusCode::kOutOfRange);
  }
}

}  // namespace
}  // namespace seaprop
