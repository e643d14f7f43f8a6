#include "engine/seakeeping/frank_close_fit.h"

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "engine/common/constants.h"
#include "engine/seakeeping/pulsating_source.h"

namespace seaprop {
namespace {

using Complex = std::complex<double>;
using Panel = FrankCloseFit::Panel;
using QuadraturePoint = FrankCloseFit::QuadraturePoint;

// Gauss–Legendre nodes and weights on [−1, 1] by Newton on P_n.
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int k = 0; k < n; ++k) {
    double t = std::cos(kPi * (k + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = t;
      for (int m = 2; m <= n; ++m) {
        const double p2 = ((2.0 * m - 1.0) * t * p1 - (m - 1.0) * p0) / m;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p0 = 1.0;
      dp = n * (t * p1 - p0) / (t * t - 1.0);
      const double step = p1 / dp;
      t -= step;
      if (std::fabs(step) < 1e-15) break;
    }
    x[k] = t;
    w[k] = 2.0 / ((1.0 - t * t) * dp * dp);
  }
}

std::vector<QuadraturePoint> panel_points(const Panel& p, int n) {
  std::vector<double> x, w;
  gauss_legendre(n, x, w);
  std::vector<QuadraturePoint> out(n);
  for (int k = 0; k < n; ++k) {
    const double s = 0.5 * (1.0 + x[k]);
    out[k] = {p.ya + s * (p.yb - p.ya), p.za + s * (p.zb - p.za), 0.5 * w[k] * p.length};
  }
  return out;
}

struct LogIntegral {
  double potential = 0.0;  // ∫ ln r ds
  double d_dy = 0.0;       // gradient with respect to the field point
  double d_dz = 0.0;
};

// ∫ ln|F − S(s)| ds over the straight segment A→B in closed form; for a field
// point on the segment the normal derivative is its principal value (0): the
// jump σ/2 is added by the caller.
LogIntegral log_segment(double fy, double fz, double ay, double az, double by, double bz) {
  const double len = std::hypot(by - ay, bz - az);
  const double ty = (by - ay) / len, tz = (bz - az) / len;
  const double hy = -tz, hz = ty;
  const double x = (fy - ay) * ty + (fz - az) * tz;
  const double h = (fy - ay) * hy + (fz - az) * hz;
  const double ah = std::fabs(h);
  auto antiderivative = [ah](double u) {
    const double rr = u * u + ah * ah;
    const double ulog = (u == 0.0) ? 0.0 : 0.5 * u * std::log(rr);
    return ulog - u + ah * std::atan2(u, ah);
  };
  LogIntegral out;
  out.potential = antiderivative(x) - antiderivative(x - len);
  const double d_dx = 0.5 * std::log((x * x + h * h) / ((x - len) * (x - len) + h * h));
  const bool on_segment = ah <= 1e-12 * len && x > 0.0 && x < len;
  const double d_dh = on_segment ? 0.0 : std::atan2(h, x - len) - std::atan2(h, x);
  out.d_dy = d_dx * ty + d_dh * hy;
  out.d_dz = d_dx * tz + d_dh * hz;
  return out;
}

Status validate_contour(const SectionContour& c) {
  const auto& p = c.points;
  if (p.size() < 2) {
    return Status::invalid_argument("contour.points: " + std::to_string(p.size()) +
                                    " points; need at least 2 (keel to waterline)");
  }
  const double scale = std::max(c.beam_m(), c.draught_m());
  if (!(scale > 0.0)) return Status::invalid_argument("contour: zero beam and draught");
  const double tol = 1e-9 * scale;
  if (std::fabs(p.front().y_m) > tol) {
    return Status::invalid_argument("contour.points[0].y_m = " + std::to_string(p.front().y_m) +
                                    "; the first point must be on the centreplane (y = 0)");
  }
  if (std::fabs(p.back().z_m) > tol) {
    return Status::invalid_argument("contour.points[last].z_m = " + std::to_string(p.back().z_m) +
                                    "; the last point must be on the waterline (z = 0)");
  }
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p[k].y_m < -tol || p[k].z_m > tol) {
      return Status::invalid_argument("contour.points[" + std::to_string(k) + "]: need y_m >= 0 and z_m <= 0");
    }
    if (k > 0 && std::hypot(p[k].y_m - p[k - 1].y_m, p[k].z_m - p[k - 1].z_m) <= tol) {
      return Status::invalid_argument("contour.points[" + std::to_string(k) + "]: zero-length panel (repeated point)");
    }
  }
  return Status::ok();
}

}  // namespace

Result<FrankCloseFit> FrankCloseFit::create(const SectionContour& contour, const FrankCloseFitOptions& options) {
  if (Status s = validate_contour(contour); !s.is_ok()) return s;
  if (options.gauss_points_near < 1 || options.gauss_points_far < 1) {
    return Status::invalid_argument("FrankCloseFitOptions.gauss_points_*: must be >= 1");
  }
  FrankCloseFit fit;
  fit.options_ = options;
  fit.beam_m_ = contour.beam_m();
  fit.draught_m_ = contour.draught_m();
  const auto& pts = contour.points;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    Panel p{};
    p.ya = pts[k].y_m;
    p.za = std::min(pts[k].z_m, 0.0);
    p.yb = pts[k + 1].y_m;
    p.zb = std::min(pts[k + 1].z_m, 0.0);
    p.ym = 0.5 * (p.ya + p.yb);
    p.zm = 0.5 * (p.za + p.zb);
    p.length = std::hypot(p.yb - p.ya, p.zb - p.za);
    p.ny = (p.zb - p.za) / p.length;  // tangent rotated by −90°: into the fluid
    p.nz = -(p.yb - p.ya) / p.length;
    fit.panels_.push_back(p);
  }
  const std::size_t n = fit.panels_.size();
  fit.log_potential_.assign(n * n, 0.0);
  fit.log_normal_derivative_.assign(n * n, 0.0);
  fit.is_near_.assign(n, std::vector<bool>(n, false));
  for (const Panel& p : fit.panels_) {
    fit.near_points_.push_back(panel_points(p, options.gauss_points_near));
    fit.far_points_.push_back(panel_points(p, options.gauss_points_far));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Panel& f = fit.panels_[i];
    for (std::size_t j = 0; j < n; ++j) {
      const Panel& s = fit.panels_[j];
      double pot = 0.0, dn = 0.0;
      // Starboard panel, its image, port panel, port image: ln r + ln r1.
      for (double my : {1.0, -1.0}) {
        for (double mz : {1.0, -1.0}) {
          const LogIntegral li = log_segment(f.ym, f.zm, my * s.ya, mz * s.za, my * s.yb, mz * s.zb);
          pot += li.potential;
          dn += f.ny * li.d_dy + f.nz * li.d_dz;
        }
      }
      fit.log_potential_[i * n + j] = pot;
      fit.log_normal_derivative_[i * n + j] = dn;
      const double d_image = std::min(std::hypot(f.ym - s.ym, f.zm + s.zm), std::hypot(f.ym + s.ym, f.zm + s.zm));
      fit.is_near_[i][j] = d_image < options.near_distance_panels * s.length;
    }
  }
  return fit;
}

double FrankCloseFit::irregular_wavenumber_lower_bound_radpm() const {
  // John (1950): interior eigenfunction cos(πy/B)·sinh(π(z + T)/B) of the
  // B × T rectangle satisfies ∂φ/∂z = νφ at z = 0 for ν = (π/B) coth(πT/B).
  const double k = kPi / beam_m_;
  return k / std::tanh(k * draught_m_);
}

Result<SectionHeaveCoefficients> FrankCloseFit::heave(double omega_radps) const {
  Result<HeaveRadiationSolution> solution = heave_solution(omega_radps);
  if (!solution.is_ok()) return solution.status();
  return solution->coefficients;
}

double FrankCloseFit::froude_krylov_heave_integral_m(double wavenumber_radpm) const {
  double sum = 0.0;
  for (std::size_t j = 0; j < panels_.size(); ++j) {
    for (const QuadraturePoint& q : near_points_[j]) {
      sum += 2.0 * q.weight * std::exp(wavenumber_radpm * q.zeta) * panels_[j].nz;
    }
  }
  return sum;
}

Result<HeaveRadiationSolution> FrankCloseFit::heave_solution(double omega_radps) const {
  if (!(omega_radps > 0.0) || !std::isfinite(omega_radps)) {
    return Status::invalid_argument("omega_radps = " + std::to_string(omega_radps) + "; must be finite and > 0");
  }
  const double g = options_.gravity_mps2;
  const double nu = omega_radps * omega_radps / g;
  const int n = static_cast<int>(panels_.size());
  Eigen::MatrixXcd system(n, n), potential(n, n);
  Eigen::VectorXcd rhs(n);
  for (int i = 0; i < n; ++i) {
    const Panel& f = panels_[i];
    rhs(i) = f.nz;
    for (int j = 0; j < n; ++j) {
      const auto& quad = is_near_[i][j] ? near_points_[j] : far_points_[j];
      Complex pot = 0.0, dn = 0.0;
      for (const QuadraturePoint& q : quad) {
        for (double my : {1.0, -1.0}) {
          const SourceInfluence s = pulsating_source_regular_part(f.ym, f.zm, my * q.eta, q.zeta, nu);
          pot += q.weight * s.potential;
          dn += q.weight * (f.ny * s.d_dy + f.nz * s.d_dz);
        }
      }
      const double jump = (i == j) ? 0.5 : 0.0;
      system(i, j) = jump + (log_normal_derivative_[i * n + j] + dn) / kTwoPi;
      potential(i, j) = (log_potential_[i * n + j] + pot) / kTwoPi;
    }
  }
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(system);
  const Eigen::VectorXcd sigma = lu.solve(rhs);
  const Eigen::VectorXcd phi = potential * sigma;

  HeaveRadiationSolution solution;
  solution.panel_potential.assign(phi.data(), phi.data() + n);
  SectionHeaveCoefficients& out = solution.coefficients;
  out.omega_radps = omega_radps;
  Complex pressure_integral = 0.0, far = 0.0;
  for (int j = 0; j < n; ++j) {
    pressure_integral += 2.0 * phi(j) * panels_[j].nz * panels_[j].length;
    Complex strength_integral = 0.0;  // ∫ e^(νζ) cos νη ds over the panel
    for (const QuadraturePoint& q : near_points_[j]) {
      strength_integral += q.weight * std::exp(nu * q.zeta) * std::cos(nu * q.eta);
    }
    far += sigma(j) * strength_integral;
  }
  const double rho = options_.density_kgpm3;
  out.added_mass_kgpm = -rho * pressure_integral.real();
  out.damping_kgpms = -rho * omega_radps * pressure_integral.imag();
  out.far_field_potential = Complex(0.0, -2.0) * far;  // (1/2π)·(−2πi)·2 cos
  out.amplitude_ratio = omega_radps * omega_radps * std::abs(out.far_field_potential) / g;
  out.damping_from_far_field_kgpms = rho * omega_radps * std::norm(out.far_field_potential);
  out.rcond = lu.rcond();
  out.irregular_frequency_suspected =
      nu >= options_.irregular_bound_margin * irregular_wavenumber_lower_bound_radpm() &&
      out.rcond < options_.irregular_rcond_threshold;
  return solution;
}

}  // namespace seaprop
