// Strip theory (STF 1970) on an analytic Wigley hull: limits, symmetry and
// resonance against values computed independently here (docs/engine.md §3.2).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <cstdio>

#include "engine/common/constants.h"
#include "engine/hull/analytic_shapes.h"
#include "engine/hull/hull_mesh.h"
#include "engine/hull/hydrostatics.h"
#include "engine/hull/sections.h"
#include "engine/seakeeping/strip_sections.h"
#include "engine/seakeeping/strip_theory.h"

namespace seaprop {
namespace {

constexpr double kL = 100.0, kB = 10.0, kT = 6.25, kRho = 1025.0, kG = 9.80665;

struct WigleyModel {
  StripTheory strip;
  Hydrostatics hydrostatics;
  StripSections strips;
};

// Parabolic Wigley (analytic_shapes.h), L/B 10, B/T 1.6, CG at the LCB on
// the waterline, kyy = 0.25 L, 40 cosine stations. The mesh's deck is at
// z = T: floated at 0.999 T so that the waterline cuts the sides, not the deck.
WigleyModel wigley(double speed_mps, SectionSolver solver) {
  const TriangleMesh mesh = wigley_mesh(kL, kB, kT, 80, 24);
  HydrostaticsInput hin;
  hin.placement = {kL, {0.999 * kT, 0.999 * kT}};
  hin.density_kgpm3 = kRho;
  hin.reference_point_m = {0.5 * kL, 0, kT};
  Result<Hydrostatics> h = compute_hydrostatics(mesh, hin);
  EXPECT_TRUE(h.is_ok());
  Result<HullSections> cut = cut_sections(to_waterline_frame(mesh, hin.placement), {.stations = 40});
  EXPECT_TRUE(cut.is_ok());
  StripSectionOptions so;
  so.solver = solver;
  so.density_kgpm3 = kRho;
  Result<StripSections> strips = build_strip_sections(*cut, so);
  EXPECT_TRUE(strips.is_ok()) << strips.status().message();
  StripTheoryInput in;
  in.sections = strips->sections;
  in.centre_of_gravity_x_m = 0.5 * kL;
  in.mass_kg = h->displacement_kg;
  in.pitch_inertia_kgm2 = h->displacement_kg * std::pow(0.25 * kL, 2);
  in.c33_npm = h->c33_npm;
  in.c35_n = h->c35_n;
  in.c55_nm = h->c55_nm;
  in.speed_mps = speed_mps;
  in.density_kgpm3 = kRho;
  in.gravity_mps2 = kG;
  Result<StripTheory> st = StripTheory::create(in);
  EXPECT_TRUE(st.is_ok()) << st.status().message();
  return {std::move(*st), *h, std::move(*strips)};
}

double omega_for_wavelength(double lambda_m) { return std::sqrt(kG * 2 * kPi / lambda_m); }

TEST(StripTheory, ZeroSpeedCouplingIsSymmetricAndEqualsTheSectionMoments) {
  const WigleyModel m = wigley(0.0, SectionSolver::kCloseFit);
  const double omega = omega_for_wavelength(kL);
  Result<StripTheoryResponse> r = m.strip.solve(omega);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  // Independent: the section coefficients straight from the 2-D solver,
  // summed over the strips with the moment arm from the CG.
  double a33 = 0, a35 = 0, a55 = 0, b33 = 0;
  for (const StripSection& s : m.strips.sections) {
    Result<SectionWaveLoads> l = s.hydrodynamics->loads(omega, omega * omega / kG);
    ASSERT_TRUE(l.is_ok());
    const double xi = s.x_m - 0.5 * kL;
    a33 += s.width_m * l->added_mass_kgpm;
    b33 += s.width_m * l->damping_kgpms;
    a35 -= s.width_m * xi * l->added_mass_kgpm;
    a55 += s.width_m * xi * xi * l->added_mass_kgpm;
  }
  std::printf("Wigley U = 0, λ = L: A33 %.4g kg (%.3f m), A35 %.4g, A53 %.4g, A55 %.4g, B33 %.4g, B35 %.4g, B53 %.4g\n",
              r->added_mass(0, 0), r->added_mass(0, 0) / m.hydrostatics.displacement_kg, r->added_mass(0, 1),
              r->added_mass(1, 0), r->added_mass(1, 1), r->damping(0, 0), r->damping(0, 1), r->damping(1, 0));
  EXPECT_NEAR(r->added_mass(0, 1), r->added_mass(1, 0), 1e-9 * std::abs(a55) / kL);
  EXPECT_NEAR(r->damping(0, 1), r->damping(1, 0), 1e-9 * std::abs(b33) * kL);
  EXPECT_NEAR(r->added_mass(0, 0), a33, 1e-9 * a33);
  EXPECT_NEAR(r->added_mass(0, 1), a35, 1e-6 * std::abs(a33) * kL);
  EXPECT_NEAR(r->added_mass(1, 1), a55, 1e-9 * a55);
  // Fore-aft symmetric hull about its CG: the coupling is small beside
  // A33·L (only the discretisation breaks the symmetry).
  EXPECT_LT(std::abs(r->added_mass(0, 1)), 0.01 * a33 * kL);
}

TEST(StripTheory, ForwardSpeedCouplingDiffersBySTFSpeedTerms) {
  // STF: A35 − A53 = −2(U/ωe²) B⁰33 and B35 − B53 = 2U A⁰33 without a
  // transom (the Wigley ends in points).
  const double U = 0.2 * std::sqrt(kG * kL);
  const WigleyModel m = wigley(U, SectionSolver::kCloseFit);
  Result<StripTheoryResponse> r = m.strip.solve(omega_for_wavelength(kL));
  ASSERT_TRUE(r.is_ok());
  const WigleyModel m0 = wigley(0.0, SectionSolver::kCloseFit);
  Result<StripTheoryResponse> r0 = m0.strip.solve(r->encounter_frequency_radps);  // same ωe at U = 0
  ASSERT_TRUE(r0.is_ok());
  const double we2 = std::pow(r->encounter_frequency_radps, 2);
  EXPECT_NEAR(r->added_mass(0, 1) - r->added_mass(1, 0), -2 * U / we2 * r0->damping(0, 0),
              1e-6 * r0->added_mass(0, 0) * kL);
  EXPECT_NEAR(r->damping(0, 1) - r->damping(1, 0), 2 * U * r0->added_mass(0, 0), 1e-6 * r0->damping(0, 0) * kL);
}

// Long waves: the ship follows the surface, η3 → ζ at the CG and
// η5 → −ikζ (bow down under the rising slope: ξ-derivative of ζe^{ikξ}),
// so |η5|/(kζ) → 1 (thesis Eqs. 66–67) with phase −90°.
TEST(StripTheory, LongWaveLimitsOfHeaveAndPitch) {
  for (double fn : {0.0, 0.2}) {
    for (SectionSolver solver : {SectionSolver::kCloseFit, SectionSolver::kLewisUrsellTasai}) {
      const WigleyModel m = wigley(fn * std::sqrt(kG * kL), solver);
      Result<StripTheoryResponse> r = m.strip.solve(omega_for_wavelength(30 * kL));
      ASSERT_TRUE(r.is_ok());
      const double heave = std::abs(r->heave_per_amplitude);
      const double pitch = std::abs(r->pitch_per_amplitude) / r->wavenumber_radpm;
      const std::complex<double> pitch_phase = r->pitch_per_amplitude / std::complex<double>(0, -r->wavenumber_radpm);
      std::printf("Wigley Fn %.1f %s λ = 30 L: |η3|/ζ %.4f (phase %+.2f°), |η5|/(kζ) %.4f (phase vs −90° %+.2f°)\n", fn,
                  solver == SectionSolver::kCloseFit ? "close-fit" : "Lewis", heave,
                  std::arg(r->heave_per_amplitude) * 180 / kPi, pitch, std::arg(pitch_phase) * 180 / kPi);
      EXPECT_NEAR(heave, 1.0, 0.02);
      EXPECT_NEAR(pitch, 1.0, 0.03);
      EXPECT_NEAR(std::arg(r->heave_per_amplitude), 0.0, 0.05);
      EXPECT_NEAR(std::arg(pitch_phase), 0.0, 0.05);
    }
  }
}

// Resonance. The wave excitation of a Wigley nearly cancels near λ ≈ L,
// so at U = 0 the heave RAO itself shows no peak; the mechanical system
// does: the heave response to a unit heave force, |[Z⁻¹]33|·C33 with
// Z = −ωe²(M + A) + iωe B + C assembled here from the returned A and B,
// peaks within 10 % of the natural frequency from C33 and m + A33(ωn).
TEST(StripTheory, HeaveResonanceNearTheNaturalPeriod) {
  const WigleyModel m = wigley(0.0, SectionSolver::kCloseFit);
  Result<NaturalPeriods> tn = m.strip.natural_periods();
  ASSERT_TRUE(tn.is_ok()) << tn.status().message();
  const double wn = 2 * kPi / tn->heave_s, mass = m.hydrostatics.displacement_kg;
  Result<StripTheoryResponse> at_n = m.strip.solve(wn);  // U = 0: ω = ωe
  ASSERT_TRUE(at_n.is_ok());
  EXPECT_NEAR(wn * wn * (mass + at_n->added_mass(0, 0)), m.hydrostatics.c33_npm, 1e-4 * m.hydrostatics.c33_npm);
  Eigen::Matrix2d M = Eigen::Matrix2d::Zero(), C;
  M(0, 0) = mass;
  M(1, 1) = mass * std::pow(0.25 * kL, 2);
  C << m.hydrostatics.c33_npm, m.hydrostatics.c35_n, m.hydrostatics.c35_n, m.hydrostatics.c55_nm;
  double best_w = 0, best = 0;
  for (int i = 0; i <= 100; ++i) {
    const double w = wn * (0.5 + i / 100.0);
    Result<StripTheoryResponse> r = m.strip.solve(w);
    ASSERT_TRUE(r.is_ok());
    const Eigen::Matrix2cd Z = (-w * w * (M + r->added_mass) + C).cast<std::complex<double>>() +
                               std::complex<double>(0, w) * r->damping.cast<std::complex<double>>();
    const double gain = std::abs(Z.inverse()(0, 0)) * m.hydrostatics.c33_npm;
    if (gain > best) best = gain, best_w = w;
  }
  std::printf("Wigley U = 0: Tn heave %.3f s, pitch %.3f s; unit-force heave gain peaks at ω = %.4f (ωn %.4f), %.3f\n",
              tn->heave_s, tn->pitch_s, best_w, wn, best);
  EXPECT_NEAR(best_w, wn, 0.10 * wn);
  EXPECT_GT(best, 1.0);  // dynamic amplification at resonance
}

// At Fn 0.2: physically plausible RAOs (no reference values for the
// parabolic Wigley at hand; the measured Wigley I of Journée 1992 is the
// modified form): small in short waves (λ/L 0.5), bounded by 2 everywhere
// (damped motions), and approaching 1 from λ/L 2 on.
TEST(StripTheory, WigleyRaosAtSpeedArePlausible) {
  const WigleyModel m = wigley(0.2 * std::sqrt(kG * kL), SectionSolver::kCloseFit);
  for (double lambda_over_l = 0.5; lambda_over_l <= 3.0; lambda_over_l += 0.25) {
    Result<StripTheoryResponse> r = m.strip.solve(omega_for_wavelength(lambda_over_l * kL));
    ASSERT_TRUE(r.is_ok());
    const double heave = std::abs(r->heave_per_amplitude);
    const double pitch = std::abs(r->pitch_per_amplitude) / r->wavenumber_radpm;
    std::printf("  Fn 0.2 λ/L %.2f: |η3|/ζ %.3f, |η5|/(kζ) %.3f\n", lambda_over_l, heave, pitch);
    EXPECT_LT(heave, 2.0);
    EXPECT_LT(pitch, 2.0);
    if (lambda_over_l <= 0.5) {
      EXPECT_LT(std::max(heave, pitch), 0.1);
    }
    if (lambda_over_l >= 2.0) {
      EXPECT_NEAR(heave, 1.0, 0.15);
      EXPECT_NEAR(pitch, 1.0, 0.15);
    }
  }
}

// The two 2-D methods are independent: close-fit panels on the cut
// sections and Lewis multipoles on the fitted forms; Wigley sections are
// close to Lewis forms, so A33 and B33 agree within 10 %.
TEST(StripTheory, CloseFitAndLewisAgreeOnTheWigley) {
  const WigleyModel cf = wigley(0.0, SectionSolver::kCloseFit);
  const WigleyModel lw = wigley(0.0, SectionSolver::kLewisUrsellTasai);
  for (double lambda_over_l : {0.5, 1.0, 2.0}) {
    const double w = omega_for_wavelength(lambda_over_l * kL);
    Result<StripTheoryResponse> a = cf.strip.solve(w), b = lw.strip.solve(w);
    ASSERT_TRUE(a.is_ok() && b.is_ok());
    std::printf("λ/L %.1f: A33 close-fit %.4g, Lewis %.4g; B33 %.4g, %.4g; |F3| %.4g, %.4g\n", lambda_over_l,
                a->added_mass(0, 0), b->added_mass(0, 0), a->damping(0, 0), b->damping(0, 0),
                std::abs(a->heave_force_per_amplitude), std::abs(b->heave_force_per_amplitude));
    EXPECT_NEAR(a->added_mass(0, 0), b->added_mass(0, 0), 0.10 * b->added_mass(0, 0));
    EXPECT_NEAR(a->damping(0, 0), b->damping(0, 0), 0.10 * b->damping(0, 0));
    EXPECT_NEAR(std::abs(a->heave_force_per_amplitude), std::abs(b->heave_force_per_amplitude),
                0.10 * std::abs(b->heave_force_per_amplitude));
  }
}

// A box barge ends in a transom: the aft cut finds it (area B·T), and with
// speed the heave damping gains STF's transom term U·a33ᴬ (at the same ωe),
// a33ᴬ computed here by close-fit on the transom's own contour.
TEST(StripTheory, BoxBargeTransomIsDetectedAndAddsItsDampingTerm) {
  const double L = 50, B = 10, T = 4, D = 8;
  const TriangleMesh keel = box_mesh(L, B, D);
  const WaterlinePlacement placement{L, {T, T}};
  const TriangleMesh mesh = to_waterline_frame(keel, placement);
  Result<HullSections> cut = cut_sections(mesh, {.stations = 24});
  ASSERT_TRUE(cut.is_ok());
  Result<std::optional<HullSection>> transom = transom_section(mesh, *cut, 0.0, L);
  ASSERT_TRUE(transom.is_ok() && transom->has_value()) << "no transom found";
  EXPECT_NEAR((*transom)->area_m2, B * T, 1e-6 * B * T);
  StripSectionOptions so;
  Result<StripSections> strips = build_strip_sections(*cut, so);
  HullSections one;
  one.sections.push_back(**transom);
  Result<StripSections> aft = build_strip_sections(one, so);
  ASSERT_TRUE(strips.is_ok() && aft.is_ok());
  const double m = 1025 * L * B * T, U = 5.0, we = 1.0;
  StripTheoryInput in;
  in.sections = strips->sections;
  in.transom = aft->sections.front();
  in.centre_of_gravity_x_m = 0.5 * L;
  in.mass_kg = m;
  in.pitch_inertia_kgm2 = m * 0.0625 * L * L;
  in.c33_npm = 1025 * kG * L * B;
  in.c55_nm = 1025 * kG * B * L * L * L / 12;
  in.speed_mps = U;
  StripTheoryInput still = in;
  still.speed_mps = 0;
  Result<StripTheory> moving = StripTheory::create(in), fixed = StripTheory::create(still);
  ASSERT_TRUE(moving.is_ok() && fixed.is_ok());
  // ω with ω + ω²U/g = ωe (deep water, head seas).
  const double w = (-1 + std::sqrt(1 + 4 * U * we / kG)) * kG / (2 * U);
  Result<StripTheoryResponse> a = moving->solve(w), b = fixed->solve(we);
  ASSERT_TRUE(a.is_ok() && b.is_ok());
  EXPECT_NEAR(a->encounter_frequency_radps, we, 1e-9);
  Result<FrankCloseFit> fit = FrankCloseFit::create(resampled_contour(**transom, so.panels), {});
  ASSERT_TRUE(fit.is_ok());
  Result<SectionHeaveCoefficients> c = fit->heave(we);
  ASSERT_TRUE(c.is_ok());
  EXPECT_NEAR(a->damping(0, 0) - b->damping(0, 0), U * c->added_mass_kgpm, 1e-6 * U * c->added_mass_kgpm);
  EXPECT_NEAR(a->added_mass(0, 0) - b->added_mass(0, 0), -U / (we * we) * c->damping_kgpms,
              1e-6 * std::abs(b->added_mass(0, 0)));
}

// Given a33 and b33, independent of frequency (the test needs no solver).
class FixedSection final : public SectionHydrodynamics {
 public:
  FixedSection(double a, double b, std::function<double(double)> froude_krylov = nullptr)
      : a_(a), b_(b), froude_krylov_(std::move(froude_krylov)) {}
  Result<SectionWaveLoads> loads(double, double k) const override {
    SectionWaveLoads l;
    l.added_mass_kgpm = a_, l.damping_kgpms = b_;
    if (froude_krylov_) l.froude_krylov_integral_m = froude_krylov_(k);
    return l;
  }

 private:
  double a_, b_;
  std::function<double(double)> froude_krylov_;
};

// The incident vertical velocity in a strip's relative velocity (the
// Gerritsma–Beukelman integrand) is the surface value times the Smith
// factor: for a surface-piercing rectangle B × T, ∮e^{kz}n_z ds/(−B) =
// e^{−kT}; for a submerged section the area mean of e^{kz}, which for a
// thin horizontal plate of area A at depth h is e^{−kh}.
TEST(StripTheory, RelativeVelocityUsesEachStripsSmithFactor) {
  const double B = 4, T = 2, A = 0.5, h = 3;
  StripTheoryInput in;
  StripSection piercing, bulb;
  piercing.x_m = 10, piercing.width_m = 20, piercing.beam_m = B, piercing.area_m2 = B * T;
  piercing.hydrodynamics = std::make_shared<FixedSection>(1e4, 1e3, [=](double k) { return -B * std::exp(-k * T); });
  bulb.x_m = 21, bulb.width_m = 2, bulb.area_m2 = A, bulb.submerged = true;
  bulb.hydrodynamics = std::make_shared<FixedSection>(1e2, 1e1, [=](double k) { return k * A * std::exp(-k * h); });
  in.sections = {piercing, bulb};
  in.centre_of_gravity_x_m = 11, in.mass_kg = 1e5, in.pitch_inertia_kgm2 = 1e7, in.c33_npm = 8e5, in.c55_nm = 3e7;
  in.speed_mps = 2;
  Result<StripTheory> st = StripTheory::create(in);
  ASSERT_TRUE(st.is_ok()) << st.status().message();
  Result<StripTheoryResponse> r = st->solve(1.3);
  ASSERT_TRUE(r.is_ok());
  const double w = 1.3, we = r->encounter_frequency_radps, k = r->wavenumber_radpm, U = in.speed_mps;
  const std::complex<double> i1(0, 1);
  const double depth[2] = {T, h};
  for (int j = 0; j < 2; ++j) {
    const double xi = in.sections[j].x_m - in.centre_of_gravity_x_m;
    const std::complex<double> body =
        i1 * we * (r->heave_per_amplitude - xi * r->pitch_per_amplitude) + U * r->pitch_per_amplitude;
    const std::complex<double> incident = i1 * w * std::exp(i1 * k * xi) * std::exp(-k * depth[j]);
    EXPECT_LT(std::abs(r->section_relative_velocity[j] - (body - incident)), 1e-12 * std::abs(incident)) << j;
  }
}

// All eight STF coefficients with forward speed and transom terms against
// the force they stand for, summed here strip by strip: the hydrodynamic
// force per unit length of a section moving vertically with w(x) is
// −(iωe − U ∂/∂x)[m̃ w], m̃ = a33 − i b33/ωe (time factor e^{iωe t}, flow
// from bow to stern), with m̃ = 0 behind the transom x_A, so that
//   F3 = −iωe ∫ m̃ w dx − U m̃_A w_A,
//   F5 = −∫ x (...) dx = iωe ∫ x m̃ w dx + U ∫ m̃ w dx + U x_A m̃_A w_A,
// for heave (w = iωe) and pitch (w = −iωe x + U, + bow down); the matrices
// then satisfy −ωe² A_j + iωe B_j = −F_j. This is the integration by parts
// STF (1970) and Faltinsen (Sea Loads, 1990, §5) do; the code uses their
// table, so the check covers its signs, in particular B35's −U²/ωe² b33ᴬ.
TEST(StripTheory, ForwardSpeedAndTransomTermsAreTheStripOperatorsForce) {
  StripTheoryInput in;
  const int n = 12;
  const double x_aft = 3.0, length = 60.0, width = length / n;
  for (int i = 0; i < n; ++i) {
    StripSection s;
    s.x_m = x_aft + (i + 0.5) * width, s.width_m = width, s.beam_m = 8;
    s.hydrodynamics = std::make_shared<FixedSection>(4.0e4 * (1.0 + 0.3 * std::sin(0.4 * i)), 3.0e4 * (1.0 + 0.1 * i));
    in.sections.push_back(s);
  }
  StripSection transom;
  transom.x_m = x_aft, transom.beam_m = 6;
  transom.hydrodynamics = std::make_shared<FixedSection>(2.5e4, 1.7e4);
  in.transom = transom;
  in.centre_of_gravity_x_m = 31.0;
  in.mass_kg = 1e6, in.pitch_inertia_kgm2 = 2e8, in.c33_npm = 5e6, in.c55_nm = 1e9;
  in.speed_mps = 6.0;
  Result<StripTheory> st = StripTheory::create(in);
  ASSERT_TRUE(st.is_ok()) << st.status().message();
  Result<StripTheoryResponse> r = st->solve(0.9);
  ASSERT_TRUE(r.is_ok());
  const double we = r->encounter_frequency_radps, U = in.speed_mps;
  const std::complex<double> i1(0, 1);
  auto tilde = [&](double a, double b) { return std::complex<double>(a, -b / we); };
  for (int mode = 0; mode < 2; ++mode) {
    auto w = [&](double xi) { return mode == 0 ? i1 * we : -i1 * we * xi + U; };
    std::complex<double> f3 = 0, f5 = 0;
    for (const StripSection& s : in.sections) {
      const double xi = s.x_m - in.centre_of_gravity_x_m;
      const SectionWaveLoads l = *s.hydrodynamics->loads(we, 0);
      const std::complex<double> mw = tilde(l.added_mass_kgpm, l.damping_kgpms) * w(xi);
      f3 += -i1 * we * mw * s.width_m;
      f5 += (i1 * we * xi * mw + U * mw) * s.width_m;
    }
    const double xa = transom.x_m - in.centre_of_gravity_x_m;
    const std::complex<double> mwa = tilde(2.5e4, 1.7e4) * w(xa);
    f3 += -U * mwa;
    f5 += U * xa * mwa;
    const std::complex<double> f[2] = {f3, f5};
    for (int row = 0; row < 2; ++row) {
      const std::complex<double> z = -we * we * r->added_mass(row, mode) + i1 * we * r->damping(row, mode);
      EXPECT_NEAR(z.real(), -f[row].real(), 1e-9 * std::abs(f[row])) << "A" << 3 + 2 * row << 3 + 2 * mode;
      EXPECT_NEAR(z.imag(), -f[row].imag(), 1e-9 * std::abs(f[row])) << "B" << 3 + 2 * row << 3 + 2 * mode;
    }
  }
}

TEST(StripTheory, FroudeKrylovIntegralOfAPolygonIsExact) {
  // Rectangle B × T: ∮e^{kz}n_z ds = −B e^{−kT} (bottom only; the sides have n_z = 0).
  SectionContour box{{{0, -2}, {3, -2}, {3, 0}}};
  EXPECT_NEAR(froude_krylov_integral_m(box, 0.0), -6.0, 1e-12);
  EXPECT_NEAR(froude_krylov_integral_m(box, 0.5), -6.0 * std::exp(-1.0), 1e-12);
  // Triangle (V) with y = 3(1 + z/2): −2∫₀³ e^{k(2y/3 − 2)} dy = −3(1 − e^{−2k})/k.
  SectionContour vee{{{0, -2}, {3, 0}}};
  EXPECT_NEAR(froude_krylov_integral_m(vee, 0.5), -3 * (1 - std::exp(-1.0)) / 0.5, 1e-12);
}

TEST(StripTheory, RejectsAnUnstableOrEmptyModel) {
  StripTheoryInput in;
  EXPECT_FALSE(StripTheory::create(in).is_ok());
}

}  // namespace
}  // namespace seaprop
