#include "engine/seakeeping/lewis_section.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "engine/common/constants.h"
#include "engine/seakeeping/pulsating_source.h"

namespace seaprop {
namespace {

using Complex = std::complex<double>;

Status require_positive(const char* name, double value) {
  if (value > 0.0 && std::isfinite(value)) return Status::ok();
  return Status::invalid_argument(std::string(name) + " = " + std::to_string(value) + "; must be finite and > 0");
}

// Physical point, gradient basis and contour geometry at ρ = 1, angle θ.
struct ContourSample {
  Complex zeta;      // mapped-plane point e^(iθ)
  Complex dq_dzeta;  // map derivative
  double y, z;       // physical point
  double ny, nz;     // normal into the fluid
  double ds_dtheta;  // arc length rate
};

ContourSample sample(const LewisForm& l, double theta) {
  ContourSample s;
  s.zeta = std::polar(1.0, theta);
  const Complex z2 = s.zeta * s.zeta;
  s.dq_dzeta = l.scale_m() * (1.0 + l.a1() / z2 - 3.0 * l.a3() / (z2 * z2));
  const SectionPoint p = l.point(theta);
  s.y = p.y_m;
  s.z = p.z_m;
  const Complex dq_dtheta = s.dq_dzeta * Complex(0.0, 1.0) * s.zeta;
  const double ty = dq_dtheta.imag(), tz = -dq_dtheta.real();  // (y, z) = (Im q, −Re q)
  s.ds_dtheta = std::hypot(ty, tz);
  s.ny = tz / s.ds_dtheta;
  s.nz = -ty / s.ds_dtheta;
  return s;
}

// 1/z as conj(z)/|z|²: the library's complex division (__divdc3, with its
// inf/NaN recovery) is slow, and z is never 0 here (|ζ| = 1 on the contour,
// and the Lewis map is regular on it).
Complex reciprocal(Complex z) { return std::conj(z) / std::norm(z); }

// r^p for p ≥ 0 by repeated squaring (std::pow of a complex base with an
// integer exponent divides for negative exponents).
Complex integer_power(Complex r, int p) {
  Complex out = 1.0;
  for (; p > 0; p >>= 1, r *= r) {
    if (p & 1) out *= r;
  }
  return out;
}

// A real harmonic Re f(ζ) on the contour: its value and physical gradient.
struct HarmonicSample {
  double value = 0, d_dy = 0, d_dz = 0;
  double normal_derivative(const ContourSample& s) const { return s.ny * d_dy + s.nz * d_dz; }
};

// Re Σ c_t ζ^(−p_t) and its gradient at a contour sample.
HarmonicSample inverse_power_series(const double* c, const int* powers, int terms, const ContourSample& s) {
  const Complex inv_zeta = reciprocal(s.zeta);
  Complex f = 0.0, df = 0.0;
  for (int t = 0; t < terms; ++t) {
    const Complex zp = integer_power(inv_zeta, powers[t]);  // ζ^{−p}
    f += c[t] * zp;
    df += -c[t] * static_cast<double>(powers[t]) * zp * inv_zeta;
  }
  const Complex df_dq = df * reciprocal(s.dq_dzeta);  // q = d + iy
  return {f.real(), -df_dq.imag(), -df_dq.real()};    // ∂/∂z = −∂/∂d
}

// The parts of φ_2m = A_2m + νM·B_2m (lewis_section.h) at a contour sample.
HarmonicSample multipole_a(int m, const ContourSample& s) {
  const double c[1] = {1.0};
  const int powers[1] = {2 * m};
  return inverse_power_series(c, powers, 1, s);
}

HarmonicSample multipole_b(const LewisForm& l, int m, const ContourSample& s) {
  const int k = 2 * m;
  const double c[3] = {1.0 / (k - 1.0), l.a1() / (k + 1.0), -3.0 * l.a3() / (k + 3.0)};
  const int powers[3] = {k - 1, k + 1, k + 3};
  return inverse_power_series(c, powers, 3, s);
}

}  // namespace

Result<LewisForm> LewisForm::create(double beam_m, double draught_m, double area_m2) {
  RETURN_IF_ERROR(require_positive("beam_m", beam_m));
  RETURN_IF_ERROR(require_positive("draught_m", draught_m));
  RETURN_IF_ERROR(require_positive("area_m2", area_m2));
  LewisForm l;
  l.fit_ = fit_lewis_section(beam_m, draught_m, area_m2 / (beam_m * draught_m));
  return l;
}

SectionPoint LewisForm::point(double theta_rad) const {
  const Eigen::Vector2d p = fit_.point(theta_rad);
  return {p.x(), p.y()};
}

SectionContour LewisForm::contour(int panel_count) const {
  SectionContour c;
  for (int k = 0; k <= panel_count; ++k) c.points.push_back(point(0.5 * kPi * k / panel_count));
  c.points.front().y_m = 0.0;
  c.points.back().z_m = 0.0;
  return c;
}

Result<UrsellTasaiSection> UrsellTasaiSection::create(const LewisForm& lewis, const UrsellTasaiOptions& options) {
  const int n = options.multipoles;
  if (n < 1 || options.collocation_points < n + 1 || options.quadrature_points < 2) {
    return Status::invalid_argument(
        "UrsellTasaiOptions: need multipoles >= 1, "
        "collocation_points > multipoles, quadrature_points >= 2");
  }
  UrsellTasaiSection section;
  section.options_ = options;
  section.scale_m_ = lewis.scale_m();
  // Collocation and quadrature by the midpoint rule in θ ∈ (0, π/2): the
  // integrand is smooth on the closed interval.
  const int k_pts = options.collocation_points;
  for (int k = 0; k < k_pts; ++k) {
    const ContourSample s = sample(lewis, 0.5 * kPi * (k + 0.5) / k_pts);
    CollocationPoint c{source_point(s.y, s.z), s.ny, s.nz, {}, {}};
    for (int m = 1; m <= n; ++m) {
      c.a_normal_derivative.push_back(multipole_a(m, s).normal_derivative(s));
      c.b_normal_derivative.push_back(multipole_b(lewis, m, s).normal_derivative(s));
    }
    section.collocation_.push_back(std::move(c));
  }
  const int nq = options.quadrature_points;
  for (int k = 0; k < nq; ++k) {
    const ContourSample s = sample(lewis, 0.5 * kPi * (k + 0.5) / nq);
    QuadraturePoint q{source_point(s.y, s.z), 2.0 * s.nz * s.ds_dtheta * (0.5 * kPi / nq), {}, {}};
    for (int m = 1; m <= n; ++m) {
      q.a_value.push_back(multipole_a(m, s).value);
      q.b_value.push_back(multipole_b(lewis, m, s).value);
    }
    section.quadrature_.push_back(std::move(q));
  }
  return section;
}

UrsellTasaiSection::SourcePoint UrsellTasaiSection::source_point(double y_m, double z_m) {
  SourcePoint p;
  p.abs_y_m = std::fabs(y_m);
  p.z_m = z_m;
  p.pair = source_pair_geometry(y_m, z_m, 0.0, 0.0);
  const double r_squared = y_m * y_m + z_m * z_m;  // > 0: the samples lie below the surface
  p.log_r_squared = std::log(r_squared);
  p.singular_d_dy = 2.0 * y_m / r_squared;
  p.singular_d_dz = 2.0 * z_m / r_squared;
  return p;
}

SourceInfluence UrsellTasaiSection::source(const SourcePoint& p, double nu_radpm, double log_nu) {
  // e^w = e^(νZ) e^(iν|Y|) with the source at the origin.
  const Complex e_w =
      std::exp(nu_radpm * p.z_m) * Complex(std::cos(nu_radpm * p.abs_y_m), std::sin(nu_radpm * p.abs_y_m));
  SourceInfluence g = pulsating_source_regular_part(p.pair, nu_radpm, log_nu, e_w);
  g.potential += p.log_r_squared;
  g.d_dy += p.singular_d_dy;
  g.d_dz += p.singular_d_dz;
  return g;
}

Result<SectionHeaveCoefficients> UrsellTasaiSection::heave(double omega_radps) const {
  RETURN_IF_ERROR(require_positive("omega_radps", omega_radps));
  const int n = options_.multipoles;
  const double g = options_.gravity_mps2;
  const double nu = omega_radps * omega_radps / g;
  const double nm = nu * scale_m_;
  const double log_nu = std::log(nu);
  // Unknowns x = (s, p_1..p_N); least squares on ∂φ/∂n = n_z.
  const int k_pts = static_cast<int>(collocation_.size());
  Eigen::MatrixXcd a(k_pts, n + 1);
  Eigen::VectorXcd rhs(k_pts);
  for (int k = 0; k < k_pts; ++k) {
    const CollocationPoint& c = collocation_[k];
    const SourceInfluence g0 = source(c.source, nu, log_nu);
    a(k, 0) = c.ny * g0.d_dy + c.nz * g0.d_dz;
    for (int m = 1; m <= n; ++m) a(k, m) = c.a_normal_derivative[m - 1] + nm * c.b_normal_derivative[m - 1];
    rhs(k) = c.nz;
  }
  const Eigen::VectorXcd x = a.colPivHouseholderQr().solve(rhs);

  // Pressure integral ∮φ n_z ds over θ ∈ (0, π/2), doubled for both sides.
  Complex integral = 0.0;
  for (const QuadraturePoint& q : quadrature_) {
    Complex phi = x(0) * source(q.source, nu, log_nu).potential;
    for (int m = 1; m <= n; ++m) phi += x(m) * (q.a_value[m - 1] + nm * q.b_value[m - 1]);
    integral += phi * q.pressure_weight_m;
  }
  SectionHeaveCoefficients out;
  out.omega_radps = omega_radps;
  const double rho = options_.density_kgpm3;
  out.added_mass_kgpm = -rho * integral.real();
  out.damping_kgpms = -rho * omega_radps * integral.imag();
  // Only G0 radiates: G0 → −2πi e^(νz) e^(iν|y|).
  out.far_field_potential = Complex(0.0, -2.0 * kPi) * x(0);
  out.amplitude_ratio = omega_radps * omega_radps * std::abs(out.far_field_potential) / g;
  out.damping_from_far_field_kgpms = rho * omega_radps * std::norm(out.far_field_potential);
  return out;
}

Result<SectionHeaveCoefficients> ursell_tasai_heave(const LewisForm& lewis, double omega_radps,
                                                    const UrsellTasaiOptions& options) {
  ASSIGN_OR_RETURN(auto section, UrsellTasaiSection::create(lewis, options));
  return section.heave(omega_radps);
}

}  // namespace seaprop
