// Submerged (bulb) sections in the close-fit and the strip theory: the
// submerged circle against independent values — the rigid-wall and φ = 0
// image series at the frequency limits, the deep-submergence dipole damping,
// the energy identity, Green's-theorem (Haskind) check of the panel
// potentials, the Froude–Krylov integral in closed form and G. I. Taylor's
// small-body force — then the DTC's four bulb stations through the strip
// theory with and without them.
//
// Discretisation: constant-strength flat panels with midpoint collocation
// carry an O(1/N) bias in the potential (a circle in unbounded fluid, no free
// surface, the same exact panel integrals: a33/ρπR² = 1.0317, 1.0166, 1.0085,
// 1.0043 with 40, 80, 160, 320 panels round it); it is the method's, not the
// submerged case's (the surface-piercing semicircle has it too). The tests
// that compare with exact values therefore either allow it or remove it by
// Richardson extrapolation from N and 2N panels per half, 2·c(2N) − c(N).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/common/constants.h"
#include "engine/hull/hull_mesh.h"
#include "engine/hull/hydrostatics.h"
#include "engine/hull/sections.h"
#include "engine/hull/stl_reader.h"
#include "engine/seakeeping/added_resistance.h"
#include "engine/seakeeping/frank_close_fit.h"
#include "engine/seakeeping/strip_sections.h"
#include "engine/seakeeping/strip_theory.h"

namespace seaprop {
namespace {

using Complex = std::complex<double>;

constexpr double kG = 9.81, kRho = 1000.0, kR = 1.0;

// Circle of radius R, centre at depth h, lowest centreplane point → highest,
// `panels` equal-angle panels on the starboard half.
SectionContour submerged_circle(double depth_m, int panels) {
  SectionContour c;
  c.kind = SectionContourKind::kSubmerged;
  for (int k = 0; k <= panels; ++k) {
    const double t = kPi * k / panels;
    c.points.push_back({kR * std::sin(t), -depth_m - kR * std::cos(t)});
  }
  c.points.front().y_m = 0.0;
  c.points.back().y_m = 0.0;
  return c;
}

FrankCloseFitOptions options() {
  FrankCloseFitOptions o;
  o.gravity_mps2 = kG;
  o.density_kgpm3 = kRho;
  return o;
}

FrankCloseFit fit_circle(double depth_m, int panels) {
  Result<FrankCloseFit> fit = FrankCloseFit::create(submerged_circle(depth_m, panels), options());
  EXPECT_TRUE(fit.is_ok()) << fit.status().message();
  return std::move(*fit);
}

double omega_at(double nu_r) { return std::sqrt(nu_r * kG / kR); }

// Heave added mass of a circle (radius R, centre at depth h) below a plane
// z = 0 on which ∂φ/∂z = 0 (wall_sign +1: the free surface as ν → 0) or
// φ = 0 (wall_sign −1: ν → ∞), by successive images (Milne-Thomson,
// Theoretical Hydrodynamics §8.x circle theorem, and the plane mirror): a
// vertical dipole μn at distance sn above the centre has its plane image at
// 2h − sn (strength ∓μn for the two conditions) and that image's image in
// the circle at s(n+1) = R²/(2h − sn) with μ(n+1) = ±μn R²/(2h − sn)² (the
// circle theorem flips an axial dipole once more). Taylor's added-mass
// theorem for the dipoles inside the body: a33 = ρ(2πΣμn − πR²), μ0 = R²
// (unit velocity). The series is geometric with ratio ≈ (R/2h)².
double image_series_added_mass(double depth_m, double wall_sign) {
  double s = 0.0, mu = kR * kR, total = 0.0;
  for (int n = 0; n < 200 && std::fabs(mu) > 1e-16; ++n) {
    total += mu;
    const double d = 2.0 * depth_m - s;
    mu *= wall_sign * kR * kR / (d * d);
    s = kR * kR / d;
  }
  return kRho * (2.0 * kPi * total - kPi * kR * kR);
}

// Deep submergence: the heave potential is the dipole R²·∂G/∂ζ at the
// centre, whose far field is −2πiνR²e^(−νh)·e^(νz)e^(iν|y|) (pulsating_source.h),
// so b33 = ρω|Φ_far|² = 4π²ρων²R⁴e^(−2νh) (Ogilvie 1963, "First- and
// second-order forces on a cylinder submerged under a free surface", JFM 16,
// leading term in R/h; Wehausen & Laitone 1960 §13 for the dipole's wave).
double dipole_damping(double depth_m, double omega) {
  const double nu = omega * omega / kG;
  return 4.0 * kPi * kPi * kRho * omega * nu * nu * std::pow(kR, 4) * std::exp(-2.0 * nu * depth_m);
}

TEST(SubmergedSection, CircleIsSolvedWithoutLidAndNeverFlaggedIrregular) {
  // A fully submerged body has no irregular frequencies (its interior
  // Dirichlet problem has none): no lid, the flags stay false and the
  // collocation matrix stays well conditioned through a wide band
  // (rcond 0.04–0.4 on these circles; the surface-piercing semicircle's plain
  // system is singular at νR = 1.82).
  for (double depth : {1.1, 2.0}) {
    const FrankCloseFit fit = fit_circle(depth, 40);
    EXPECT_TRUE(fit.submerged());
    EXPECT_EQ(fit.lid_panel_count(), 0);
    EXPECT_TRUE(std::isinf(fit.irregular_wavenumber_lower_bound_radpm()));
    for (double nu_r = 0.1; nu_r <= 6.0; nu_r += 0.1) {
      Result<SectionHeaveCoefficients> c = fit.heave(omega_at(nu_r));
      ASSERT_TRUE(c.is_ok());
      EXPECT_FALSE(c->irregular_frequency_suspected || c->irregular_frequency_suppressed ||
                   c->above_irregular_frequency_bound);
      EXPECT_GT(c->rcond, 0.02) << depth << " " << nu_r;
    }
  }
}

TEST(SubmergedSection, AddedMassTendsToTheRigidWallAndZeroPotentialImageValues) {
  // ν → 0: ∂φ/∂z = νφ → 0 on the free surface (the net source strength of a
  // closed body is zero, so the 2-D ln ν term drops out); ν → ∞: φ → 0.
  // Richardson-extrapolated from 40 and 80 panels per half; unextrapolated
  // the 80-panel value is within its 1/N bias (≤ 1.2 % here).
  for (double depth : {1.5, 2.0, 8.0}) {
    const FrankCloseFit coarse = fit_circle(depth, 40), fine = fit_circle(depth, 80);
    const double rigid = image_series_added_mass(depth, 1.0), zero = image_series_added_mass(depth, -1.0);
    const double low = omega_at(1e-5), high = omega_at(100.0);
    const double a_low = 2.0 * fine.heave(low)->added_mass_kgpm - coarse.heave(low)->added_mass_kgpm;
    const double a_high = 2.0 * fine.heave(high)->added_mass_kgpm - coarse.heave(high)->added_mass_kgpm;
    std::printf("h/R %.1f: a33/ρπR² ν→0 %.5f (images %.5f), νR = 100 %.5f (images, ν → ∞: %.5f)\n", depth,
                a_low / (kRho * kPi), rigid / (kRho * kPi), a_high / (kRho * kPi), zero / (kRho * kPi));
    EXPECT_NEAR(a_low / rigid, 1.0, 0.002) << depth;
    EXPECT_NEAR(fine.heave(low)->added_mass_kgpm / rigid, 1.0, 0.012) << depth;
    // At νR = 100 the body is still O(1/ν) from the ν → ∞ limit: the
    // correction potential (1/ν)·∂φ/∂z on z = 0 is ~R²/(νh²) at the surface
    // and reaches the body weakened by R/h, i.e. a relative R²/(νh³).
    EXPECT_NEAR(a_high / zero, 1.0, 0.002 + kR * kR / (100.0 / kR * std::pow(depth, 3))) << depth;
  }
  // The free surface's image effect: above ρπR² at ν → 0, below at ν → ∞,
  // both tending to ρπR² as h/R grows (the infinite-fluid value).
  EXPECT_NEAR(image_series_added_mass(2.0, 1.0) / (kRho * kPi), 1.0 + 2.0 / 16.0, 0.02);
  EXPECT_NEAR(image_series_added_mass(50.0, 1.0) / (kRho * kPi), 1.0, 1e-3);
  EXPECT_NEAR(image_series_added_mass(50.0, -1.0) / (kRho * kPi), 1.0, 1e-3);
}

TEST(SubmergedSection, AddedMassTurnsNegativeForASmallSubmergence) {
  // Ogilvie (1963) found negative heave added mass over a band of
  // frequencies when the submergence is small against the diameter (as
  // cited by McIver & Evans 1984, J. Eng. Math. 18, "The occurrence of
  // negative added mass ..."); at a deep submergence it stays positive.
  const FrankCloseFit shallow = fit_circle(1.1, 40), deep = fit_circle(4.0, 40);
  double shallow_min = 1e300, deep_min = 1e300;
  for (double nu_r = 0.2; nu_r <= 3.0; nu_r += 0.05) {
    shallow_min = std::min(shallow_min, shallow.heave(omega_at(nu_r))->added_mass_kgpm);
    deep_min = std::min(deep_min, deep.heave(omega_at(nu_r))->added_mass_kgpm);
  }
  std::printf("min a33/ρπR² over νR 0.2–3: h/R 1.1 %.4f, h/R 4 %.4f\n", shallow_min / (kRho * kPi),
              deep_min / (kRho * kPi));
  EXPECT_LT(shallow_min, 0.0);
  EXPECT_GT(deep_min, 0.8 * kRho * kPi);
}

TEST(SubmergedSection, DeeplySubmergedDampingIsTheDipoleValue) {
  // Against 4π²ρων²R⁴e^(−2νh) (leading order in R/h): within 3 % at
  // h/R = 8 and 12 % at h/R = 4 with 80 panels per half — the deviation is
  // the dipole's interaction with its free-surface images, O((R/h)²), so it
  // must shrink as the circle goes deeper.
  const FrankCloseFit at8 = fit_circle(8.0, 80), at4 = fit_circle(4.0, 80);
  double worst8 = 0.0, worst4 = 0.0;
  for (double nu_r : {0.02, 0.05, 0.1, 0.2, 0.5, 1.0}) {
    const double w = omega_at(nu_r);
    const double r8 = at8.heave(w)->damping_kgpms / dipole_damping(8.0, w);
    const double r4 = at4.heave(w)->damping_kgpms / dipole_damping(4.0, w);
    std::printf("νR %.2f: b33/dipole h/R 8 %.4f, h/R 4 %.4f\n", nu_r, r8, r4);
    worst8 = std::max(worst8, std::fabs(r8 - 1.0));
    worst4 = std::max(worst4, std::fabs(r4 - 1.0));
  }
  EXPECT_LT(worst8, 0.03);
  EXPECT_LT(worst4, 0.12);
  EXPECT_LT(worst8, 0.5 * worst4);
}

TEST(SubmergedSection, DampingEqualsTheRadiatedWaveEnergy) {
  // b33 from the pressure (panel potentials) against ρω|Φ_far|² from the
  // source strengths: within 1 % at 40 panels per half, and the difference
  // (the potential's 1/N bias) halves with twice the panels.
  for (double depth : {1.1, 1.5, 3.0}) {
    const FrankCloseFit coarse = fit_circle(depth, 40), fine = fit_circle(depth, 80);
    for (double nu_r : {0.05, 0.2, 0.5, 1.0, 3.0}) {
      if (nu_r * depth > 5.0) continue;  // b33 ~ e^(−2νh): nothing left to compare
      const auto c = coarse.heave(omega_at(nu_r)), f = fine.heave(omega_at(nu_r));
      if (c->damping_from_far_field_kgpms < 1e-3 * dipole_damping(0.0, omega_at(nu_r))) continue;  // near a zero
      const double dc = c->damping_from_far_field_kgpms / c->damping_kgpms - 1.0;
      const double df = f->damping_from_far_field_kgpms / f->damping_kgpms - 1.0;
      EXPECT_LT(std::fabs(dc), 0.01) << depth << " " << nu_r;
      EXPECT_LT(std::fabs(df), 0.6 * std::fabs(dc) + 1e-4) << depth << " " << nu_r;
    }
  }
}

TEST(SubmergedSection, PanelPotentialsSatisfyGreensTheoremWithTheIncidentWave) {
  // Haskind's identity: with the incident potential φ0 = e^(νz)e^(iνy) and
  // the heave radiation potential φ (∂φ/∂n = n_z, n into the fluid), Green's
  // second identity over the fluid leaves only the body and the far field
  // at y → −∞, where φ0 meets the outgoing wave: ∮(φ0 n_z − φ ∂φ0/∂n) ds =
  // iΦ_far. The body integral uses the panel potentials, the far field the
  // source strengths: two independent routes to the exciting force.
  for (double depth : {1.2, 2.0}) {
    const FrankCloseFit fit = fit_circle(depth, 60);
    for (double nu_r : {0.1, 0.4, 1.0}) {
      const double nu = nu_r / kR;
      Result<HeaveRadiationSolution> s = fit.heave_solution(omega_at(nu_r));
      ASSERT_TRUE(s.is_ok());
      Complex body = 0.0;
      for (std::size_t j = 0; j < fit.panels().size(); ++j) {
        const FrankCloseFit::Panel& p = fit.panels()[j];
        for (double side : {1.0, -1.0}) {  // starboard panel, port mirror (n_y → −n_y)
          const Complex phi0 = std::exp(Complex(nu * p.zm, nu * side * p.ym));
          const Complex dphi0_dn = nu * phi0 * Complex(p.nz, side * p.ny);
          body += p.length * (phi0 * p.nz - s->panel_potential[j] * dphi0_dn);
        }
      }
      const Complex far = Complex(0.0, 1.0) * s->coefficients.far_field_potential;
      EXPECT_LT(std::abs(body - far), 0.015 * std::abs(far)) << depth << " " << nu_r;
    }
  }
}

TEST(SubmergedSection, FroudeKrylovIntegralIsTheDisplacedVolumeTerm) {
  // Divergence theorem: ∮e^(kz)n_z ds = k∬e^(kz)dA = 2πR·I1(kR)·e^(−kh) for
  // the circle (n out of the body); 0 at k = 0 (no waterplane) and → πR²k
  // e^(−kh) for a small section. The 60-panel inscribed polygon is within
  // 0.1 % of the circle's area.
  const double depth = 2.5;
  const FrankCloseFit fit = fit_circle(depth, 60);
  EXPECT_NEAR(fit.froude_krylov_heave_integral_m(0.0), 0.0, 1e-12);
  for (double k : {0.01, 0.1, 0.5, 2.0}) {
    const double exact = kTwoPi * kR * std::cyl_bessel_i(1.0, k * kR) * std::exp(-k * depth);
    EXPECT_NEAR(fit.froude_krylov_heave_integral_m(k) / exact, 1.0, 1.5e-3) << k;
  }
  const double k = 0.01;
  EXPECT_NEAR(fit.froude_krylov_heave_integral_m(k) / (kPi * kR * kR * k * std::exp(-k * depth)), 1.0, 1.5e-3);
  // The strip theory's exact polygon integral agrees with the close-fit's quadrature.
  const SectionContour c = submerged_circle(depth, 60);
  EXPECT_NEAR(froude_krylov_integral_m(c, 0.5), fit.froude_krylov_heave_integral_m(0.5), 1e-9);
}

TEST(SubmergedSection, SmallDeepCircleFeelsTaylorsForce) {
  // G. I. Taylor (1928): a body small against the wave feels the incident
  // pressure gradient on its own volume plus its added mass (and damping)
  // times the incident acceleration −ω²ζe^(−kh): the strip theory's
  // sectional force −ρgζ·FK + ρω²ζ·D (strip_theory.h, U = 0) tends to
  // −ω²ζe^(−kh)(ρA + a33) + iωζe^(−kh)b33 (e^(+iωt)), i.e. D → −t33/ρ·e^(−kh).
  const double depth = 4.0, k = 0.05 / kR, omega = std::sqrt(k * kG);
  std::unique_ptr<SectionHydrodynamics> h = close_fit_hydrodynamics(fit_circle(depth, 60));
  Result<SectionWaveLoads> l = h->loads(omega, k);
  ASSERT_TRUE(l.is_ok());
  const double decay = std::exp(-k * depth);
  const Complex force = -kRho * kG * l->froude_krylov_integral_m + kRho * omega * omega * l->diffraction_integral;
  const double area = submerged_circle(depth, 60).area_m2();
  const Complex taylor = decay * Complex(-omega * omega * (kRho * area + l->added_mass_kgpm), omega * l->damping_kgpms);
  std::printf("small circle kR 0.05, h/R 4: force/ζ %.4f%+.4fi N/m, Taylor %.4f%+.4fi N/m\n", force.real(), force.imag(),
              taylor.real(), taylor.imag());
  EXPECT_LT(std::abs(force - taylor), 0.01 * std::abs(taylor));
}

TEST(SubmergedSection, RejectsMalformedSubmergedContours) {
  SectionContour touching = submerged_circle(1.0, 10);  // top on z = 0
  EXPECT_FALSE(FrankCloseFit::create(touching, options()).is_ok());
  SectionContour reversed = submerged_circle(2.0, 10);
  std::reverse(reversed.points.begin(), reversed.points.end());
  const auto r = FrankCloseFit::create(reversed, options());
  ASSERT_FALSE(r.is_ok());
  EXPECT_NE(r.status().message().find("anticlockwise"), std::string::npos) << r.status().message();
  SectionContour open = submerged_circle(2.0, 10);
  open.points.back().y_m = 0.2;
  EXPECT_FALSE(FrankCloseFit::create(open, options()).is_ok());
  SectionContour two_points;
  two_points.kind = SectionContourKind::kSubmerged;
  two_points.points = {{0.0, -2.0}, {0.0, -1.0}};
  EXPECT_FALSE(FrankCloseFit::create(two_points, options()).is_ok());
  // The same points as a surface-piercing contour are rejected for not
  // reaching the waterline, as before.
  SectionContour not_marked = submerged_circle(2.0, 10);
  not_marked.kind = SectionContourKind::kSurfacePiercing;
  EXPECT_FALSE(FrankCloseFit::create(not_marked, options()).is_ok());
}

// ---------------------------------------------------------------------------
// The DTC at 1:63.65, set up as bench/seakeeping_bench.cc and the DTC case
// (examples/dtc_waves_case1.yaml): data/geometry/DTC-scaled.stl.gz at 1:59.407 scaled, T =
// 0.228 m, m = 672.6 kg, LCG 2.721 m, VCG 0.314 m, kyy 1.372 m, Fn 0.139,
// ρ = 998.8 kg/m³, g = 9.81 m/s², 40 stations.

constexpr double kDtcLpp = 5.577, kDtcRho = 998.8, kDtcG = 9.81;

struct Dtc {
  HullSections sections;
  StripSections strips;
  StripTheoryInput input;  // every strip
  StripTheoryInput surface_piercing_only;
};

const Dtc& dtc() {
  static const Dtc model = [] {
    Dtc d;
    const double factor = 59.407 / 63.65;
    Result<TriangleMesh> mesh = read_stl_file(std::string(SEAPROP_DATA_DIR) + "/geometry/DTC-scaled.stl.gz");
    EXPECT_TRUE(mesh.is_ok());
    const TriangleMesh keel = scaled(*mesh, factor);
    HydrostaticsInput hin;
    hin.placement = {5.976 * factor, {0.228, 0.228}};
    hin.density_kgpm3 = kDtcRho;
    hin.gravity_mps2 = kDtcG;
    hin.reference_point_m = {2.721, 0, 0.314};
    Result<Hydrostatics> h = compute_hydrostatics(keel, hin);
    EXPECT_TRUE(h.is_ok());
    const TriangleMesh waterline = to_waterline_frame(keel, hin.placement);
    Result<HullSections> cut = cut_sections(waterline, {.stations = 40});
    EXPECT_TRUE(cut.is_ok());
    d.sections = *cut;
    StripSectionOptions so;
    so.density_kgpm3 = kDtcRho;
    so.gravity_mps2 = kDtcG;
    Result<StripSections> strips = build_strip_sections(*cut, so);
    EXPECT_TRUE(strips.is_ok()) << strips.status().message();
    d.strips = *strips;
    StripTheoryInput& in = d.input;
    in.sections = strips->sections;
    Result<std::optional<HullSection>> transom =
        transom_section(waterline, *cut, h->submerged_x_min_m, h->submerged_x_max_m);
    EXPECT_TRUE(transom.is_ok());
    if (*transom) {
      HullSections one;
      one.sections.push_back(**transom);
      Result<StripSections> t = build_strip_sections(one, so);
      EXPECT_TRUE(t.is_ok());
      if (!t->sections.empty()) in.transom = t->sections.front();
    }
    in.centre_of_gravity_x_m = hin.placement.to_waterline(hin.reference_point_m).x();
    in.mass_kg = 672.6;
    in.pitch_inertia_kgm2 = 672.6 * 1.372 * 1.372;
    in.c33_npm = h->c33_npm;
    in.c35_n = h->c35_n;
    in.c55_nm = h->c55_nm;
    in.speed_mps = 0.139 * std::sqrt(kDtcG * kDtcLpp);
    in.density_kgpm3 = kDtcRho;
    in.gravity_mps2 = kDtcG;
    d.surface_piercing_only = in;
    d.surface_piercing_only.sections.clear();
    for (std::size_t i = 0; i < strips->sections.size(); ++i) {
      if (strips->hull_sections[i].pierces_waterline) d.surface_piercing_only.sections.push_back(strips->sections[i]);
    }
    return d;
  }();
  return model;
}

TEST(SubmergedSectionDtc, BulbStationsAreClosedLoopsResampledBelowTheWater) {
  const Dtc& d = dtc();
  int bulb = 0;
  for (std::size_t i = 0; i < d.strips.hull_sections.size(); ++i) {
    const HullSection& hs = d.strips.hull_sections[i];
    if (hs.pierces_waterline) continue;
    ++bulb;
    // One loop from the lowest centreplane point to the highest, below z = 0.
    ASSERT_TRUE(is_submerged_section(hs)) << hs.x_m;
    EXPECT_EQ(hs.max_gap_m, 0.0);
    EXPECT_EQ(hs.contour.front().x(), 0.0);
    EXPECT_EQ(hs.contour.back().x(), 0.0);
    EXPECT_LT(hs.contour.front().y(), hs.contour.back().y());
    const SectionContour c = resampled_contour(hs, 30);
    EXPECT_TRUE(c.submerged());
    ASSERT_EQ(c.points.size(), 31u);
    EXPECT_EQ(c.points.back().y_m, 0.0);
    EXPECT_DOUBLE_EQ(c.points.back().z_m, hs.contour.back().y());  // the bulb's top, not clamped to z = 0
    EXPECT_DOUBLE_EQ(c.points.front().z_m, hs.contour.front().y());
    for (const SectionPoint& p : c.points) EXPECT_LT(p.z_m, 0.0);
    // 30 cosine-spaced chords of the cut keep its area within 2 %.
    EXPECT_NEAR(c.area_m2() / hs.area_m2, 1.0, 0.02) << hs.x_m;
    std::printf("bulb station x %.4f m: area %.5f m² (cut %.5f), depth of top %.2f mm, draught %.4f m\n", hs.x_m,
                c.area_m2(), hs.area_m2, -1e3 * hs.contour.back().y(), hs.draught_m);
  }
  EXPECT_EQ(bulb, 4);
  EXPECT_EQ(d.strips.submerged_sections_included, 4);
  EXPECT_EQ(d.strips.submerged_sections_left_out, 0);
  EXPECT_EQ(d.strips.sections.size(), 40u);
  EXPECT_EQ(d.surface_piercing_only.sections.size(), 36u);
  // The Lewis forms need a waterline: left out and counted there.
  StripSectionOptions lewis;
  lewis.solver = SectionSolver::kLewisUrsellTasai;
  Result<StripSections> l = build_strip_sections(d.sections, lewis);
  ASSERT_TRUE(l.is_ok());
  EXPECT_EQ(l->submerged_sections_left_out, 4);
  EXPECT_EQ(l->submerged_sections_included, 0);
}

TEST(SubmergedSectionDtc, BulbSectionJustBelowTheSurfaceConvergesWithPanels) {
  // The first bulb station's top is a fraction of a millimetre below the
  // water, where the image singularity of G is closest: 30 panels (the
  // strips' default) against 120.
  const Dtc& d = dtc();
  const HullSection* top = nullptr;
  for (const HullSection& hs : d.strips.hull_sections) {
    if (!hs.pierces_waterline && (!top || hs.contour.back().y() > top->contour.back().y())) top = &hs;
  }
  ASSERT_NE(top, nullptr);
  FrankCloseFitOptions o;
  o.density_kgpm3 = kDtcRho;
  o.gravity_mps2 = kDtcG;
  const auto coarse = FrankCloseFit::create(resampled_contour(*top, 30), o);
  const auto fine = FrankCloseFit::create(resampled_contour(*top, 120), o);
  ASSERT_TRUE(coarse.is_ok() && fine.is_ok());
  for (double lambda_over_l : {0.187, 0.303, 0.451, 1.0, 3.0}) {
    const double omega = std::sqrt(kDtcG * kTwoPi / (lambda_over_l * kDtcLpp));
    const auto c = coarse->heave(omega), f = fine->heave(omega);
    std::printf("x %.4f (top %.2f mm deep), λ/L %.3f: a33 %.4f / %.4f kg/m, b33 %.4f / %.4f kg/(m s) (30 / 120 panels)\n",
                top->x_m, -1e3 * top->contour.back().y(), lambda_over_l, c->added_mass_kgpm, f->added_mass_kgpm,
                c->damping_kgpms, f->damping_kgpms);
    EXPECT_NEAR(c->added_mass_kgpm / f->added_mass_kgpm, 1.0, 0.05) << lambda_over_l;
    EXPECT_NEAR(c->damping_kgpms, f->damping_kgpms, 0.05 * std::max(f->damping_kgpms, 0.1 * f->added_mass_kgpm * omega));
  }
}

TEST(SubmergedSectionDtc, BulbChangesTheRaosLittleAndKeepsTheLongWaveLimits) {
  const Dtc& d = dtc();
  Result<StripTheory> with = StripTheory::create(d.input);
  Result<StripTheory> without = StripTheory::create(d.surface_piercing_only);
  ASSERT_TRUE(with.is_ok() && without.is_ok());
  std::printf("DTC 1:63.65, Fn 0.139: RAOs with the 4 bulb strips (40 strips) and without (36)\n");
  std::printf("  bow reflection integral %.5f m with, %.5f m without\n", bow_reflection_integral_m(d.input.sections),
              bow_reflection_integral_m(d.surface_piercing_only.sections));
  std::printf("  %-7s %-17s %-17s %-8s %-17s %-17s %-8s\n", "λ/Lpp", "η3/ζ with", "without", "change", "η5/(kζ) with",
              "without", "change");
  for (double ratio : {0.187, 0.303, 0.451, 1.0, 1.5, 20.0}) {
    const double omega = std::sqrt(kDtcG * kTwoPi / (ratio * kDtcLpp));
    const auto a = with->solve(omega), b = without->solve(omega);
    ASSERT_TRUE(a.is_ok() && b.is_ok());
    const double k = a->wavenumber_radpm;
    const double h_with = std::abs(a->heave_per_amplitude), h_without = std::abs(b->heave_per_amplitude);
    const double p_with = std::abs(a->pitch_per_amplitude) / k, p_without = std::abs(b->pitch_per_amplitude) / k;
    const double dh = h_with / h_without - 1.0, dp = p_with / p_without - 1.0;
    std::printf("  %-7.3f %-8.4f %6.1f°  %-8.4f %6.1f°  %+6.2f%%  %-8.4f %6.1f°  %-8.4f %6.1f°  %+6.2f%%\n", ratio, h_with,
                std::arg(a->heave_per_amplitude) * 180 / kPi, h_without, std::arg(b->heave_per_amplitude) * 180 / kPi,
                100 * dh, p_with, std::arg(a->pitch_per_amplitude) * 180 / kPi, p_without,
                std::arg(b->pitch_per_amplitude) * 180 / kPi, 100 * dp);
    std::printf("          Gerritsma-Beukelman R_aw/ζ² %.1f N/m² with, %.1f without\n",
                gerritsma_beukelman(*a, d.input.sections, d.input.speed_mps),
                gerritsma_beukelman(*b, d.surface_piercing_only.sections, d.input.speed_mps));
    // The bulb is 2–3 % of the length and its strips carry no waterplane:
    // the motions change by a few per cent at most.
    EXPECT_LT(std::fabs(dh), 0.10) << ratio;
    EXPECT_LT(std::fabs(dp), 0.10) << ratio;
    if (ratio >= 20.0) {  // long-wave limits (docs/engine.md §3.2), as tests/validation/seakeeping_test.cc
      EXPECT_NEAR(h_with, 1.0, 0.03);
      EXPECT_NEAR(p_with, 1.0, 0.05);
      EXPECT_NEAR(std::arg(a->heave_per_amplitude), 0.0, 0.05);
    }
  }
}

}  // namespace
}  // namespace seaprop
