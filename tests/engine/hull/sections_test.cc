#include <gtest/gtest.h>

#include <cmath>

#include "engine/common/constants.h"
#include "engine/hull/analytic_shapes.h"
#include "engine/hull/hull_mesh.h"
#include "engine/hull/lewis_section.h"
#include "engine/hull/sections.h"

namespace seaprop {
namespace {

TEST(CosineStations, AreDenserAtTheEndsAndTileTheLength) {
  const StationLayout s = cosine_stations(1.0, 5.0, 20);
  ASSERT_EQ(s.x_m.size(), 20u);
  double sum = 0;
  for (double w : s.width_m) sum += w;
  EXPECT_NEAR(sum, 4.0, 1e-12);
  EXPECT_LT(s.width_m.front(), 0.2 * s.width_m[10]);
  EXPECT_NEAR(s.width_m.front(), s.width_m.back(), 1e-12);
  for (std::size_t i = 1; i < s.x_m.size(); ++i) EXPECT_GT(s.x_m[i], s.x_m[i - 1]);
}

TEST(BoxSections, EveryStationIsTheRectangle) {
  // Box L × B at draught T: each section is B·T, beam B, σ = 1.
  const double l = 3.0, b = 0.8, t = 0.3;
  const WaterlinePlacement pl{l, {t, t}};
  Result<HullSections> s = cut_sections(to_waterline_frame(box_mesh(l, b, 0.5), pl), {.stations = 20});
  ASSERT_TRUE(s.is_ok()) << s.status().message();
  ASSERT_EQ(s->sections.size(), 20u);
  for (const HullSection& sec : s->sections) {
    EXPECT_NEAR(sec.area_m2, b * t, 1e-12);
    EXPECT_NEAR(sec.beam_m, b, 1e-12);
    EXPECT_NEAR(sec.draught_m, t, 1e-12);
    EXPECT_NEAR(sec.sigma, 1.0, 1e-12);
    EXPECT_TRUE(sec.pierces_waterline);
    // Keel on the centre plane first, waterline last.
    EXPECT_NEAR(sec.contour.front().x(), 0, 1e-12);
    EXPECT_NEAR(sec.contour.front().y(), -t, 1e-12);
    EXPECT_NEAR(sec.contour.back().y(), 0, 1e-12);
  }
}

TEST(BoxSections, TrimmedBoxSectionDraughtFollowsTheWaterplane) {
  // Trim by the stern: the waterline-frame section draught at x is the
  // perpendicular depth T(x)·cos θ of the keel line, T(x) = TA + (TF − TA)x/L.
  const double l = 4.0, b = 1.0, ta = 0.4, tf = 0.2;
  const WaterlinePlacement pl{l, {ta, tf}};
  Result<HullSections> s = cut_sections(to_waterline_frame(box_mesh(l, b, 0.6), pl), {.stations = 20});
  ASSERT_TRUE(s.is_ok());
  const double th = std::atan2(tf - ta, l), c = std::cos(th), sn = std::sin(th);
  int checked = 0;
  for (const HullSection& sec : s->sections) {
    // Keel point (x_k, z_k = 0) maps to x = c·x_k − s·TA (hull_mesh.h);
    // stations through the inclined transom or stem are skipped.
    const double xk = (sec.x_m + sn * ta) / c;
    const double x_aft = std::max(pl.to_waterline({0, 0, 0}).x(), pl.to_waterline({0, 0, ta}).x());
    const double x_fore = std::min(pl.to_waterline({l, 0, 0}).x(), pl.to_waterline({l, 0, tf}).x());
    if (sec.x_m < x_aft || sec.x_m > x_fore) continue;
    ++checked;
    EXPECT_NEAR(sec.draught_m, (ta + (tf - ta) * xk / l) * std::cos(th), 1e-9);
    EXPECT_NEAR(sec.beam_m, b, 1e-12) << "x = " << sec.x_m << ", " << sec.contour.size() << " points, end ("
                                      << sec.contour.back().transpose() << ")";
  }
  EXPECT_GE(checked, 18);
}

TEST(SectionsInput, StationCountOutsideTheRangeIsRejected) {
  Result<HullSections> s = cut_sections(box_mesh(1, 1, 1), {.stations = 1});
  ASSERT_FALSE(s.is_ok());
  EXPECT_NE(s.status().message().find("stations = 1"), std::string::npos);
}

TEST(LewisSections, ContourReproducesBeamDraughtAndArea) {
  // A Lewis contour of (B, T, σ) inside the admissible range has exactly
  // that beam, draught and area σBT (Lewis 1929); the area is measured here
  // by the shoelace formula on a fine polygon, independent of the mapping.
  struct Case {
    double beam, draught, sigma;
  };
  for (const Case c : {Case{0.8, 0.228, 0.95}, Case{1.0, 0.5, kPi / 4}, Case{0.3, 0.4, 0.7}, Case{0.5, 0.1, 0.6}}) {
    Result<LewisSection> l = lewis_section(c.beam, c.draught, c.sigma);
    ASSERT_TRUE(l.is_ok()) << l.status().message();
    EXPECT_FALSE(l->clamped);
    HullSection s;
    s.contour = l->contour(2000);
    compute_section_properties(s);
    EXPECT_NEAR(s.beam_m, c.beam, 1e-12);
    // The keel point is at T (full sections may dip slightly below T
    // off the centre plane: a property of the Lewis family, not an error).
    EXPECT_NEAR(s.contour.front().y(), -c.draught, 1e-12);
    EXPECT_GE(s.draught_m, c.draught - 1e-12);
    EXPECT_NEAR(s.area_m2, c.sigma * c.beam * c.draught, 1e-6 * c.beam * c.draught);
  }
}

TEST(LewisSections, SemicircleIsTheUnitMapWithoutCoefficients) {
  // H0 = 1, σ = π/4: a1 = a3 = 0, M = R.
  Result<LewisSection> l = lewis_section(2.0, 1.0, kPi / 4);
  ASSERT_TRUE(l.is_ok());
  EXPECT_NEAR(l->a1, 0, 1e-12);
  EXPECT_NEAR(l->a3, 0, 1e-12);
  EXPECT_NEAR(l->scale_m, 1.0, 1e-12);
}

TEST(LewisSections, SigmaOutsideTheAdmissibleRangeIsClampedAndReported) {
  // H0 = 1: range 3π/32 .. 12π/32 (docs/reference_formulas.md "Lewis forms").
  const SigmaRange r = lewis_sigma_range(1.0);
  EXPECT_NEAR(r.min, 3 * kPi / 32, 1e-15);
  EXPECT_NEAR(r.max, 12 * kPi / 32, 1e-15);
  Result<LewisSection> low = lewis_section(1.0, 0.5, 0.2);
  ASSERT_TRUE(low.is_ok());
  EXPECT_TRUE(low->clamped);
  EXPECT_DOUBLE_EQ(low->sigma, r.min);
  EXPECT_FALSE(lewis_section(1.0, 0.5, 0.0).is_ok());
  EXPECT_FALSE(lewis_section(0.0, 0.5, 0.5).is_ok());
}

}  // namespace
}  // namespace seaprop
