// Offsets-table hulls (engine/hull/offsets_table.h): the mesh of a table
// generated from an analytic form has the form's hydrostatics, is closed and
// consistently oriented also where the offsets run to zero, and a Wigley
// given as offsets moves like the Wigley STL.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <string>

#include "engine/common/constants.h"
#include "engine/hull/hull_mesh.h"
#include "engine/hull/hydrostatics.h"
#include "engine/hull/offsets_table.h"
#include "engine/hull/sections.h"
#include "engine/seakeeping/frequency_domain_analysis.h"
#include "seaprop/v1/case.pb.h"

namespace seaprop {
namespace {

constexpr double kRho = 1025.0, kG = 9.80665;

using HalfBreadth = std::function<double(double x_m, double z_m)>;

// stations × waterlines evenly spaced on [x0, x1] × [z0, z1], sampled from y(x, z).
OffsetsTable sampled_table(const HalfBreadth& y, double x0, double x1, int stations, double z0, double z1,
                           int waterlines) {
  OffsetsTable t;
  for (int i = 0; i < stations; ++i) t.station_x_m.push_back(x0 + (x1 - x0) * i / (stations - 1));
  for (int j = 0; j < waterlines; ++j) t.waterline_z_m.push_back(z0 + (z1 - z0) * j / (waterlines - 1));
  for (double x : t.station_x_m) {
    for (double z : t.waterline_z_m) t.half_breadth_m.push_back(y(x, z));
  }
  return t;
}

OffsetsHullMesh meshed(const OffsetsTable& table, const OffsetsMeshOptions& options = {}) {
  Result<OffsetsHullMesh> hull = mesh_offsets_table(table, options);
  EXPECT_TRUE(hull.is_ok()) << hull.status().message();
  return hull.is_ok() ? *hull : OffsetsHullMesh{};
}

Hydrostatics hydrostatics_at(const TriangleMesh& mesh, double lpp_m, double draught_m) {
  HydrostaticsInput in;
  in.placement = {lpp_m, {draught_m, draught_m}};
  in.density_kgpm3 = kRho;
  in.gravity_mps2 = kG;
  Result<Hydrostatics> h = compute_hydrostatics(mesh, in);
  EXPECT_TRUE(h.is_ok()) << h.status().message();
  return h.is_ok() ? *h : Hydrostatics{};
}

void expect_closed_manifold_and_oriented(const OffsetsHullMesh& hull) {
  EXPECT_TRUE(hull.topology.closed()) << hull.topology.summary();
  EXPECT_TRUE(hull.topology.consistently_oriented()) << hull.topology.summary();
  EXPECT_EQ(hull.topology.non_manifold_edges, 0u) << hull.topology.summary();
  EXPECT_EQ(hull.topology.degenerate_triangles, 0u) << hull.topology.summary();
}

// Parabolic Wigley y = B/2 (1 − (2ξ/L)²)(1 − (z'/T)²), ξ from midships, z'
// from the waterline (docs/engine.md §3; Journée 1992): ∇ = 4/9 LBT, Awp = 2/3 LB,
// LCB at midships, KB = 5/8 T. Above the waterline wall-sided (the form has
// ∂y/∂z = 0 there, so the freeboard continues it smoothly).
constexpr double kWigleyL = 1.0, kWigleyB = 0.1, kWigleyT = 0.0625;  // data/geometry/wigley.stl.gz's (data/README.md)

double wigley_half_breadth(double x, double z) {
  const double xi = 2 * x / kWigleyL - 1, zeta = std::min(z, kWigleyT) / kWigleyT - 1;
  return 0.5 * kWigleyB * (1 - xi * xi) * (1 - zeta * zeta);
}

OffsetsTable wigley_table(int stations, int waterlines) {
  return sampled_table(wigley_half_breadth, 0, kWigleyL, stations, 0, kWigleyT, waterlines);
}

// The same 41 × 11 table with one more waterline at 1.4 T (wall-sided
// freeboard), so that the waterline cuts the sides and not the deck.
OffsetsTable wigley_table_with_freeboard() {
  OffsetsTable t = wigley_table(41, 11);
  OffsetsTable out = t;
  out.waterline_z_m.push_back(1.4 * kWigleyT);
  out.half_breadth_m.clear();
  for (std::size_t i = 0; i < t.station_count(); ++i) {
    for (std::size_t j = 0; j < t.waterline_count(); ++j) out.half_breadth_m.push_back(t.half_breadth(i, j));
    out.half_breadth_m.push_back(t.half_breadth(i, t.waterline_count() - 1));
  }
  return out;
}

TEST(OffsetsTableWigley, VolumeBlockCoefficientAndLcbOfTheParabolicForm) {
  const OffsetsHullMesh hull = meshed(wigley_table(41, 11));
  std::printf("Wigley offsets: %s\n", hull.description.c_str());
  expect_closed_manifold_and_oriented(hull);
  EXPECT_EQ(hull.mesh_stations, 161u);
  EXPECT_EQ(hull.mesh_waterlines, 41u);
  const Hydrostatics h = hydrostatics_at(hull.mesh, kWigleyL, kWigleyT);
  const double lbt = kWigleyL * kWigleyB * kWigleyT;
  const double cb = h.volume_m3 / lbt, cwp = h.waterplane_area_m2 / (kWigleyL * kWigleyB);
  std::printf("  volume %.6e m³ (4/9 LBT %.6e), CB %.5f (%+.3f %%), CWP %.5f (%+.3f %%), LCB %.6f m, KB/T %.5f\n",
              h.volume_m3, 4.0 / 9.0 * lbt, cb, 100 * (cb / (4.0 / 9.0) - 1), cwp, 100 * (cwp / (2.0 / 3.0) - 1),
              h.centre_of_buoyancy_m.x(), h.centre_of_buoyancy_m.z() / kWigleyT);
  EXPECT_NEAR(cb, 4.0 / 9.0, 0.005 * 4.0 / 9.0);
  EXPECT_NEAR(cwp, 2.0 / 3.0, 0.005 * 2.0 / 3.0);
  EXPECT_NEAR(h.centre_of_buoyancy_m.x(), kWigleyL / 2, 1e-4 * kWigleyL);
  EXPECT_NEAR(h.centre_of_buoyancy_m.z() / kWigleyT, 5.0 / 8.0, 0.005);
}

// Fairing earns its keep: the PCHIP-resampled mesh is closer to 4/9 than
// flat facets between the same offsets (chordal error O(h²) of a concave
// curve, ≈ −0.3 % for 41 × 11: h²/12·∫|y''| over ∫y per direction).
TEST(OffsetsTableWigley, FairedMeshIsCloserToTheFormThanLinearFacets) {
  const OffsetsTable table = wigley_table(41, 11);
  const OffsetsHullMesh linear = meshed(table, {.min_mesh_stations = 0, .min_mesh_waterlines = 0});
  const OffsetsHullMesh faired = meshed(table);
  EXPECT_EQ(linear.mesh_stations, 41u);
  EXPECT_EQ(linear.mesh_waterlines, 11u);
  expect_closed_manifold_and_oriented(linear);
  const double lbt = kWigleyL * kWigleyB * kWigleyT;
  const double linear_error = hydrostatics_at(linear.mesh, kWigleyL, kWigleyT).volume_m3 / (4.0 / 9.0 * lbt) - 1;
  const double faired_error = hydrostatics_at(faired.mesh, kWigleyL, kWigleyT).volume_m3 / (4.0 / 9.0 * lbt) - 1;
  std::printf("Wigley 41 × 11 volume error: linear facets %+.4f %%, faired %+.4f %%\n", 100 * linear_error,
              100 * faired_error);
  EXPECT_LT(linear_error, 0.0);  // chords of a convex section lie inside it
  EXPECT_NEAR(linear_error, -0.003, 0.001);
  EXPECT_LT(std::abs(faired_error), 0.5 * std::abs(linear_error));
}

// Box barge L × B × D at draught T: ∇ = LBT, Awp = LB, C33 = ρg LB, KB = T/2
// exactly (flat plates, transom and bow plates at the end stations).
TEST(OffsetsTableBox, BargeHasLbtAndRhoGLbExactlyAndIsClosed) {
  constexpr double l = 12.0, b = 3.0, d = 2.0, t = 1.2;
  const OffsetsTable table{{0.0, 0.5 * l, l}, {0.0, 0.5 * d, d}, std::vector<double>(9, 0.5 * b)};
  const OffsetsHullMesh hull = meshed(table);
  std::printf("box: %s\n", hull.description.c_str());
  expect_closed_manifold_and_oriented(hull);
  const BoundingBox box = hull.mesh.bounds();
  EXPECT_LT((box.min - Eigen::Vector3d(0, -0.5 * b, 0)).norm(), 1e-12 * l);  // PCHIP of a constant: to rounding
  EXPECT_LT((box.max - Eigen::Vector3d(l, 0.5 * b, d)).norm(), 1e-12 * l);
  const Hydrostatics h = hydrostatics_at(hull.mesh, l, t);
  EXPECT_NEAR(h.volume_m3, l * b * t, 1e-12 * l * b * t);
  EXPECT_NEAR(h.waterplane_area_m2, l * b, 1e-12 * l * b);
  EXPECT_NEAR(h.c33_npm, kRho * kG * l * b, 1e-9 * kRho * kG * l * b);
  EXPECT_NEAR(h.centre_of_buoyancy_m.x(), 0.5 * l, 1e-12 * l);
  EXPECT_NEAR(h.centre_of_buoyancy_m.z(), 0.5 * t, 1e-12 * t);
  EXPECT_NEAR(h.wetted_surface_m2, l * b + 2 * (l + b) * t, 1e-9 * l * b);  // bottom, sides, transom, bow
}

// A form with an immersed transom, keel rise into a cut-up stern and a
// stem (zero half-breadths at the bow and below the rising keel):
//   y = B/2 · w(x) · s(z − zk(x)),  w = 1 − ((x − 0.4L)/0.6L)²  (w(0) = 5/9, w(L) = 0),
//   zk = T/2 · max(0, 1 − 4x/L)²,    s(u) = 1 − (1 − min(u, hb)/hb)² for u > 0, else 0.
// Its sectional area at draught T is A(x) = B w(x) S(T − zk(x)) with
// S(U) = U²/hb − U³/(3hb²) for U ≤ hb, 2hb/3 + (U − hb) above (∫₀ᵁ s du).
struct CutUpStern {
  static constexpr double l = 2.0, b = 0.3, t = 0.1, depth = 0.15, hb = 0.04;
  static double w(double x) { return std::max(0.0, 1 - std::pow((x - 0.4 * l) / (0.6 * l), 2)); }
  static double keel_z(double x) { return 0.5 * t * std::pow(std::max(0.0, 1 - 4 * x / l), 2); }
  static double half_breadth(double x, double z) {
    const double u = std::min(z - keel_z(x), hb);
    return u <= 0 ? 0.0 : 0.5 * b * w(x) * (1 - std::pow(1 - u / hb, 2));
  }
  static double area(double x) {
    const double u = t - keel_z(x);
    const double s = u <= hb ? u * u / hb - u * u * u / (3 * hb * hb) : 2 * hb / 3 + (u - hb);
    return b * w(x) * s;
  }
  // ∫ A dx and ∫ x A dx by composite Simpson (A is C¹ and piecewise smooth).
  static std::pair<double, double> volume_and_moment() {
    const int n = 20000;
    double v = 0, mx = 0;
    for (int i = 0; i <= n; ++i) {
      const double x = l * i / n, wt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      v += wt * area(x);
      mx += wt * x * area(x);
    }
    return {v * l / n / 3, mx * l / n / 3};
  }
};

TEST(OffsetsTableZeros, TransomKeelRiseAndStemMeshClosedWithTheFormsVolume) {
  const OffsetsTable table = sampled_table(CutUpStern::half_breadth, 0, CutUpStern::l, 41, 0, CutUpStern::depth, 31);
  ASSERT_EQ(table.half_breadth(0, 0), 0.0);    // the stern is cut up ...
  ASSERT_GT(table.half_breadth(0, 20), 0.0);   // ... to a transom
  ASSERT_EQ(table.half_breadth(40, 20), 0.0);  // stem
  const OffsetsHullMesh hull = meshed(table);
  std::printf("cut-up stern: %s\n", hull.description.c_str());
  expect_closed_manifold_and_oriented(hull);
  const Hydrostatics h = hydrostatics_at(hull.mesh, CutUpStern::l, CutUpStern::t);
  const auto [volume, moment] = CutUpStern::volume_and_moment();
  std::printf("  volume %.6e m³ (form %.6e, %+.3f %%), LCB %.5f m (form %.5f m)\n", h.volume_m3, volume,
              100 * (h.volume_m3 / volume - 1), h.centre_of_buoyancy_m.x(), moment / volume);
  EXPECT_NEAR(h.volume_m3, volume, 0.01 * volume);
  EXPECT_NEAR(h.centre_of_buoyancy_m.x(), moment / volume, 0.002 * CutUpStern::l);

  // The cutter finds one gap-free contour per station, with the form's area.
  const WaterlinePlacement placement{CutUpStern::l, {CutUpStern::t, CutUpStern::t}};
  Result<HullSections> cut = cut_sections(to_waterline_frame(hull.mesh, placement), {.stations = 20});
  ASSERT_TRUE(cut.is_ok()) << cut.status().message();
  for (const HullSection& s : cut->sections) {
    EXPECT_EQ(s.max_gap_m, 0.0) << "x = " << s.x_m;
    EXPECT_NEAR(s.area_m2, CutUpStern::area(s.x_m), 0.02 * CutUpStern::area(0.4 * CutUpStern::l)) << "x = " << s.x_m;
  }
}

// A bulb below and a flared stem above that do not overlap: station 2 has
// beam only at the keel waterline, station 3 only at the top one. Splitting
// the quads between them along the other diagonal would leave the line
// (2, z1)–(3, z1) on the centre plane in four triangles (non-manifold);
// the chosen diagonals keep every edge in exactly two. Faired, the sections
// in between have two lobes meeting at z1 (PCHIP is zero there and positive
// above and below), so the surface touches the centre plane along that line
// as the header says: no open edge, still a valid hull for hydrostatics.
TEST(OffsetsTableZeros, BulbBelowAndFlareAboveThatDoNotOverlapStayClosed) {
  const OffsetsTable table{{0, 1, 2, 3}, {0, 1, 2}, {1, 1, 1, /**/ 1, 1, 1, /**/ 1, 0, 0, /**/ 0, 0, 1}};
  const OffsetsHullMesh linear = meshed(table, {.min_mesh_stations = 0, .min_mesh_waterlines = 0});
  std::printf("bulb and flare: %s\n", linear.description.c_str());
  expect_closed_manifold_and_oriented(linear);
  const OffsetsHullMesh faired = meshed(table);
  std::printf("bulb and flare: %s\n", faired.description.c_str());
  EXPECT_EQ(faired.topology.boundary_edges, 0u);
  EXPECT_TRUE(faired.topology.consistently_oriented());
  EXPECT_EQ(faired.topology.degenerate_triangles, 0u);
  for (const OffsetsHullMesh* hull : {&linear, &faired}) {
    EXPECT_GT(hydrostatics_at(hull->mesh, 3.0, 1.5).volume_m3, 0.0);
  }
}

TEST(OffsetsTableErrors, BadTablesNameTheFieldTheElementAndTheRule) {
  const OffsetsTable good = wigley_table(5, 3);
  struct Bad {
    std::string what;
    std::function<void(OffsetsTable&)> spoil;
    std::string message;
  };
  const std::vector<Bad> bad = {
      {"one station", [](OffsetsTable& t) { t.station_x_m = {0.0}; }, "station_x_m: 1 values, must have at least 2"},
      {"stations out of order", [](OffsetsTable& t) { t.station_x_m[3] = t.station_x_m[1]; },
       "station_x_m[3] = 0.25: must be strictly increasing (previous value 0.5)"},
      {"NaN waterline", [](OffsetsTable& t) { t.waterline_z_m[1] = std::nan(""); },
       "waterline_z_m[1] = nan: must be a finite number"},
      {"short half-breadths", [](OffsetsTable& t) { t.half_breadth_m.pop_back(); },
       "half_breadth_m: 14 values, must have stations × waterlines = 15"},
      {"negative half-breadth", [](OffsetsTable& t) { t.half_breadth_m[7] = -0.01; },
       "half_breadth_m[7] (station 2, waterline 1) = -0.01: must be >= 0"},
      {"infinite half-breadth", [](OffsetsTable& t) { t.half_breadth_m[4] = INFINITY; },
       "half_breadth_m[4] (station 1, waterline 1) = inf: must be a finite number"},
      {"no beam anywhere", [](OffsetsTable& t) { t.half_breadth_m.assign(15, 0.0); },
       "half_breadth_m: all zero, at least one must be > 0"},
  };
  ASSERT_TRUE(validate_offsets_table(good).is_ok());
  for (const Bad& b : bad) {
    OffsetsTable t = good;
    b.spoil(t);
    Result<OffsetsHullMesh> hull = mesh_offsets_table(t);
    ASSERT_FALSE(hull.is_ok()) << b.what;
    EXPECT_EQ(hull.status().code(), StatusCode::kInvalidArgument) << b.what;
    EXPECT_EQ(hull.status().message(), b.message) << b.what;
  }
}

// The Wigley case of tests/validation/seakeeping_test.cc, with the hull as
// data/geometry/wigley.stl.gz or as the 41 × 12 offsets table: the same hydrostatics
// (both are the parabolic form; the STL within 1e-3 B, hull_data_geometry
// test) and heave and pitch RAOs within a few per cent.
v1::CaseSpec wigley_case(double froude_number) {
  v1::CaseSpec spec;
  spec.set_name("wigley");
  v1::Hull* h = spec.mutable_hull();
  h->set_lpp_m(kWigleyL);
  h->set_beam_m(kWigleyB);
  h->set_draught_aft_m(kWigleyT);
  h->set_draught_fore_m(kWigleyT);
  h->set_block_coefficient(4.0 / 9.0);
  h->set_radius_of_gyration_pitch_m(0.25 * kWigleyL);
  h->set_lcg_m(0.5 * kWigleyL);
  h->set_scale_ratio(1.0);
  spec.mutable_operation()->set_froude_number(froude_number);
  spec.mutable_motions()->set_mode(v1::MOTIONS_STRIP_THEORY);
  return spec;
}

std::unique_ptr<FrequencyDomainAnalysis> analysis(const v1::CaseSpec& spec) {
  Result<std::unique_ptr<FrequencyDomainAnalysis>> a = FrequencyDomainAnalysis::build(spec, {});
  EXPECT_TRUE(a.is_ok()) << a.status().message();
  return a.is_ok() ? std::move(*a) : nullptr;
}

TEST(OffsetsTableSeakeeping, WigleyOffsetsAndWigleyStlGiveTheSameHeaveAndPitchRaos) {
  constexpr double fn = 0.2;
  v1::CaseSpec stl_case = wigley_case(fn), offsets_case = wigley_case(fn);
  v1::StlHull* stl = stl_case.mutable_motions()->mutable_geometry()->mutable_stl();
  stl->set_path(std::string(SEAPROP_DATA_DIR) + "/geometry/wigley.stl.gz");
  stl->set_scale_ratio(1.0);
  stl->set_ap_x_m(-0.5 * kWigleyL);  // STL origin at midships on the waterline
  const OffsetsTable table = wigley_table_with_freeboard();
  v1::OffsetsHull* o = offsets_case.mutable_motions()->mutable_geometry()->mutable_offsets();
  o->mutable_station_x_m()->Add(table.station_x_m.begin(), table.station_x_m.end());
  o->mutable_waterline_z_m()->Add(table.waterline_z_m.begin(), table.waterline_z_m.end());
  o->mutable_half_breadth_m()->Add(table.half_breadth_m.begin(), table.half_breadth_m.end());
  o->set_scale_ratio(1.0);
  const auto from_stl = analysis(stl_case), from_offsets = analysis(offsets_case);
  ASSERT_TRUE(from_stl && from_offsets);
  for (const std::string& n : from_offsets->notes()) std::printf("  note: %s\n", n.c_str());
  const std::vector<std::string>& notes = from_offsets->notes();
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
    return n.starts_with("geometry: offsets table 41 stations × 12 waterlines, faired (PCHIP) to 161 × 45");
  }));
  const Hydrostatics &hs = from_stl->hydrostatics(), &ho = from_offsets->hydrostatics();
  EXPECT_NEAR(ho.volume_m3, hs.volume_m3, 0.005 * hs.volume_m3);
  EXPECT_NEAR(ho.c33_npm, hs.c33_npm, 0.005 * hs.c33_npm);
  EXPECT_NEAR(ho.c55_nm, hs.c55_nm, 0.01 * hs.c55_nm);
  std::printf("Wigley Fn %.1f    λ/L | heave STL  offsets | pitch/(kζ) STL  offsets\n", fn);
  for (double lambda_over_l : {0.8, 1.2, 1.6, 2.0, 3.0}) {
    const double omega = std::sqrt(kG * kTwoPi / (lambda_over_l * kWigleyL));
    Result<FrequencyDomainRow> rs = from_stl->at(omega), ro = from_offsets->at(omega);
    ASSERT_TRUE(rs.is_ok() && ro.is_ok());
    const double k = rs->strip.wavenumber_radpm;
    const double heave_s = std::abs(rs->strip.heave_per_amplitude), heave_o = std::abs(ro->strip.heave_per_amplitude);
    const double pitch_s = std::abs(rs->strip.pitch_per_amplitude) / k,
                 pitch_o = std::abs(ro->strip.pitch_per_amplitude) / k;
    std::printf("                  %4.1f |     %.4f   %.4f |          %.4f   %.4f\n", lambda_over_l, heave_s, heave_o,
                pitch_s, pitch_o);
    EXPECT_NEAR(heave_o, heave_s, 0.03 * std::max(heave_s, 0.2)) << "λ/L " << lambda_over_l;
    EXPECT_NEAR(pitch_o, pitch_s, 0.03 * std::max(pitch_s, 0.2)) << "λ/L " << lambda_over_l;
  }
}

// A table at 1:2 in a case at 1:4 is halved about the AP on the keel
// (StlHull's scale_ratio rule): a 12 × 3 × 2 m box becomes 6 × 1.5 × 1 m,
// and at the case's 0.6 m draught displaces ρ·6·1.5·0.6 (C33 = ρg·6·1.5).
TEST(OffsetsTableSeakeeping, TableAtAnotherScaleIsScaledToTheCase) {
  v1::CaseSpec spec;
  spec.set_name("box");
  v1::Hull* h = spec.mutable_hull();
  h->set_lpp_m(6.0);
  h->set_beam_m(1.5);
  h->set_draught_aft_m(0.6);
  h->set_draught_fore_m(0.6);
  h->set_block_coefficient(0.95);
  h->set_scale_ratio(4.0);
  spec.mutable_fluid()->set_water_density_kgpm3(kRho);
  spec.mutable_operation()->set_speed_mps(0.5);
  spec.mutable_motions()->set_mode(v1::MOTIONS_STRIP_THEORY);
  v1::OffsetsHull* o = spec.mutable_motions()->mutable_geometry()->mutable_offsets();
  for (double x : {0.0, 6.0, 12.0}) o->add_station_x_m(x);
  for (double z : {0.0, 2.0}) o->add_waterline_z_m(z);
  for (int k = 0; k < 6; ++k) o->add_half_breadth_m(1.5);
  o->set_scale_ratio(2.0);
  const auto a = analysis(spec);
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->hydrostatics().volume_m3, 6.0 * 1.5 * 0.6, 1e-12 * 5.4);
  EXPECT_NEAR(a->hydrostatics().c33_npm, kRho * kG * 6.0 * 1.5, 1e-12 * kRho * kG * 9.0);
  EXPECT_NEAR(a->hydrostatics().centre_of_buoyancy_m.x(), 3.0, 1e-12 * 6.0);
}

}  // namespace
}  // namespace seaprop
