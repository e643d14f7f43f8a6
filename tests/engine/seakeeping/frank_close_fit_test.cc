// Frank close-fit heave coefficients: the heaving semicircle against Ursell's
// multipole solution (tests/data/ursell_semicircle.csv, source in its header),
// the damping / far-field energy identity, irregular-frequency removal by the
// interior lid and the detection flags of the plain formulation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/common/constants.h"
#include "engine/seakeeping/frank_close_fit.h"

namespace seaprop {
namespace {

constexpr double kG = 9.81, kRho = 1000.0, kR = 1.0;

SectionContour semicircle(int panels) {
  SectionContour c;
  for (int k = 0; k <= panels; ++k) {
    const double t = 0.5 * kPi * k / panels;
    c.points.push_back({kR * std::sin(t), -kR * std::cos(t)});
  }
  c.points.back().z_m = 0.0;
  return c;
}

SectionContour rectangle(double half_beam, double draught, int panels) {
  SectionContour c;
  const int bottom = panels / 2, side = panels - bottom;
  for (int k = 0; k < bottom; ++k) c.points.push_back({half_beam * k / bottom, -draught});
  for (int k = 0; k <= side; ++k) c.points.push_back({half_beam, -draught + draught * k / side});
  return c;
}

struct UrsellRow {
  double nu_r, a, b, abar;
};

std::vector<UrsellRow> load_ursell() {
  std::ifstream in(std::string(SEAPROP_SOURCE_DIR) + "/tests/data/ursell_semicircle.csv");
  std::vector<UrsellRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'n') continue;
    UrsellRow r{};
    char c;
    std::istringstream(line) >> r.nu_r >> c >> r.a >> c >> r.b >> c >> r.abar;
    rows.push_back(r);
  }
  return rows;
}

FrankCloseFitOptions options() {
  FrankCloseFitOptions o;
  o.gravity_mps2 = kG;
  o.density_kgpm3 = kRho;
  return o;
}

FrankCloseFitOptions plain_options() {
  FrankCloseFitOptions o = options();
  o.remove_irregular_frequencies = false;
  return o;
}

double omega_at(double nu_r) { return std::sqrt(nu_r * kG / kR); }

TEST(FrankCloseFit, HeavingSemicircleMatchesUrsellWithinTwoPercentFrom0_1To2_0) {
  // With the interior lid the semicircle's irregular frequency (the plain
  // 40-panel system is singular near νR ≈ 1.8) is gone: every row of the
  // table is compared, none is skipped.
  const auto rows = load_ursell();
  ASSERT_EQ(rows.size(), 20u);
  const auto fit = FrankCloseFit::create(semicircle(40), options());
  ASSERT_TRUE(fit.is_ok()) << fit.status().message();
  EXPECT_GT(fit->lid_panel_count(), 0);
  std::printf("  nuR   a_fit   a_ursell  err%%    b_fit   b_ursell  err%%   rcond\n");
  for (const UrsellRow& r : rows) {
    const double omega = omega_at(r.nu_r);
    const auto c = fit->heave(omega);
    ASSERT_TRUE(c.is_ok());
    const double a = c->added_mass_kgpm / (kRho * kPi * kR * kR / 2.0);
    const double b = c->damping_kgpms / (kRho * kPi * kR * kR * omega / 2.0);
    std::printf("  %.1f  %.4f  %.4f  %+.2f   %.4f  %.4f  %+.2f  %.3f\n", r.nu_r, a, r.a, 100 * (a / r.a - 1), b, r.b,
                100 * (b / r.b - 1), c->rcond);
    EXPECT_TRUE(c->irregular_frequency_suppressed);
    EXPECT_FALSE(c->irregular_frequency_suspected) << "nuR = " << r.nu_r;
    EXPECT_NEAR(a / r.a, 1.0, 0.02) << "nuR = " << r.nu_r;
    EXPECT_NEAR(b / r.b, 1.0, 0.02) << "nuR = " << r.nu_r;
    EXPECT_NEAR(c->amplitude_ratio / r.abar, 1.0, 0.02) << "nuR = " << r.nu_r;
  }
}

TEST(FrankCloseFit, WithoutTheLidTheSemicircleIsFlaggedAtItsIrregularFrequency) {
  // The plain formulation is kept as an option; its detection rule still
  // flags the band and the damping there is visibly wrong (> 10 % at νR = 1.8
  // against Ursell's 0.15007), which is what the lid removes.
  const auto fit = FrankCloseFit::create(semicircle(40), plain_options());
  ASSERT_TRUE(fit.is_ok());
  EXPECT_EQ(fit->lid_panel_count(), 0);
  const auto c = fit->heave(omega_at(1.8));
  EXPECT_TRUE(c->irregular_frequency_suspected);
  EXPECT_FALSE(c->irregular_frequency_suppressed);
  EXPECT_TRUE(c->above_irregular_frequency_bound);
  const double b = c->damping_kgpms / (kRho * kPi * kR * kR * omega_at(1.8) / 2.0);
  EXPECT_GT(std::fabs(b / 0.15007 - 1.0), 0.10);
  for (double nu_r = 0.05; nu_r < 1.2; nu_r += 0.05) {
    EXPECT_FALSE(fit->heave(omega_at(nu_r))->irregular_frequency_suspected) << nu_r;
  }
}

TEST(FrankCloseFit, DampingEqualsRadiatedWaveEnergyWithinOnePercent) {
  // Energy flux of the two outgoing waves ρg²|ζ|²/(2ω) per unit heave velocity
  // equals the mean damping work b33/2: b33 = ρω|Φ_far|². The far field sums
  // the lid sources too.
  const auto fit = FrankCloseFit::create(semicircle(40), options());
  for (double nu_r : {0.1, 0.3, 0.6, 1.0, 1.4, 1.8, 2.0, 2.4}) {
    const auto c = fit->heave(omega_at(nu_r));
    ASSERT_FALSE(c->irregular_frequency_suspected) << nu_r;
    EXPECT_NEAR(c->damping_from_far_field_kgpms / c->damping_kgpms, 1.0, 0.01) << nu_r;
  }
}

TEST(FrankCloseFit, AutomaticLidAgreesWithALidAsFineAsTheBody) {
  // Discretisation check of the lid itself (not an independent reference):
  // 40 lid panels vs the automatic 7 on the 40-panel semicircle. b33 creeps
  // up with lid refinement (−0.6 % at νR = 2.0, −1.1 % at 2.6 for the coarse
  // lid), small beside the 2 % bar against Ursell.
  FrankCloseFitOptions fine = options();
  fine.lid_panel_count = 40;
  const auto coarse_fit = FrankCloseFit::create(semicircle(40), options());
  const auto fine_fit = FrankCloseFit::create(semicircle(40), fine);
  EXPECT_EQ(fine_fit->lid_panel_count(), 40);
  for (double nu_r : {0.2, 1.0, 1.8, 2.0}) {
    const auto c = coarse_fit->heave(omega_at(nu_r));
    const auto f = fine_fit->heave(omega_at(nu_r));
    EXPECT_NEAR(c->added_mass_kgpm / f->added_mass_kgpm, 1.0, 0.002) << nu_r;
    EXPECT_NEAR(c->damping_kgpms / f->damping_kgpms, 1.0, 0.007) << nu_r;
  }
}

TEST(FrankCloseFit, TabulatedGreenFunctionMatchesTheDirectEvaluation) {
  FrankCloseFitOptions direct = options();
  direct.tabulated_green_function = false;
  const auto fast_fit = FrankCloseFit::create(semicircle(30), options());
  const auto direct_fit = FrankCloseFit::create(semicircle(30), direct);
  for (double nu_r : {0.05, 0.7, 1.8, 4.0}) {
    const auto fast = fast_fit->heave_solution(omega_at(nu_r));
    const auto ref = direct_fit->heave_solution(omega_at(nu_r));
    EXPECT_NEAR(fast->coefficients.added_mass_kgpm / ref->coefficients.added_mass_kgpm, 1.0, 1e-7) << nu_r;
    EXPECT_NEAR(fast->coefficients.damping_kgpms / ref->coefficients.damping_kgpms, 1.0, 1e-7) << nu_r;
    for (std::size_t j = 0; j < ref->panel_potential.size(); ++j) {
      EXPECT_LT(std::abs(fast->panel_potential[j] - ref->panel_potential[j]), 1e-7 * std::abs(ref->panel_potential[j]));
    }
  }
}

TEST(FrankCloseFit, FlagsTheRectangleWithoutTheLidAndSuppressesItWithTheLid) {
  // Interior Dirichlet eigenfunction cos(πy/B) sinh(π(z+T)/B) (John 1950):
  // ν1 = (π/B) coth(πT/B); B/T = 2 → ν1·B/2 = (π/2) coth(π/2) = 1.7127.
  const double half_beam = 1.0, draught = 1.0;
  const auto plain = FrankCloseFit::create(rectangle(half_beam, draught, 30), plain_options());
  const auto lid = FrankCloseFit::create(rectangle(half_beam, draught, 30), options());
  ASSERT_TRUE(plain.is_ok());
  ASSERT_TRUE(lid.is_ok());
  const double nu1 = plain->irregular_wavenumber_lower_bound_radpm();
  EXPECT_NEAR(nu1 * half_beam, 0.5 * kPi / std::tanh(0.5 * kPi), 1e-12);
  bool flagged_near = false;
  double worst_jump = 0.0;
  // Smoothness through ν1 with the lid: each b33 within 5 % of the geometric
  // mean of its neighbours (b33 falls by ~4 % per step here); without the lid
  // b33 turns negative at ν1.
  std::vector<double> b_lid;
  for (int k = 0; k <= 6; ++k) {
    const double f = 0.97 + 0.01 * k;
    const double omega = std::sqrt(f * nu1 * kG);
    const auto p = plain->heave(omega);
    const auto c = lid->heave(omega);
    flagged_near = flagged_near || p->irregular_frequency_suspected;
    EXPECT_FALSE(c->irregular_frequency_suspected) << f;
    EXPECT_TRUE(c->irregular_frequency_suppressed);
    EXPECT_TRUE(c->above_irregular_frequency_bound);
    EXPECT_GT(c->rcond, 10.0 * FrankCloseFitOptions{}.irregular_rcond_threshold_with_lid) << f;
    b_lid.push_back(c->damping_kgpms);
  }
  for (std::size_t k = 1; k + 1 < b_lid.size(); ++k) {
    worst_jump = std::max(worst_jump, std::fabs(b_lid[k] / std::sqrt(b_lid[k - 1] * b_lid[k + 1]) - 1.0));
  }
  EXPECT_TRUE(flagged_near);
  EXPECT_LT(worst_jump, 0.05);
  for (double nu_h : {0.2, 0.5, 1.0, 1.3}) {
    EXPECT_FALSE(plain->heave(std::sqrt(nu_h * kG / half_beam))->irregular_frequency_suspected);
    EXPECT_FALSE(lid->heave(std::sqrt(nu_h * kG / half_beam))->irregular_frequency_suspected);
  }
}

TEST(FrankCloseFit, DoesNotFlagTheSemicircleAtLowFrequencies) {
  const auto fit = FrankCloseFit::create(semicircle(30), options());
  for (double nu_r = 0.05; nu_r < 1.2; nu_r += 0.05) {
    EXPECT_FALSE(fit->heave(omega_at(nu_r))->irregular_frequency_suspected) << nu_r;
  }
}

TEST(FrankCloseFit, FroudeKrylovIntegralOfARectangleIsItsDecayedBottom) {
  // Only the bottom (n_z = −1, depth T) carries n_z: ∮ e^(kz) n_z ds = −B e^(−kT).
  const auto fit = FrankCloseFit::create(rectangle(3.0, 2.0, 20), options());
  for (double k : {0.0, 0.1, 0.7}) {
    EXPECT_NEAR(fit->froude_krylov_heave_integral_m(k), -6.0 * std::exp(-2.0 * k), 1e-12) << k;
  }
}

TEST(FrankCloseFit, PanelPotentialsReproduceTheAddedMassAndDamping) {
  const auto fit = FrankCloseFit::create(semicircle(20), options());
  const double omega = std::sqrt(0.8 * kG / kR);
  const auto sol = fit->heave_solution(omega);
  ASSERT_TRUE(sol.is_ok());
  ASSERT_EQ(sol->panel_potential.size(), fit->panels().size());
  std::complex<double> integral = 0.0;
  for (std::size_t j = 0; j < fit->panels().size(); ++j) {
    integral += 2.0 * sol->panel_potential[j] * fit->panels()[j].nz * fit->panels()[j].length;
  }
  EXPECT_NEAR(-kRho * integral.real(), sol->coefficients.added_mass_kgpm, 1e-9);
  EXPECT_NEAR(-kRho * omega * integral.imag(), sol->coefficients.damping_kgpms, 1e-9);
}

TEST(FrankCloseFit, RejectsMalformedContoursAndFrequencies) {
  SectionContour off_centre = semicircle(10);
  off_centre.points.front().y_m = 0.1;
  EXPECT_FALSE(FrankCloseFit::create(off_centre, options()).is_ok());
  SectionContour below_waterline = semicircle(10);
  below_waterline.points.back().z_m = -0.1;
  EXPECT_FALSE(FrankCloseFit::create(below_waterline, options()).is_ok());
  SectionContour repeated = semicircle(10);
  repeated.points.insert(repeated.points.begin() + 3, repeated.points[3]);
  EXPECT_FALSE(FrankCloseFit::create(repeated, options()).is_ok());
  const auto fit = FrankCloseFit::create(semicircle(10), options());
  EXPECT_FALSE(fit->heave(0.0).is_ok());
  EXPECT_FALSE(fit->heave(-1.0).is_ok());
}

}  // namespace
}  // namespace seaprop
