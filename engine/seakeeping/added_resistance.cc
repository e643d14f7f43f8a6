#include "engine/seakeeping/added_resistance.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/common/constants.h"
#include "engine/waves/spectral_quadrature.h"

namespace seaprop {
namespace {

Status check_liu_papanikolaou(const LiuPapanikolaouInput& in) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(in.lpp_m) || !positive(in.beam_m) || !positive(in.draught_aft_m) || !positive(in.draught_fore_m)) {
    return Status::invalid_argument("Liu-Papanikolaou: Lpp, B, TA, TF must be > 0");
  }
  if (!(in.block_coefficient > 0 && in.block_coefficient < 1)) {
    return Status::invalid_argument("Liu-Papanikolaou: CB must be in (0, 1)");
  }
  if (!(in.beam_m > 0.5 * (in.draught_aft_m + in.draught_fore_m))) {
    return Status::invalid_argument("Liu-Papanikolaou: needs B > T (the formula has 1/ln(B/T))");
  }
  if (!positive(in.pitch_gyradius_over_lpp)) return Status::invalid_argument("Liu-Papanikolaou: kyy/L must be > 0");
  if (!(in.speed_mps >= 0) || !(in.entrance_length_m >= 0)) {
    return Status::invalid_argument("Liu-Papanikolaou: speed and entrance length must be >= 0");
  }
  return Status::ok();
}

}  // namespace

double liu_papanikolaou_draught_factor(double draught_m, double wavelength_m, double lpp_m) {
  if (wavelength_m / lpp_m > 2.5) return 0.0;
  return 1.0 - std::exp(-4.0 * kPi * (draught_m / wavelength_m - draught_m / (2.5 * lpp_m)));
}

// Liu & Papanikolaou (2020), head seas α = π: cos α = −1, cos 2α = 1,
// f(α) = −cos α = 1 (docs/reference_formulas.md; the reflection term and its
// mirror term sum to (2.25/2)ρgζ²B αT sin²E1 (1 + 2ωU/g)(0.87/CB)^(1+4√Fn)).
Result<AddedResistanceParts> liu_papanikolaou(const LiuPapanikolaouInput& in, double omega, double lambda) {
  RETURN_IF_ERROR(check_liu_papanikolaou(in));
  if (!(omega > 0) || !(lambda > 0)) return Status::invalid_argument("Liu-Papanikolaou: ω and λ must be > 0");
  const double L = in.lpp_m, B = in.beam_m, cb = in.block_coefficient, kyy = in.pitch_gyradius_over_lpp;
  const double T = 0.5 * (in.draught_aft_m + in.draught_fore_m);
  const double g = in.gravity_mps2, rho = in.density_kgpm3, U = in.speed_mps;
  const double fn = U / std::sqrt(g * L);
  const double trim_angle = std::atan(std::fabs(in.draught_aft_m - in.draught_fore_m) / L);
  const double ln_bt = std::log(B / T);

  const double a1 = 60.3 * std::pow(cb, 1.34) * std::pow(4.0 * kyy, 2) * std::pow(0.87 / cb, 1.0 + fn) / ln_bt;
  const double a2 = fn < 0.12 ? 0.0072 + 0.1676 * fn : std::pow(fn, 1.5) * std::exp(-3.5 * fn);
  const double a3 = 1.0 + 28.7 * trim_angle;
  const double omega_bar = 2.142 * std::cbrt(kyy) * std::sqrt(L / lambda) *
                           (1.0 - 0.111 / cb * (ln_bt - std::log(2.75))) * std::pow(cb / 0.65, 0.17) *
                           (-1.377 * fn * fn + 1.157 * fn + 0.618);
  const bool below = omega_bar < 1.0;
  const double b1 = below ? 11.0 : -8.5;
  const double d1 =
      below ? 566.0 * std::pow(L * cb / B, -2.66) : -566.0 * std::pow(L / B, -2.66) * (4.0 - 125.0 * trim_angle);
  AddedResistanceParts out;
  out.motion_n_per_m2 = 4.0 * rho * g * B * B / L * a1 * a2 * a3 * std::pow(omega_bar, b1) *
                        std::exp(b1 / d1 * (1.0 - std::pow(omega_bar, d1)));

  const double alpha_t = liu_papanikolaou_draught_factor(T, lambda, L);
  const double e1 = in.entrance_length_m > 0 ? std::atan(0.495 * B / in.entrance_length_m) : 0.5 * kPi;
  const double s2 = std::pow(std::sin(e1), 2);
  out.reflection_n_per_m2 = 2.25 / 2.0 * rho * g * B * alpha_t * s2 * (1.0 + 2.0 * omega * U / g) *
                            std::pow(0.87 / cb, 1.0 + 4.0 * std::sqrt(fn));
  return out;
}

double gerritsma_beukelman(const StripTheoryResponse& r, const std::vector<StripSection>& sections, double U) {
  const std::size_t n = sections.size();
  if (n < 2 || r.section_damping_kgpms.size() != n) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    // da33/dx by differences between neighbouring stations (one-sided at the ends).
    const std::size_t lo = i == 0 ? 0 : i - 1, hi = i + 1 == n ? n - 1 : i + 1;
    const double da_dx =
        (r.section_added_mass_kgpm[hi] - r.section_added_mass_kgpm[lo]) / (sections[hi].x_m - sections[lo].x_m);
    const double b_prime = r.section_damping_kgpms[i] - U * da_dx;
    sum += sections[i].width_m * b_prime * std::norm(r.section_relative_velocity[i]);
  }
  return r.wavenumber_radpm / (2.0 * r.encounter_frequency_radps) * sum;
}

double bow_reflection_integral_m(const std::vector<StripSection>& sections) {
  if (sections.empty()) return 0.0;
  std::size_t widest = 0;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    if (sections[i].beam_m > sections[widest].beam_m) widest = i;
  }
  double sum = 0.0;
  for (std::size_t i = widest; i + 1 < sections.size(); ++i) {
    const double dy = 0.5 * (sections[i].beam_m - sections[i + 1].beam_m);
    const double dx = sections[i + 1].x_m - sections[i].x_m;
    if (dy <= 0 || dx <= 0) continue;
    const double s = std::sin(std::atan2(dy, dx));
    sum += 2.0 * dy * s * s;
  }
  // The last station to the stem: the rest of the half-breadth over the half strip.
  const StripSection& bow = sections.back();
  const double dy = 0.5 * bow.beam_m, dx = 0.5 * bow.width_m;
  if (dy > 0 && dx > 0) sum += 2.0 * dy * std::pow(std::sin(std::atan2(dy, dx)), 2);
  return sum;
}

double faltinsen_short_wave(double bow_integral_m, double omega, double U, double alpha_t, double rho, double g) {
  return 0.5 * rho * g * bow_integral_m * (1.0 + 2.0 * omega * U / g) * alpha_t;
}

double mean_in_spectrum(const WaveSpectrum& spectrum, const std::function<double(double)>& raw, double lo, double hi,
                        int panels) {
  return 2.0 * gauss_legendre_integral([&](double w) { return spectrum.density_m2s(w) * raw(w); }, lo, hi, panels);
}

double newman_slowly_varying_force(const std::vector<DriftComponent>& components, double t) {
  std::complex<double> sum = 0.0;
  for (const DriftComponent& c : components) {
    const double coefficient = std::sqrt(std::max(c.added_resistance_n_per_m2, 0.0));
    sum += c.amplitude_m * coefficient * std::polar(1.0, c.encounter_frequency_radps * t + c.phase_rad);
  }
  return std::norm(sum);
}

}  // namespace seaprop
