#include <gtest/gtest.h>

#include <cstdio>

#include "engine/hull/hydrostatics.h"
#include "engine/hull/parametric_hull.h"

namespace seaprop {
namespace {

// DTC-like particulars at 1:59.407 (docs/validation/cases.md A: Lpp, B, T, CB; CM,
// CWP and LCB are illustrative values of a container ship).
MainParticulars dtc_like() {
  return {.lpp_m = 5.976,
          .beam_m = 0.859,
          .draught_m = 0.244,
          .block_coefficient = 0.661,
          .midship_coefficient = 0.98,
          .waterplane_coefficient = 0.82,
          .lcb_m = 0.49 * 5.976};
}

TEST(ParametricHull, SectionsIntegrateToTheGivenBlockCoefficientAndLcb) {
  const MainParticulars m = dtc_like();
  Result<ParametricHull> h = parametric_hull(m, {.stations = 80, .points_per_section = 64});
  ASSERT_TRUE(h.is_ok()) << h.status().message();
  std::printf("%s\n", h->sections.description.c_str());
  EXPECT_NE(h->sections.description.find("parametric hull from particulars"), std::string::npos);
  // Midpoint-rule integrals over the strips of the sections' own areas and
  // beams (sum of polygon areas, not the SAC formula).
  double vol = 0, moment = 0, awp = 0, length = 0;
  for (const HullSection& s : h->sections.sections) {
    vol += s.area_m2 * s.width_m;
    moment += s.x_m * s.area_m2 * s.width_m;
    awp += s.beam_m * s.width_m;
    length += s.width_m;
  }
  const double lbt = m.lpp_m * m.beam_m * m.draught_m;
  std::printf("CB %.4f (given %.3f), LCB %.4f m (given %.4f), CWP %.4f (given %.2f), %d sections clamped\n", vol / lbt,
              m.block_coefficient, moment / vol, m.lcb_m, awp / (m.lpp_m * m.beam_m), m.waterplane_coefficient,
              h->clamped_sections);
  EXPECT_NEAR(length, m.lpp_m, 1e-12);
  // Clamped end sections carry a little more area than the SAC asks for.
  EXPECT_NEAR(vol / lbt, m.block_coefficient, 0.01 * m.block_coefficient);
  EXPECT_NEAR(moment / vol, m.lcb_m, 0.005 * m.lpp_m);
  EXPECT_NEAR(awp / (m.lpp_m * m.beam_m), m.waterplane_coefficient, 0.005);
}

TEST(ParametricHull, MiddleBodySectionsAreTheMidshipSection) {
  // A full ship (CP 0.77) has a long middle body: its sections have beam B,
  // draught T and area CM·B·T, also as polygons (shoelace on the contour).
  MainParticulars m = dtc_like();
  m.block_coefficient = 0.75;
  m.lcb_m = 0.51 * m.lpp_m;
  Result<ParametricHull> h = parametric_hull(m, {.stations = 40, .points_per_section = 256});
  ASSERT_TRUE(h.is_ok()) << h.status().message();
  int inside = 0;
  for (HullSection s : h->sections.sections) {
    if (s.x_m < h->run_m || s.x_m > h->run_m + h->parallel_middle_body_m) continue;
    ++inside;
    EXPECT_NEAR(s.area_m2, m.midship_coefficient * m.beam_m * m.draught_m, 1e-12);
    compute_section_properties(s);  // now from the polygon
    EXPECT_NEAR(s.beam_m, m.beam_m, 1e-9);
    EXPECT_NEAR(s.contour.front().y(), -m.draught_m, 1e-12);
    EXPECT_NEAR(s.area_m2, m.midship_coefficient * m.beam_m * m.draught_m, 0.002 * m.beam_m * m.draught_m);
  }
  EXPECT_GE(inside, 4);
}

TEST(ParametricHull, MeshHasTheHydrostaticsOfItsSections) {
  // The surface through the contours, cut by the exact clipper: volume and
  // waterplane within 1 % of the particulars' CB·LBT and CWP·LB.
  const MainParticulars m = dtc_like();
  Result<ParametricHull> h = parametric_hull(m, {.stations = 60, .points_per_section = 48});
  ASSERT_TRUE(h.is_ok());
  HydrostaticsInput in;
  in.placement = {m.lpp_m, {m.draught_m, m.draught_m}};
  Result<Hydrostatics> hs = compute_hydrostatics(h->mesh(), in);
  ASSERT_TRUE(hs.is_ok()) << hs.status().message();
  const double lbt = m.lpp_m * m.beam_m * m.draught_m;
  std::printf("parametric mesh: CB %.4f, CWP %.4f, LCB %.4f m\n", hs->volume_m3 / lbt,
              hs->waterplane_area_m2 / (m.lpp_m * m.beam_m), hs->centre_of_buoyancy_m.x());
  EXPECT_NEAR(hs->volume_m3 / lbt, m.block_coefficient, 0.01 * m.block_coefficient);
  EXPECT_NEAR(hs->waterplane_area_m2 / (m.lpp_m * m.beam_m), m.waterplane_coefficient, 0.01);
  EXPECT_NEAR(hs->centre_of_buoyancy_m.x(), m.lcb_m, 0.005 * m.lpp_m);
}

TEST(ParametricHull, ParallelMiddleBodyFollowsThePrismaticCoefficient) {
  // Parabolic ends: CP = Lpmb/L + (2/3)(1 − Lpmb/L) → Lpmb = (3CP − 2) L.
  const MainParticulars m = dtc_like();
  Result<ParametricHull> h = parametric_hull(m);
  ASSERT_TRUE(h.is_ok());
  const double cp = m.block_coefficient / m.midship_coefficient;
  EXPECT_NEAR(h->parallel_middle_body_m, (3 * cp - 2) * m.lpp_m, 1e-12);
  EXPECT_NEAR(h->run_m + h->parallel_middle_body_m + h->entrance_m, m.lpp_m, 1e-12);
  EXPECT_DOUBLE_EQ(h->sac_exponent, 2.0);
  // A fine ship (CP < 2/3) has no middle body and exponent CP/(1 − CP).
  MainParticulars fine = m;
  fine.block_coefficient = 0.55;
  Result<ParametricHull> f = parametric_hull(fine);
  ASSERT_TRUE(f.is_ok()) << f.status().message();
  EXPECT_EQ(f->parallel_middle_body_m, 0.0);
  const double cpf = 0.55 / 0.98;
  EXPECT_NEAR(f->sac_exponent, cpf / (1 - cpf), 1e-12);
}

TEST(ParametricHull, InconsistentParticularsAreRejectedNamingTheField) {
  struct Case {
    const char* field;
    MainParticulars m;
  };
  MainParticulars base = dtc_like();
  Case cases[] = {
      {"lpp_m", base}, {"block_coefficient", base}, {"waterplane_coefficient", base}, {"lcb_m", base}, {"lcb_m", base}};
  cases[0].m.lpp_m = -1;
  cases[1].m.block_coefficient = 0.99;  // above CM
  cases[2].m.waterplane_coefficient = 0.3;
  cases[3].m.lcb_m = 7.0;
  cases[4].m.lcb_m = 0.2 * base.lpp_m;  // far aft: no run/entrance split reaches it
  for (const Case& c : cases) {
    Result<ParametricHull> h = parametric_hull(c.m);
    ASSERT_FALSE(h.is_ok()) << c.field;
    EXPECT_EQ(h.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(h.status().message().find(c.field), std::string::npos) << h.status().message();
  }
}

}  // namespace
}  // namespace seaprop
