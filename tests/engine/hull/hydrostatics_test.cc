#include <gtest/gtest.h>

#include <cmath>

#include "engine/hull/analytic_shapes.h"
#include "engine/hull/hull_mesh.h"
#include "engine/hull/hydrostatics.h"

namespace seaprop {
namespace {

constexpr double kL = 4.0, kB = 1.0, kD = 0.6;
constexpr double kRho = 1000.0, kG = 9.81;

HydrostaticsInput input_at(double ta, double tf, double lpp = kL) {
  HydrostaticsInput in;
  in.placement.lpp_m = lpp;
  in.placement.draughts = {ta, tf};
  in.density_kgpm3 = kRho;
  in.gravity_mps2 = kG;
  return in;
}

TEST(BoxBargeHydrostatics, LevelKeelMatchesClosedForm) {
  // Rectangular barge: ∇ = LBT, LCB = L/2, KB = T/2, Awp = LB, LCF = L/2,
  // BM_L = L²/(12T), BM_T = B²/(12T), S = LB + 2LT + 2BT (elementary).
  const double t = 0.25;
  HydrostaticsInput in = input_at(t, t);
  in.reference_point_m = {kL / 2, 0, 0.4};
  Result<Hydrostatics> h = compute_hydrostatics(box_mesh(kL, kB, kD), in);
  ASSERT_TRUE(h.is_ok()) << h.status().message();
  EXPECT_NEAR(h->volume_m3, kL * kB * t, 1e-12);
  EXPECT_NEAR(h->displacement_kg, kRho * kL * kB * t, 1e-9);
  EXPECT_NEAR(h->centre_of_buoyancy_m.x(), kL / 2, 1e-12);
  EXPECT_NEAR(h->centre_of_buoyancy_m.y(), 0, 1e-12);
  EXPECT_NEAR(h->centre_of_buoyancy_m.z(), t / 2, 1e-12);
  EXPECT_NEAR(h->waterplane_area_m2, kL * kB, 1e-12);
  EXPECT_NEAR(h->lcf_m, kL / 2, 1e-12);
  EXPECT_NEAR(h->bm_longitudinal_m, kL * kL / (12 * t), 1e-10);
  EXPECT_NEAR(h->bm_transverse_m, kB * kB / (12 * t), 1e-10);
  EXPECT_NEAR(h->gm_longitudinal_m, t / 2 + kL * kL / (12 * t) - 0.4, 1e-10);
  EXPECT_NEAR(h->wetted_surface_m2, kL * kB + 2 * kL * t + 2 * kB * t, 1e-12);
  EXPECT_NEAR(h->waterline_x_min_m, 0, 1e-12);
  EXPECT_NEAR(h->waterline_x_max_m, kL, 1e-12);
  EXPECT_NEAR(h->waterline_beam_m, kB, 1e-12);
  // Restoring about the CG over the LCF: C35 = 0, C55 = ρg∇GM_L.
  EXPECT_NEAR(h->c33_npm, kRho * kG * kL * kB, 1e-6);
  EXPECT_NEAR(h->c35_n, 0, 1e-6);
  EXPECT_NEAR(h->c55_nm, kRho * kG * kL * kB * t * h->gm_longitudinal_m, 1e-6);
}

TEST(BoxBargeHydrostatics, C35AboutAnOffsetReferenceIsMinusRhoGAwpTimesLever) {
  // C35 = −ρg ∫(x − xr) dA = −ρg Awp (LCF − xr); C55 adds Awp (LCF − xr)².
  HydrostaticsInput in = input_at(0.2, 0.2);
  in.reference_point_m = {1.5, 0, 0.2};
  Result<Hydrostatics> h = compute_hydrostatics(box_mesh(kL, kB, kD), in);
  ASSERT_TRUE(h.is_ok());
  const double awp = kL * kB, lever = kL / 2 - 1.5;
  EXPECT_NEAR(h->c35_n, -kRho * kG * awp * lever, 1e-6);
  const double i_ref = kB * kL * kL * kL / 12 + awp * lever * lever;
  EXPECT_NEAR(h->c55_nm, kRho * kG * (i_ref + kL * kB * 0.2 * (0.1 - 0.2)), 1e-6);
}

TEST(BoxBargeHydrostatics, TrimmedBoxMatchesTrapezoidPrism) {
  // Waterplane z = TA + (TF − TA) x/L over the whole length: the immersed
  // body is a prism of trapezoidal profile. ∇ = BL(TA+TF)/2,
  // LCB = L(TA + 2TF)/(3(TA + TF)), KB = (TA² + TA·TF + TF²)/(3(TA + TF)),
  // Awp = BL/cos θ, S = LB + L(TA+TF) + B(TA+TF) (elementary geometry).
  const double ta = 0.15, tf = 0.35;
  Result<Hydrostatics> h = compute_hydrostatics(box_mesh(kL, kB, kD), input_at(ta, tf));
  ASSERT_TRUE(h.is_ok()) << h.status().message();
  EXPECT_NEAR(h->volume_m3, kB * kL * (ta + tf) / 2, 1e-12);
  EXPECT_NEAR(h->centre_of_buoyancy_m.x(), kL * (ta + 2 * tf) / (3 * (ta + tf)), 1e-12);
  EXPECT_NEAR(h->centre_of_buoyancy_m.z(), (ta * ta + ta * tf + tf * tf) / (3 * (ta + tf)), 1e-12);
  EXPECT_NEAR(h->waterplane_area_m2, kB * std::hypot(kL, tf - ta), 1e-12);
  EXPECT_NEAR(h->wetted_surface_m2, kL * kB + kL * (ta + tf) + kB * (ta + tf), 1e-12);
  EXPECT_NEAR(h->lcf_m, kL / 2, 1e-12);
}

TEST(BoxBargeHydrostatics, InwardNormalsGiveTheSameResult) {
  const HydrostaticsInput in = input_at(0.1, 0.3);
  Result<Hydrostatics> a = compute_hydrostatics(box_mesh(kL, kB, kD), in);
  Result<Hydrostatics> b = compute_hydrostatics(flipped(box_mesh(kL, kB, kD)), in);
  ASSERT_TRUE(a.is_ok() && b.is_ok());
  EXPECT_NEAR(b->volume_m3, a->volume_m3, 1e-12);
  EXPECT_NEAR(b->centre_of_buoyancy_m.x(), a->centre_of_buoyancy_m.x(), 1e-12);
  EXPECT_NEAR(b->waterplane_area_m2, a->waterplane_area_m2, 1e-12);
}

TEST(BoxBargeHydrostatics, OpenDeckAboveWaterDoesNotMatterButAHoleBelowIsReported) {
  TriangleMesh box = box_mesh(kL, kB, kD);
  TriangleMesh no_deck;
  for (std::size_t t = 0; t < box.triangle_count(); ++t) {
    if (t == 2 || t == 3) continue;  // the deck quad (box_mesh order: bottom, deck, ...)
    for (int k = 0; k < 3; ++k) no_deck.vertices.push_back(box.vertices[3 * t + k]);
  }
  Result<Hydrostatics> h = compute_hydrostatics(no_deck, input_at(0.25, 0.25));
  ASSERT_TRUE(h.is_ok()) << h.status().message();
  EXPECT_NEAR(h->volume_m3, kL * kB * 0.25, 1e-12);
  const MeshTopology topo = analyse_topology(no_deck, 1e-9);
  EXPECT_FALSE(topo.closed());
  EXPECT_NEAR(topo.lowest_open_z_m, kD, 1e-12);

  TriangleMesh no_bottom(box);
  no_bottom.vertices.erase(no_bottom.vertices.begin(), no_bottom.vertices.begin() + 6);
  Result<Hydrostatics> bad = compute_hydrostatics(no_bottom, input_at(0.25, 0.25));
  ASSERT_FALSE(bad.is_ok());
  EXPECT_EQ(bad.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(bad.status().message().find("not closed below the waterline"), std::string::npos);
}

TEST(BoxBargeHydrostatics, DryHullAndBadPlacementAreErrors) {
  EXPECT_EQ(compute_hydrostatics(box_mesh(kL, kB, kD), input_at(-0.1, -0.1)).status().code(),
            StatusCode::kFailedPrecondition);
  Result<Hydrostatics> bad = compute_hydrostatics(box_mesh(kL, kB, kD), input_at(0.1, 0.1, 0.0));
  ASSERT_FALSE(bad.is_ok());
  EXPECT_NE(bad.status().message().find("lpp_m"), std::string::npos);
}

TEST(BoxBargeEquilibrium, CheckModeReportsTheImbalance) {
  HydrostaticsInput in = input_at(0.2, 0.2);
  in.reference_point_m = {1.9, 0, 0.3};
  Result<Hydrostatics> h = compute_hydrostatics(box_mesh(kL, kB, kD), in);
  ASSERT_TRUE(h.is_ok());
  const EquilibriumCheck c = check_equilibrium(*h, in, 780.0);
  EXPECT_NEAR(c.displacement_kg, 800.0, 1e-9);
  EXPECT_NEAR(c.imbalance_kg, 20.0, 1e-9);
  EXPECT_NEAR(c.lever_m, 0.1, 1e-12);                          // LCB 2.0 − LCG 1.9
  EXPECT_NEAR(c.trimming_moment_nm, -kG * 800.0 * 0.1, 1e-9);  // buoyancy forward of G: bow up
}

TEST(BoxBargeEquilibrium, FreeSinkageAndTrimSatisfyTheClosedFormBalance) {
  // Level: LCG = L/2 → T = m/(ρLB). Trimmed: LCG aft of L/2; the solution
  // is checked with the trapezoid formulas (independent of the clipper):
  // ρ BL(TA+TF)/2 = m and B, G on one vertical in the waterline frame.
  const TriangleMesh box = box_mesh(kL, kB, kD);
  HydrostaticsInput in = input_at(0.3, 0.1);
  in.reference_point_m = {kL / 2, 0, 0.3};
  Result<Draughts> level = solve_equilibrium_draughts(box, in, 900.0);
  ASSERT_TRUE(level.is_ok()) << level.status().message();
  EXPECT_NEAR(level->aft_m, 900.0 / (kRho * kL * kB), 1e-8);
  EXPECT_NEAR(level->fore_m, 900.0 / (kRho * kL * kB), 1e-8);

  in.reference_point_m = {1.8, 0, 0.3};
  Result<Draughts> d = solve_equilibrium_draughts(box, in, 900.0);
  ASSERT_TRUE(d.is_ok()) << d.status().message();
  const double ta = d->aft_m, tf = d->fore_m;
  EXPECT_GT(ta, tf);  // CG aft of mid-length: trimmed by the stern
  EXPECT_NEAR(kRho * kB * kL * (ta + tf) / 2, 900.0, 1e-5);
  WaterlinePlacement pl{kL, {ta, tf}};
  const Eigen::Vector3d b_keel(kL * (ta + 2 * tf) / (3 * (ta + tf)), 0,
                               (ta * ta + ta * tf + tf * tf) / (3 * (ta + tf)));
  EXPECT_NEAR(pl.to_waterline(b_keel).x(), pl.to_waterline(in.reference_point_m).x(), 1e-8);
}

TEST(WigleyHydrostatics, GeneratedParabolicWigleyApproachesFourNinths) {
  // Parabolic Wigley: CB = 4/9, CWP = 2/3, LCB = LCF = L/2 (Journée 1992,
  // TU Delft report 909). Chordal panels make ∇ converge from below as h².
  const double l = 1.0, b = 0.1, t = 0.0625;
  HydrostaticsInput in = input_at(t, t, l);
  Result<Hydrostatics> h = compute_hydrostatics(wigley_mesh(l, b, t, 200, 50), in);
  ASSERT_TRUE(h.is_ok()) << h.status().message();
  EXPECT_NEAR(h->volume_m3 / (l * b * t), 4.0 / 9.0, 2e-4);
  EXPECT_NEAR(h->waterplane_area_m2 / (l * b), 2.0 / 3.0, 1e-4);
  EXPECT_NEAR(h->centre_of_buoyancy_m.x(), l / 2, 1e-4 * l);  // quads split one way: O(h²) asymmetry
  // KB/T = 1 − (∫₀¹ s(1 − s²) ds)/(∫₀¹ (1 − s²) ds) = 1 − (1/4)/(2/3) = 5/8.
  EXPECT_NEAR(h->centre_of_buoyancy_m.z() / t, 5.0 / 8.0, 2e-4);
}

}  // namespace
}  // namespace seaprop
