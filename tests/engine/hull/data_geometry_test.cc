// Hydrostatics of the hull STLs in data/geometry against their published particulars.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>

#include "engine/hull/hull_mesh.h"
#include "engine/hull/hydrostatics.h"
#include "engine/hull/sections.h"

namespace seaprop {
namespace {

const std::string kGeometry = std::string(SEAPROP_DATA_DIR) + "/geometry/";

// Wigley STL: L = 1 m, B = 0.1 m, T = 0.0625 m, x ∈ [−L/2, L/2], z = 0 on
// the waterline (docs/validation/cases.md); moved into the keel frame here.
constexpr double kWigleyL = 1.0, kWigleyB = 0.1, kWigleyT = 0.0625;

HullSurface load_wigley() {
  HullLoadOptions opt;
  opt.offset_m = {kWigleyL / 2, 0, kWigleyT};
  Result<HullSurface> hull = load_hull_surface(kGeometry + "wigley.stl.gz", opt);
  EXPECT_TRUE(hull.is_ok()) << hull.status().message();
  return hull.is_ok() ? *hull : HullSurface{};
}

double parabolic_half_breadth(double x, double z) {  // keel frame
  const double xi = 2 * x / kWigleyL - 1, zeta = (z - kWigleyT) / kWigleyT;
  return 0.5 * kWigleyB * (1 - xi * xi) * (1 - zeta * zeta);
}

// The "modified" Wigley of the seakeeping benchmarks (Journée 1992, Wigley
// I): y = B/2 [(1 − ζ²)(1 − ξ²)(1 + 0.2ξ²) + ζ²(1 − ζ⁸)(1 − ξ²)⁴].
double modified_half_breadth(double x, double z) {
  const double xi = 2 * x / kWigleyL - 1, zeta = (z - kWigleyT) / kWigleyT;
  const double xi2 = xi * xi, z2 = zeta * zeta;
  return 0.5 * kWigleyB * ((1 - z2) * (1 - xi2) * (1 + 0.2 * xi2) + z2 * (1 - std::pow(z2, 4)) * std::pow(1 - xi2, 4));
}

TEST(SharedWigleyStl, IsTheParabolicFormBelowTheWaterline) {
  const HullSurface hull = load_wigley();
  double dev_parabolic = 0, dev_modified = 0;
  for (const Eigen::Vector3d& p : hull.mesh.vertices) {
    if (p.z() > kWigleyT) continue;
    dev_parabolic = std::max(dev_parabolic, std::abs(std::abs(p.y()) - parabolic_half_breadth(p.x(), p.z())));
    dev_modified = std::max(dev_modified, std::abs(std::abs(p.y()) - modified_half_breadth(p.x(), p.z())));
  }
  std::printf("Wigley STL: %s\n  max |y − y_parabolic| = %.2e m, max |y − y_modified| = %.2e m (B = %.3f m)\n",
              hull.description.c_str(), dev_parabolic, dev_modified, kWigleyB);
  // Vertices lie on the parabolic surface to within the file's 6 digits; the
  // quartic (modified) form is off by a quarter of the beam.
  EXPECT_LT(dev_parabolic, 1e-3 * kWigleyB);
  EXPECT_GT(dev_modified, 0.1 * kWigleyB);
  // The file is both sides, open at the deck (z = T + 0.04 m), above water.
  EXPECT_FALSE(hull.mirrored);
  EXPECT_GT(hull.topology.lowest_open_z_m, kWigleyT);
}

TEST(SharedWigleyStl, VolumeAndBlockCoefficientWithinHalfAPercentOfFourNinths) {
  // Parabolic Wigley: CB = 4/9, CWP = 2/3 (docs/engine.md §3; Journée 1992).
  const HullSurface hull = load_wigley();
  HydrostaticsInput in;
  in.placement = {kWigleyL, {kWigleyT, kWigleyT}};
  Result<Hydrostatics> h = compute_hydrostatics(hull.mesh, in);
  ASSERT_TRUE(h.is_ok()) << h.status().message();
  const double lbt = kWigleyL * kWigleyB * kWigleyT;
  const double cb = h->volume_m3 / lbt;
  std::printf("Wigley: volume %.6e m³ (analytic %.6e), CB %.5f (4/9 = %.5f, %+.3f %%), CWP %.5f, S %.5f m²\n",
              h->volume_m3, 4.0 / 9.0 * lbt, cb, 4.0 / 9.0, 100 * (cb / (4.0 / 9.0) - 1),
              h->waterplane_area_m2 / (kWigleyL * kWigleyB), h->wetted_surface_m2);
  EXPECT_NEAR(cb, 4.0 / 9.0, 0.005 * 4.0 / 9.0);
  EXPECT_NEAR(h->waterplane_area_m2 / (kWigleyL * kWigleyB), 2.0 / 3.0, 0.005 * 2.0 / 3.0);
  EXPECT_NEAR(h->centre_of_buoyancy_m.x(), kWigleyL / 2, 1e-3 * kWigleyL);
  EXPECT_NEAR(h->centre_of_buoyancy_m.z() / kWigleyT, 5.0 / 8.0, 0.005);  // KB/T = 1 − (1/4)/(2/3)
}

TEST(SharedWigleyStl, SectionsHaveTheParabolicBeamAndAreaCoefficient) {
  // Section at ξ: beam B(1 − ξ²), area (2/3)·B(1 − ξ²)·T, σ = 2/3.
  const HullSurface hull = load_wigley();
  const WaterlinePlacement pl{kWigleyL, {kWigleyT, kWigleyT}};
  Result<HullSections> s = cut_sections(to_waterline_frame(hull.mesh, pl), {.stations = 24});
  ASSERT_TRUE(s.is_ok()) << s.status().message();
  ASSERT_EQ(s->sections.size(), 24u);
  for (const HullSection& sec : s->sections) {
    const double xi = 2 * sec.x_m / kWigleyL - 1, beam = kWigleyB * (1 - xi * xi);
    SCOPED_TRACE("x = " + std::to_string(sec.x_m));
    EXPECT_TRUE(sec.pierces_waterline);
    EXPECT_EQ(sec.max_gap_m, 0.0);
    EXPECT_NEAR(sec.beam_m, beam, 2e-3 * kWigleyB);
    EXPECT_NEAR(sec.draught_m, kWigleyT, 1e-3 * kWigleyT);
    EXPECT_NEAR(sec.area_m2, 2.0 / 3.0 * beam * kWigleyT, 0.01 * beam * kWigleyT + 1e-7);
  }
}

// DTC (docs/validation/cases.md A): STL at 1:59.407, Lpp 5.976 m, z up from the keel,
// both sides. Its x origin: x_min = −0.1135 m is the transom, aft of x = 0,
// so x = 0 is the AP, not the aft end (checked below with the LCB against
// the thesis's LCG).
constexpr double kDtcScale = 59.407, kThesisScale = 63.65;

HullSurface load_dtc(double factor) {
  HullLoadOptions opt;
  opt.scale = factor;
  Result<HullSurface> hull = load_hull_surface(kGeometry + "DTC-scaled.stl.gz", opt);
  EXPECT_TRUE(hull.is_ok()) << hull.status().message();
  return hull.is_ok() ? *hull : HullSurface{};
}

TEST(SharedDtcStl, ThesisModelDisplacementWithinOnePercentOfTable9) {
  // Thesis Table 9 (1:63.65): Lpp 5.577 m, T 0.228 m, 672.6 kg in fresh
  // water (ρ = 998.8 kg/m³, docs/validation/cases.md), LCG 2.721 m.
  const HullSurface hull = load_dtc(kDtcScale / kThesisScale);
  EXPECT_TRUE(hull.topology.closed()) << hull.description;
  EXPECT_TRUE(hull.topology.consistently_oriented()) << hull.description;
  HydrostaticsInput in;
  in.placement = {5.976 * kDtcScale / kThesisScale, {0.228, 0.228}};
  in.density_kgpm3 = 998.8;
  in.reference_point_m = {2.721, 0, 0.314};
  Result<Hydrostatics> h = compute_hydrostatics(hull.mesh, in);
  ASSERT_TRUE(h.is_ok()) << h.status().message();
  const EquilibriumCheck c = check_equilibrium(*h, in, 672.6);
  std::printf("DTC 1:63.65 at T = 0.228 m: %s\n", hull.description.c_str());
  std::printf("  %-22s %12s %12s %9s\n", "quantity", "reference", "computed", "diff %");
  std::printf("  %-22s %12.2f %12.2f %+9.2f\n", "displacement kg", 672.6, h->displacement_kg,
              100 * c.imbalance_fraction);
  std::printf("  %-22s %12.3f %12.3f %+9.2f  (LCG vs LCB, lever %.4f m)\n", "LCB m (Table 9 LCG)", 2.721, c.lcb_m,
              100 * (c.lcb_m / 2.721 - 1), c.lever_m);
  std::printf("  %-22s %12.3f %12.4f %+9.2f\n", "GM_T m (Table 9)", 0.078, h->gm_transverse_m,
              100 * (h->gm_transverse_m / 0.078 - 1));
  std::printf("  waterline x from %.4f to %.4f m, Awp %.4f m², LCF %.4f m, BM_L %.3f m, S %.4f m²\n",
              h->waterline_x_min_m, h->waterline_x_max_m, h->waterplane_area_m2, h->lcf_m, h->bm_longitudinal_m,
              h->wetted_surface_m2);
  EXPECT_NEAR(h->displacement_kg, 672.6, 0.01 * 672.6);
  // With x from the AP the LCB sits within 1 % Lpp of the thesis's LCG;
  // from the aft end (0.11 m further aft) it would be 2 % Lpp off.
  EXPECT_NEAR(c.lcb_m, 2.721, 0.01 * 5.577);
  EXPECT_NEAR(h->waterline_beam_m, 0.801, 0.005 * 0.801);  // Table 9 B
}

TEST(SharedDtcStl, FreeFloatingDraughtsAtTheThesisMassAndLcg) {
  // Table 9: m = 672.6 kg, LCG 2.721 m, VCG 0.314 m, T = 0.228 m even keel
  // (fresh water). The rest draughts that balance m and LCG must stay near
  // the table's even keel: within 2 mm mean, trim below 0.1° either way.
  const HullSurface hull = load_dtc(kDtcScale / kThesisScale);
  HydrostaticsInput in;
  in.placement = {5.577, {0.20, 0.20}};  // deliberately off the answer
  in.density_kgpm3 = 998.8;
  in.reference_point_m = {2.721, 0, 0.314};
  Result<Draughts> d = solve_equilibrium_draughts(hull.mesh, in, 672.6);
  ASSERT_TRUE(d.is_ok()) << d.status().message();
  in.placement.draughts = *d;
  Result<Hydrostatics> h = compute_hydrostatics(hull.mesh, in);
  ASSERT_TRUE(h.is_ok());
  const double trim_deg = in.placement.trim_rad() * 180 / 3.14159265358979;
  std::printf(
      "DTC 1:63.65 free floating at 672.6 kg, LCG 2.721 m: TA %.4f m, TF %.4f m, trim %+.3f° (+ bow down), "
      "displacement %.3f kg, C33 %.1f N/m, C35 %.1f N, C55 %.1f N·m\n",
      d->aft_m, d->fore_m, trim_deg, h->displacement_kg, h->c33_npm, h->c35_n, h->c55_nm);
  EXPECT_NEAR(h->displacement_kg, 672.6, 1e-5);
  EXPECT_NEAR(0.5 * (d->aft_m + d->fore_m), 0.228, 0.002);
  EXPECT_LT(std::abs(trim_deg), 0.1);
}

TEST(SharedDtcStl, BenchmarkScaleVolumeAndWettedSurface) {
  // el Moctar et al. 2012 (docs/validation/cases.md A), 1:59.407, Tm 0.244 m, trim 0:
  // ∇ 0.827 m³, S 6.243 m² (without appendages), Bwl 0.859 m, CB 0.661.
  const HullSurface hull = load_dtc(1.0);
  HydrostaticsInput in;
  in.placement = {5.976, {0.244, 0.244}};
  in.density_kgpm3 = 998.8;
  Result<Hydrostatics> h = compute_hydrostatics(hull.mesh, in);
  ASSERT_TRUE(h.is_ok()) << h.status().message();
  const double cb = h->volume_m3 / (5.976 * 0.859 * 0.244);
  std::printf("DTC 1:59.407 at T = 0.244 m\n  %-18s %10s %10s %8s\n", "quantity", "benchmark", "computed", "diff %");
  std::printf("  %-18s %10.3f %10.4f %+8.2f\n", "volume m³", 0.827, h->volume_m3, 100 * (h->volume_m3 / 0.827 - 1));
  std::printf("  %-18s %10.3f %10.4f %+8.2f\n", "wetted surface m²", 6.243, h->wetted_surface_m2,
              100 * (h->wetted_surface_m2 / 6.243 - 1));
  std::printf("  %-18s %10.3f %10.4f %+8.2f\n", "Bwl m", 0.859, h->waterline_beam_m,
              100 * (h->waterline_beam_m / 0.859 - 1));
  std::printf("  %-18s %10.3f %10.4f %+8.2f\n", "CB", 0.661, cb, 100 * (cb / 0.661 - 1));
  std::printf("  LCB %.4f m from the AP, KB %.4f m, LCF %.4f m, waterline x %.4f .. %.4f m\n",
              h->centre_of_buoyancy_m.x(), h->centre_of_buoyancy_m.z(), h->lcf_m, h->waterline_x_min_m,
              h->waterline_x_max_m);
  EXPECT_NEAR(h->volume_m3, 0.827, 0.01 * 0.827);
  EXPECT_NEAR(h->wetted_surface_m2, 6.243, 0.02 * 6.243);
  EXPECT_NEAR(h->waterline_beam_m, 0.859, 0.005 * 0.859);
}

TEST(SharedDtcStl, ReadHydrostaticsAndFortySectionsTiming) {
  // Prints the time (docs/engine.md performance budget: well under 1 s); no
  // timing assertion, only that the work was done. CPU time is printed too:
  // on a shared machine the wall time mostly measures the other processes.
  const std::clock_t c0 = std::clock();
  const auto t0 = std::chrono::steady_clock::now();
  const HullSurface hull = load_dtc(1.0);
  const auto t1 = std::chrono::steady_clock::now();
  HydrostaticsInput in;
  in.placement = {5.976, {0.244, 0.244}};
  Result<Hydrostatics> h = compute_hydrostatics(hull.mesh, in);
  const auto t2 = std::chrono::steady_clock::now();
  Result<HullSections> s = cut_sections(to_waterline_frame(hull.mesh, in.placement), {.stations = 40});
  const auto t3 = std::chrono::steady_clock::now();
  const double cpu_ms = 1e3 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  ASSERT_TRUE(h.is_ok() && s.is_ok());
  auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  std::printf(
      "DTC timing: read+topology %.1f ms (%zu vertices), hydrostatics %.1f ms, 40 sections %.1f ms, "
      "total %.1f ms wall, %.1f ms CPU\n",
      ms(t0, t1), hull.mesh.vertices.size(), ms(t1, t2), ms(t2, t3), ms(t0, t3), cpu_ms);
  double area_sum = 0;
  for (const HullSection& sec : s->sections) area_sum += sec.area_m2 * sec.width_m;
  std::printf("  %zu sections; Σ A·Δx = %.4f m³ vs ∇ = %.4f m³\n", s->sections.size(), area_sum, h->volume_m3);
  EXPECT_EQ(s->sections.size(), 40u);
  EXPECT_NEAR(area_sum, h->volume_m3, 0.02 * h->volume_m3);  // midpoint rule on the SAC
}

}  // namespace
}  // namespace seaprop
