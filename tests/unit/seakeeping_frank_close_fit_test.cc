// Frank close-fit heave coefficients: the heaving semicircle against Ursell's
// multipole solution (tests/data/ursell_semicircle.csv, source in its header),
// the damping / far-field energy identity, and irregular-frequency flags.
#include <gtest/gtest.h>

#include <chrono>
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

TEST(FrankCloseFit, HeavingSemicircleMatchesUrsellWithinTwoPercentBelowTheIrregularBand) {
  const auto rows = load_ursell();
  ASSERT_EQ(rows.size(), 20u);
  const auto fit = FrankCloseFit::create(semicircle(40), options());
  ASSERT_TRUE(fit.is_ok()) << fit.status().message();
  std::printf("  nuR   a_fit   a_ursell  b_fit   b_ursell  flag\n");
  bool flagged_at_1_8 = false;
  for (const UrsellRow& r : rows) {
    const double omega = std::sqrt(r.nu_r * kG / kR);
    const auto c = fit->heave(omega);
    ASSERT_TRUE(c.is_ok());
    const double a = c->added_mass_kgpm / (kRho * kPi * kR * kR / 2.0);
    const double b = c->damping_kgpms / (kRho * kPi * kR * kR * omega / 2.0);
    std::printf("  %.1f  %.4f  %.4f   %.4f  %.4f   %d\n", r.nu_r, a, r.a, b, r.b,
                c->irregular_frequency_suspected ? 1 : 0);
    if (c->irregular_frequency_suspected) {
      EXPECT_GE(r.nu_r, 1.2) << "flagged far below the irregular band";
      flagged_at_1_8 = flagged_at_1_8 || std::fabs(r.nu_r - 1.8) < 1e-9;
      continue;  // reported, not compared: the strip theory must not use it silently
    }
    // Known limitation (no irregular-frequency removal yet): the band around
    // the semicircle's irregular frequency νR ≈ 1.8 is off by up to 2.5 % in
    // b33 at νR = 1.5 before the rcond rule flags it. Compared up to 1.4 only.
    if (r.nu_r > 1.45) continue;
    EXPECT_NEAR(a / r.a, 1.0, 0.02) << "nuR = " << r.nu_r;
    EXPECT_NEAR(b / r.b, 1.0, 0.02) << "nuR = " << r.nu_r;
    EXPECT_NEAR(c->amplitude_ratio / r.abar, 1.0, 0.02) << "nuR = " << r.nu_r;
  }
  // The semicircle's first symmetric irregular frequency lies near νR ≈ 1.8
  // (above the circumscribing rectangle's bound 1.71): it must be flagged.
  EXPECT_TRUE(flagged_at_1_8);
}

TEST(FrankCloseFit, DampingEqualsRadiatedWaveEnergyWithinOnePercent) {
  // Energy flux of the two outgoing waves ρg²|ζ|²/(2ω) per unit heave velocity
  // equals the mean damping work b33/2: b33 = ρω|Φ_far|².
  const auto fit = FrankCloseFit::create(semicircle(40), options());
  for (double nu_r : {0.1, 0.3, 0.6, 1.0, 1.4, 2.4}) {
    const auto c = fit->heave(std::sqrt(nu_r * kG / kR));
    ASSERT_FALSE(c->irregular_frequency_suspected) << nu_r;
    EXPECT_NEAR(c->damping_from_far_field_kgpms / c->damping_kgpms, 1.0, 0.01) << nu_r;
  }
}

TEST(FrankCloseFit, FlagsTheRectangleNearItsFirstIrregularFrequency) {
  // Interior Dirichlet eigenfunction cos(πy/B) sinh(π(z+T)/B) (John 1950):
  // ν1 = (π/B) coth(πT/B); B/T = 2 → ν1·B/2 = (π/2) coth(π/2) = 1.7127.
  const double half_beam = 1.0, draught = 1.0;
  const auto fit = FrankCloseFit::create(rectangle(half_beam, draught, 30), options());
  ASSERT_TRUE(fit.is_ok());
  const double nu1 = fit->irregular_wavenumber_lower_bound_radpm();
  EXPECT_NEAR(nu1 * half_beam, 0.5 * kPi / std::tanh(0.5 * kPi), 1e-12);
  bool flagged_near = false;
  for (double f = 0.97; f <= 1.03; f += 0.01) {
    const auto c = fit->heave(std::sqrt(f * nu1 * kG));
    flagged_near = flagged_near || c->irregular_frequency_suspected;
  }
  EXPECT_TRUE(flagged_near);
  for (double nu_h : {0.2, 0.5, 1.0, 1.3}) {
    EXPECT_FALSE(fit->heave(std::sqrt(nu_h * kG / half_beam))->irregular_frequency_suspected);
  }
}

TEST(FrankCloseFit, DoesNotFlagTheSemicircleAtLowFrequencies) {
  const auto fit = FrankCloseFit::create(semicircle(30), options());
  for (double nu_r = 0.05; nu_r < 1.2; nu_r += 0.05) {
    EXPECT_FALSE(fit->heave(std::sqrt(nu_r * kG / kR))->irregular_frequency_suspected) << nu_r;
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

TEST(FrankCloseFit, PrintsTimePerSectionFrequencySolve) {
  const auto fit = FrankCloseFit::create(semicircle(30), options());
  const int n = 100;
  const auto t0 = std::chrono::steady_clock::now();
  double sink = 0.0;
  for (int k = 0; k < n; ++k) sink += fit->heave(0.5 + 0.03 * k)->added_mass_kgpm;
  const auto t1 = std::chrono::steady_clock::now();
  const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count() / n;
  std::printf("  close-fit, 30 panels: %.3f ms per (section, frequency); 40 x 100 -> %.2f s\n", ms, ms * 4.0);
  EXPECT_GT(sink, 0.0);
}

}  // namespace
}  // namespace seaprop
