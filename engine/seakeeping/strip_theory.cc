#include "engine/seakeeping/strip_theory.h"

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "engine/common/constants.h"
#include "engine/waves/dispersion.h"

namespace seaprop {
namespace {

using Complex = std::complex<double>;
constexpr Complex kI(0.0, 1.0);

class CloseFitHydrodynamics final : public SectionHydrodynamics {
 public:
  explicit CloseFitHydrodynamics(FrankCloseFit fit) : fit_(std::move(fit)) {}

  Result<SectionWaveLoads> loads(double omega_e, double k) const override {
    ASSIGN_OR_RETURN(auto solution, fit_.heave_solution(omega_e));
    SectionWaveLoads out;
    out.added_mass_kgpm = solution.coefficients.added_mass_kgpm;
    out.damping_kgpms = solution.coefficients.damping_kgpms;
    out.irregular_frequency_suspected = solution.coefficients.irregular_frequency_suspected;
    // ψ3 (e^{+iωt}) = conj(φ̂ of the close-fit's e^{−iωt}); both sides, as
    // its own pressure integral (midpoint potential × panel length).
    const auto& panels = fit_.panels();
    for (std::size_t j = 0; j < panels.size(); ++j) {
      out.diffraction_integral +=
          2.0 * std::conj(solution.panel_potential[j]) * std::exp(k * panels[j].zm) * panels[j].nz * panels[j].length;
    }
    out.froude_krylov_integral_m = fit_.froude_krylov_heave_integral_m(k);
    return out;
  }

 private:
  FrankCloseFit fit_;
};

class LewisHydrodynamics final : public SectionHydrodynamics {
 public:
  LewisHydrodynamics(UrsellTasaiSection section, SectionContour contour, UrsellTasaiOptions options)
      : section_(std::move(section)),
        contour_(std::move(contour)),
        options_(options),
        froude_krylov_at_k0_m_(froude_krylov_integral_m(contour_, 0.0)) {}

  Result<SectionWaveLoads> loads(double omega_e, double k) const override {
    ASSIGN_OR_RETURN(auto c, section_.heave(omega_e));
    SectionWaveLoads out;
    out.added_mass_kgpm = c.added_mass_kgpm;
    out.damping_kgpms = c.damping_kgpms;
    out.froude_krylov_integral_m = froude_krylov_integral_m(contour_, k);
    const double decay = out.froude_krylov_integral_m / froude_krylov_at_k0_m_;
    const Complex t33(c.added_mass_kgpm, -c.damping_kgpms / omega_e);
    out.diffraction_integral = -t33 / options_.density_kgpm3 * decay;
    return out;
  }

 private:
  UrsellTasaiSection section_;
  SectionContour contour_;
  UrsellTasaiOptions options_;
  double froude_krylov_at_k0_m_;  // −B: the decay's reference, the same at every frequency
};

// Sums over the strips of the sectional coefficients and their moments.
struct StripIntegrals {
  double a0 = 0, b0 = 0, xa = 0, xb = 0, x2a = 0, x2b = 0;
};

// The transom strip's added mass, damping and lever from the CG (zero when
// the stern ends in a point).
struct TransomTerms {
  double added_mass_kgpm = 0, damping_kgpms = 0, x_m = 0;
};

// The ship's heave-pitch added mass and damping with the forward-speed and
// transom terms (Salvesen, Tuck & Faltinsen 1970; docs/engine.md §3.2).
void ship_coefficients(const StripIntegrals& s, const TransomTerms& transom, double U, double we,
                       Eigen::Matrix2d& A, Eigen::Matrix2d& B) {
  const double aA = transom.added_mass_kgpm, bA = transom.damping_kgpms, xA = transom.x_m;
  const double u_w2 = U / (we * we), u2_w2 = U * U / (we * we);
  A(0, 0) = s.a0 - u_w2 * bA;
  B(0, 0) = s.b0 + U * aA;
  A(0, 1) = -s.xa - u_w2 * s.b0 + u_w2 * xA * bA - u2_w2 * aA;
  B(0, 1) = -s.xb + U * s.a0 - U * xA * aA - u2_w2 * bA;
  A(1, 0) = -s.xa + u_w2 * s.b0 + u_w2 * xA * bA;
  B(1, 0) = -s.xb - U * s.a0 - U * xA * aA;
  A(1, 1) = s.x2a + u2_w2 * s.a0 - u_w2 * xA * xA * bA + u2_w2 * xA * aA;
  B(1, 1) = s.x2b + u2_w2 * s.b0 + U * xA * xA * aA + u2_w2 * xA * bA;
}

}  // namespace

Status with_context(const Status& s, const std::string& prefix) {
  std::string m = prefix + ": " + s.message();
  switch (s.code()) {
    case StatusCode::kOk:
      return s;
    case StatusCode::kInvalidArgument:
      return Status::invalid_argument(std::move(m));
    case StatusCode::kOutOfRange:
      return Status::out_of_range(std::move(m));
    case StatusCode::kFailedPrecondition:
      return Status::failed_precondition(std::move(m));
    case StatusCode::kNotFound:
      return Status::not_found(std::move(m));
    case StatusCode::kDataLoss:
      return Status::data_loss(std::move(m));
    case StatusCode::kResourceExhausted:
      return Status::resource_exhausted(std::move(m));
    default:
      return Status::internal(std::move(m));
  }
}

std::unique_ptr<SectionHydrodynamics> close_fit_hydrodynamics(FrankCloseFit fit) {
  return std::make_unique<CloseFitHydrodynamics>(std::move(fit));
}

Result<std::unique_ptr<SectionHydrodynamics>> lewis_hydrodynamics(const LewisForm& form, SectionContour contour,
                                                                  UrsellTasaiOptions options) {
  ASSIGN_OR_RETURN(auto section, UrsellTasaiSection::create(form, options));
  return std::unique_ptr<SectionHydrodynamics>(
      std::make_unique<LewisHydrodynamics>(std::move(section), std::move(contour), options));
}

double froude_krylov_integral_m(const SectionContour& contour, double k) {
  // −2∫e^{kz} dy along the starboard half; z linear in y on each segment.
  double sum = 0.0;
  const auto& p = contour.points;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double dy = p[i + 1].y_m - p[i].y_m, dz = p[i + 1].z_m - p[i].z_m;
    const double ea = std::exp(k * p[i].z_m);
    const double kdz = k * dz;
    // ∫₀¹ e^{k(za + s dz)} ds = ea (e^{kdz} − 1)/(kdz), series near 0.
    const double mean = std::fabs(kdz) < 1e-6 ? ea * (1.0 + 0.5 * kdz) : ea * std::expm1(kdz) / kdz;
    sum -= 2.0 * dy * mean;
  }
  return sum;
}

Result<StripTheory> StripTheory::create(StripTheoryInput input) {
  if (input.sections.size() < 2) {
    return Status::invalid_argument("strip theory: " + std::to_string(input.sections.size()) +
                                    " sections; need at least 2");
  }
  for (std::size_t i = 0; i < input.sections.size(); ++i) {
    if (!input.sections[i].hydrodynamics) {
      return Status::invalid_argument("strip theory: section " + std::to_string(i) + " has no 2-D solver");
    }
  }
  if (input.transom && !input.transom->hydrodynamics) {
    return Status::invalid_argument("strip theory: the transom section has no 2-D solver");
  }
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(input.mass_kg)) return Status::invalid_argument("strip theory: mass must be > 0");
  if (!positive(input.pitch_inertia_kgm2)) return Status::invalid_argument("strip theory: I55 must be > 0");
  if (!positive(input.c33_npm) || !positive(input.c55_nm)) {
    return Status::invalid_argument("strip theory: C33 and C55 must be > 0 (statically stable in heave and pitch)");
  }
  if (!(input.speed_mps >= 0)) return Status::invalid_argument("strip theory: speed must be >= 0");
  StripTheory model;
  model.input_ = std::move(input);
  return model;
}

Result<StripTheoryResponse> StripTheory::solve(double omega) const {
  if (!(omega > 0) || !std::isfinite(omega)) {
    return Status::invalid_argument("wave frequency " + std::to_string(omega) + " rad/s: must be finite and > 0");
  }
  const StripTheoryInput& in = input_;
  const double rho = in.density_kgpm3, g = in.gravity_mps2, U = in.speed_mps;
  StripTheoryResponse r;
  r.wave_frequency_radps = omega;
  r.wavenumber_radpm = wavenumber_radpm(omega, g, in.water_depth_m);
  r.encounter_frequency_radps = omega + r.wavenumber_radpm * U;  // head seas, docs/engine.md §1
  const double we = r.encounter_frequency_radps, k = r.wavenumber_radpm, xg = in.centre_of_gravity_x_m;

  StripIntegrals s;
  Complex f3 = 0.0, f5 = 0.0, rho_phi7_integral = 0.0;
  std::vector<Complex> rho_phi7(in.sections.size());
  // The incident vertical velocity each strip sees, relative to the surface
  // value (Smith effect): ∮e^{kz}n_z ds / (−B) for a surface-piercing strip,
  // the area mean ∬e^{kz}dA / A = ∮e^{kz}n_z ds / (kA) for a submerged one.
  std::vector<double> decay(in.sections.size(), 0.0);
  for (std::size_t i = 0; i < in.sections.size(); ++i) {
    const StripSection& sec = in.sections[i];
    Result<SectionWaveLoads> l = sec.hydrodynamics->loads(we, k);
    if (!l.is_ok()) return with_context(l.status(), "section at x = " + std::to_string(sec.x_m) + " m");
    const double xi = sec.x_m - xg, w = sec.width_m;
    const double a = l->added_mass_kgpm, b = l->damping_kgpms;
    s.a0 += w * a, s.b0 += w * b, s.xa += w * xi * a, s.xb += w * xi * b;
    s.x2a += w * xi * xi * a, s.x2b += w * xi * xi * b;
    r.section_added_mass_kgpm.push_back(a);
    r.section_damping_kgpms.push_back(b);
    if (l->irregular_frequency_suspected) ++r.irregular_sections;
    const Complex wave = std::exp(kI * k * xi);
    const Complex f_fk = -rho * g * l->froude_krylov_integral_m * wave;  // STF f3, incident pressure ρgζe^{kz}
    rho_phi7[i] = rho * (-kI * omega * wave * l->diffraction_integral);  // STF h3 (Haskind strip form)
    const Complex local = f_fk + kI * we * rho_phi7[i];
    f3 += w * local;
    f5 -= w * xi * local;
    rho_phi7_integral += w * rho_phi7[i];
    if (sec.submerged)
      decay[i] = k * sec.area_m2 > 0 ? l->froude_krylov_integral_m / (k * sec.area_m2) : 1.0;
    else if (sec.beam_m > 0)
      decay[i] = -l->froude_krylov_integral_m / sec.beam_m;
  }
  // Transom terms (zero when the stern ends in a point).
  double aA = 0, bA = 0, xA = 0;
  Complex rho_phi7_A = 0.0;
  if (in.transom) {
    Result<SectionWaveLoads> l = in.transom->hydrodynamics->loads(we, k);
    if (!l.is_ok()) return with_context(l.status(), "transom section");
    aA = l->added_mass_kgpm, bA = l->damping_kgpms, xA = in.transom->x_m - xg;
    rho_phi7_A = rho * (-kI * omega * std::exp(kI * k * xA) * l->diffraction_integral);
    if (l->irregular_frequency_suspected) ++r.irregular_sections;
  }
  f3 += U * rho_phi7_A;
  f5 += -U * xA * rho_phi7_A - U * rho_phi7_integral;

  ship_coefficients(s, {aA, bA, xA}, U, we, r.added_mass, r.damping);

  const Eigen::Matrix2d M = Eigen::Vector2d(in.mass_kg, in.pitch_inertia_kgm2).asDiagonal();
  Eigen::Matrix2d C;
  C << in.c33_npm, in.c35_n, in.c35_n, in.c55_nm;
  const Eigen::Matrix2d& A = r.added_mass;
  const Eigen::Matrix2d& B = r.damping;
  const Eigen::Matrix2cd Z = (-we * we * (M + A) + C).cast<Complex>() + kI * we * B.cast<Complex>();
  const Eigen::Vector2cd eta = Z.partialPivLu().solve(Eigen::Vector2cd(f3, f5));
  r.heave_force_per_amplitude = f3;
  r.pitch_moment_per_amplitude = f5;
  r.heave_per_amplitude = eta(0);
  r.pitch_per_amplitude = eta(1);
  // Relative vertical velocity of each strip: body iωe(η3 − ξη5) + Uη5
  // minus the incident vertical velocity iωζ e^{ikξ}, decayed as the
  // section's Froude–Krylov integral (Smith effect).
  for (std::size_t i = 0; i < in.sections.size(); ++i) {
    const double xi = in.sections[i].x_m - xg;
    const Complex body = kI * we * (eta(0) - xi * eta(1)) + U * eta(1);
    const Complex incident = kI * omega * std::exp(kI * k * xi) * decay[i];
    r.section_relative_velocity.push_back(body - incident);
  }
  return r;
}

double StripTheory::wave_frequency_for_encounter(double we) const {
  // ω + k(ω)U = ωe is increasing in ω: bisection on (0, ωe].
  double lo = 0.0, hi = we;
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double f = mid + wavenumber_radpm(mid, input_.gravity_mps2, input_.water_depth_m) * input_.speed_mps;
    (f < we ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Result<NaturalPeriods> StripTheory::natural_periods() const {
  NaturalPeriods out;
  for (int mode = 0; mode < 2; ++mode) {
    const double c = mode == 0 ? input_.c33_npm : input_.c55_nm;
    const double m = mode == 0 ? input_.mass_kg : input_.pitch_inertia_kgm2;
    double we = std::sqrt(c / m);
    bool converged = false;
    for (int it = 0; it < 50 && !converged; ++it) {
      ASSIGN_OR_RETURN(auto r, solve(wave_frequency_for_encounter(we)));
      const double a = r.added_mass(mode, mode);
      const double next = std::sqrt(c / (m + std::max(a, -0.9 * m)));
      converged = std::fabs(next - we) < 1e-6 * we;
      we = next;
    }
    if (!converged) return Status::failed_precondition("natural period: the frequency iteration did not converge");
    (mode == 0 ? out.heave_s : out.pitch_s) = kTwoPi / we;
  }
  return out;
}

}  // namespace seaprop
