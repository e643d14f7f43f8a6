#include "engine/seakeeping/frank_close_fit.h"

#include <cmath>
#include <limits>
#include <string>

#include "engine/common/constants.h"
#include "engine/seakeeping/frank_close_fit_linear_system.h"
#include "engine/seakeeping/plain_complex.h"
#include "engine/seakeeping/pulsating_source.h"

namespace seaprop {
namespace {

using Complex = std::complex<double>;
using Panel = FrankCloseFit::Panel;
using QuadraturePoint = FrankCloseFit::QuadraturePoint;

constexpr int kDirect = 0;           // source at (η, ζ), Y = y − η ≥ 0
constexpr int kDirectNegativeY = 1;  // source at (η, ζ), Y < 0
constexpr int kMirrored = 2;         // port mirror at (−η, ζ), Y = y + η ≥ 0
// Automatic lid_panel_count: one lid panel per 4 body panel lengths, each
// integrated by 2 Gauss points where the 1-point rule serves the body: the
// lid only carries the smooth interior flow. On the 40-panel semicircle (7
// lid panels) a33 is within 0.05 % and b33 within 0.6 % (νR ≤ 2, 1.1 % at
// 2.6) of a 40-panel lid, and the energy identity holds to 0.2 %; the 1-point
// rule on such a coarse lid spoils the far field (2.5 % at νR = 2.6).
constexpr double kLidSpacingFactor = 0.25;
constexpr int kLidGaussPointsFar = 2;
constexpr double kInverseTwoPi = 1.0 / kTwoPi;

// e^(ν(z + iy)): the field-point (or source-point) factor of e^w.
inline Complex point_factor(double nu, double y, double z) {
  const double decay = std::exp(nu * z);
  return {decay * std::cos(nu * y), decay * std::sin(nu * y)};
}
using plain_complex::mul;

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

// Points common to both kinds: y ≥ 0, z ≤ 0, no zero-length panel.
Status validate_points(const SectionContour& c, double tol) {
  const auto& p = c.points;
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

Status validate_surface_piercing(const SectionContour& c, double tol) {
  const auto& p = c.points;
  if (std::fabs(p.front().y_m) > tol) {
    return Status::invalid_argument("contour.points[0].y_m = " + std::to_string(p.front().y_m) +
                                    "; the first point must be on the centreplane (y = 0)");
  }
  if (std::fabs(p.back().z_m) > tol) {
    return Status::invalid_argument("contour.points[last].z_m = " + std::to_string(p.back().z_m) +
                                    "; the last point must be on the waterline (z = 0)");
  }
  return validate_points(c, tol);
}

// Lowest centreplane point → highest, all below the free surface, and
// anticlockwise (positive area), so that the panel normals point into the fluid.
Status validate_submerged(const SectionContour& c, double tol) {
  const auto& p = c.points;
  if (p.size() < 3) {
    return Status::invalid_argument("contour.points: " + std::to_string(p.size()) +
                                    " points; a submerged section needs at least 3 (bottom, side, top)");
  }
  if (std::fabs(p.front().y_m) > tol || std::fabs(p.back().y_m) > tol) {
    return Status::invalid_argument("contour.points: the first and last points of a submerged section must be on "
                                    "the centreplane (y = 0)");
  }
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!(p[k].z_m < 0.0)) {
      return Status::invalid_argument("contour.points[" + std::to_string(k) + "].z_m = " + std::to_string(p[k].z_m) +
                                      "; every point of a submerged section must be below the free surface (z < 0)");
    }
  }
  if (!(c.area_m2() > 0.0)) {
    return Status::invalid_argument("contour.points: a submerged section must run from its lowest centreplane point "
                                    "outwards and up to its highest (anticlockwise, positive area)");
  }
  return validate_points(c, tol);
}

Status validate_contour(const SectionContour& c) {
  const auto& p = c.points;
  if (p.size() < 2) {
    return Status::invalid_argument("contour.points: " + std::to_string(p.size()) +
                                    " points; need at least 2 (keel to waterline)");
  }
  const double scale = std::max(c.max_width_m(), c.draught_m());
  if (!(scale > 0.0)) return Status::invalid_argument("contour: zero width and draught");
  const double tol = 1e-9 * scale;
  return c.submerged() ? validate_submerged(c, tol) : validate_surface_piercing(c, tol);
}

}  // namespace

Result<FrankCloseFit> FrankCloseFit::create(const SectionContour& contour, const FrankCloseFitOptions& options) {
  RETURN_IF_ERROR(validate_contour(contour));
  if (options.gauss_points_near < 1 || options.gauss_points_far < 1) {
    return Status::invalid_argument("FrankCloseFitOptions.gauss_points_*: must be >= 1");
  }
  if (options.lid_panel_count < 0) {
    return Status::invalid_argument("FrankCloseFitOptions.lid_panel_count: must be >= 0 (0 = automatic)");
  }
  FrankCloseFit fit;
  fit.options_ = options;
  fit.submerged_ = contour.submerged();
  fit.beam_m_ = contour.beam_m();
  fit.draught_m_ = contour.draught_m();
  fit.build_panels(contour);
  fit.build_influences();
  return fit;
}

void FrankCloseFit::build_panels(const SectionContour& contour) {
  auto make_panel = [](double ya, double za, double yb, double zb) {
    Panel p{};
    p.ya = ya;
    p.za = std::min(za, 0.0);
    p.yb = yb;
    p.zb = std::min(zb, 0.0);
    p.ym = 0.5 * (p.ya + p.yb);
    p.zm = 0.5 * (p.za + p.zb);
    p.length = std::hypot(p.yb - p.ya, p.zb - p.za);
    p.ny = (p.zb - p.za) / p.length;  // tangent rotated by −90°: into the fluid
    p.nz = -(p.yb - p.ya) / p.length;
    return p;
  };
  const auto& pts = contour.points;
  double contour_length = 0.0;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    panels_.push_back(make_panel(pts[k].y_m, pts[k].z_m, pts[k + 1].y_m, pts[k + 1].z_m));
    contour_length += panels_.back().length;
  }
  // A submerged section gets no lid: it has no interior waterline, and its
  // interior problem (φ = 0 on a closed contour) is a plain Dirichlet problem
  // with no eigenvalue, so a fully submerged body has no irregular frequencies.
  const double half_lid = submerged_ ? 0.0 : pts.back().y_m;
  if (options_.remove_irregular_frequencies && half_lid > 0.0) {
    int count = options_.lid_panel_count;
    if (count == 0) {
      const double body_spacing = contour_length / static_cast<double>(panels_.size());
      count = std::max(2, static_cast<int>(std::ceil(kLidSpacingFactor * half_lid / body_spacing)));
    }
    // From the waterline end inwards; "normal" +z, the lid rows use no normal.
    for (int k = 0; k < count; ++k) {
      lid_panels_.push_back(make_panel(half_lid * (count - k) / count, 0.0, half_lid * (count - k - 1) / count, 0.0));
    }
  }
  for (int j = 0; j < source_count(); ++j) {
    const Panel& p = source_panel(j);
    near_begin_.push_back(static_cast<int>(source_points_.size()));
    for (const QuadraturePoint& q : panel_points(p, options_.gauss_points_near)) source_points_.push_back(q);
    far_begin_.push_back(static_cast<int>(source_points_.size()));
    for (const QuadraturePoint& q : panel_points(p, far_points(j))) source_points_.push_back(q);
  }
}

int FrankCloseFit::far_points(int j) const {
  return j < static_cast<int>(panels_.size()) ? options_.gauss_points_far
                                              : std::max(options_.gauss_points_far, kLidGaussPointsFar);
}

const Panel& FrankCloseFit::source_panel(int j) const {
  const int body = static_cast<int>(panels_.size());
  return j < body ? panels_[j] : lid_panels_[j - body];
}

void FrankCloseFit::build_influences() {
  const int body = static_cast<int>(panels_.size());
  const int sources = source_count();  // rows == sources: one collocation point per panel
  log_potential_.assign(static_cast<std::size_t>(sources) * sources, 0.0);
  log_normal_derivative_.assign(static_cast<std::size_t>(body) * sources, 0.0);
  std::vector<char> near(static_cast<std::size_t>(sources) * sources, 0);
  for (int i = 0; i < sources; ++i) {
    const Panel& f = source_panel(i);
    for (int j = 0; j < sources; ++j) {
      const Panel& s = source_panel(j);
      double pot = 0.0, dn = 0.0;
      // Starboard panel, its image, port panel, port image: ln r + ln r1.
      for (double my : {1.0, -1.0}) {
        for (double mz : {1.0, -1.0}) {
          const LogIntegral li = log_segment(f.ym, f.zm, my * s.ya, mz * s.za, my * s.yb, mz * s.zb);
          pot += li.potential;
          dn += f.ny * li.d_dy + f.nz * li.d_dz;
        }
      }
      log_potential_[static_cast<std::size_t>(i) * sources + j] = pot;
      if (i < body) log_normal_derivative_[static_cast<std::size_t>(i) * sources + j] = dn;
      // More Gauss points where the collocation point is near the panel's image
      // (the ln r1 gradient singularity of the regular part).
      const double d_image = std::min(std::hypot(f.ym - s.ym, f.zm + s.zm), std::hypot(f.ym + s.ym, f.zm + s.zm));
      near[static_cast<std::size_t>(i) * sources + j] = d_image < options_.near_distance_panels * s.length;
    }
  }
  for (int i = 0; i < sources; ++i) {
    const Panel& f = source_panel(i);
    for (int j = 0; j < sources; ++j) {
      const bool near_ij = near[static_cast<std::size_t>(i) * sources + j];
      const bool near_ji = near[static_cast<std::size_t>(j) * sources + i];
      if (i != j && !near_ij && !near_ji && far_points(i) == 1 && far_points(j) == 1) {
        if (i < j) {
          const Panel& s = source_panel(j);
          midpoint_pairs_.push_back(
              {i, j, source_pair_geometry(f.ym, f.zm, s.ym, s.zm), source_pair_geometry(f.ym, f.zm, -s.ym, s.zm)});
        }
        continue;
      }
      const int begin = near_ij ? near_begin_[j] : far_begin_[j];
      const int count = near_ij ? options_.gauss_points_near : far_points(j);
      PanelPair pair{i, j, static_cast<int>(pair_terms_.size()), 0};
      for (int q = begin; q < begin + count; ++q) {
        const QuadraturePoint& sp = source_points_[q];
        const int direct_kind = (f.ym - sp.eta < 0.0) ? kDirectNegativeY : kDirect;
        pair_terms_.push_back({source_pair_geometry(f.ym, f.zm, sp.eta, sp.zeta), sp.weight, q, direct_kind});
        pair_terms_.push_back({source_pair_geometry(f.ym, f.zm, -sp.eta, sp.zeta), sp.weight, q, kMirrored});
      }
      pair.end = static_cast<int>(pair_terms_.size());
      panel_pairs_.push_back(pair);
    }
  }
}

double FrankCloseFit::irregular_wavenumber_lower_bound_radpm() const {
  if (submerged_) return std::numeric_limits<double>::infinity();  // none (see build_panels)
  // John (1950): interior eigenfunction cos(πy/B)·sinh(π(z + T)/B) of the
  // B × T rectangle satisfies ∂φ/∂z = νφ at z = 0 for ν = (π/B) coth(πT/B).
  const double k = kPi / beam_m_;
  return k / std::tanh(k * draught_m_);
}

Result<SectionHeaveCoefficients> FrankCloseFit::heave(double omega_radps) const {
  ASSIGN_OR_RETURN(auto solution, heave_solution(omega_radps));
  return solution.coefficients;
}

double FrankCloseFit::froude_krylov_heave_integral_m(double wavenumber_radpm) const {
  double sum = 0.0;
  for (std::size_t j = 0; j < panels_.size(); ++j) {
    for (int q = near_begin_[j]; q < near_begin_[j] + options_.gauss_points_near; ++q) {
      sum += 2.0 * source_points_[q].weight * std::exp(wavenumber_radpm * source_points_[q].zeta) * panels_[j].nz;
    }
  }
  return sum;
}

void FrankCloseFit::integrate_regular_part(double nu, Complex* potential, Complex* normal) const {
  const int body = static_cast<int>(panels_.size());
  const int sources = source_count();
  const double log_nu = std::log(nu);
  const ScaledE1PlusLogTable& table = ScaledE1PlusLogTable::instance();
  // e^w = e^(νZ) e^(iνY) = [e^(ν(z + iy))]·conj[e^(ν(ζ + iη))] (conjugated for
  // Y < 0), and e^(ν(z + iy))·e^(ν(ζ + iη)) for the port mirror.
  std::vector<Complex> field(sources), source(source_points_.size());
  for (int i = 0; i < sources; ++i) field[i] = point_factor(nu, source_panel(i).ym, source_panel(i).zm);
  for (std::size_t q = 0; q < source_points_.size(); ++q) {
    source[q] = point_factor(nu, source_points_[q].eta, source_points_[q].zeta);
  }
  // One loop body for both evaluations of the regular part, instantiated
  // for each so the tabulated one inlines.
  auto integrate = [&](auto regular) {
    for (const PanelPair& pair : panel_pairs_) {
      const Panel& f = source_panel(pair.row);
      Complex pot = 0.0, dn = 0.0;
      for (int t = pair.begin; t < pair.end; ++t) {
        const PairTerm& term = pair_terms_[t];
        const QuadraturePoint& sp = source_points_[term.source_point];
        const Complex b = source[term.source_point];
        Complex e_w = mul(field[pair.row], term.kind == kMirrored ? b : std::conj(b));
        if (term.kind == kDirectNegativeY) e_w = std::conj(e_w);
        const double eta = term.kind == kMirrored ? -sp.eta : sp.eta;
        const SourceInfluence s = regular(term.geometry, e_w, f.ym, f.zm, eta, sp.zeta);
        pot += term.weight * s.potential;
        dn += term.weight * (f.ny * s.d_dy + f.nz * s.d_dz);
      }
      const std::size_t ij = static_cast<std::size_t>(pair.row) * sources + pair.column;
      potential[ij] += pot;
      if (pair.row < body) normal[ij] += dn;
    }
    for (const MidpointPair& pair : midpoint_pairs_) {
      const Panel& pi = source_panel(pair.i);
      const Panel& pj = source_panel(pair.j);
      Complex e_direct = mul(field[pair.i], std::conj(field[pair.j]));
      if (pair.direct.sign_y < 0.0) e_direct = std::conj(e_direct);
      const SourceInfluence d = regular(pair.direct, e_direct, pi.ym, pi.zm, pj.ym, pj.zm);
      const SourceInfluence m = regular(pair.mirrored, mul(field[pair.i], field[pair.j]), pi.ym, pi.zm, -pj.ym, pj.zm);
      const Complex pot = d.potential + m.potential;
      const std::size_t ij = static_cast<std::size_t>(pair.i) * sources + pair.j;
      const std::size_t ji = static_cast<std::size_t>(pair.j) * sources + pair.i;
      potential[ij] += pj.length * pot;
      potential[ji] += pi.length * pot;
      // Seen from m_j the direct pair has Y → −Y (∂/∂y odd), the mirror is unchanged.
      if (pair.i < body) normal[ij] += pj.length * (pi.ny * (d.d_dy + m.d_dy) + pi.nz * (d.d_dz + m.d_dz));
      if (pair.j < body) normal[ji] += pi.length * (pj.ny * (m.d_dy - d.d_dy) + pj.nz * (d.d_dz + m.d_dz));
    }
  };
  if (options_.tabulated_green_function) {
    integrate([&](const SourcePairGeometry& geometry, Complex e_w, double, double, double, double) {
      return pulsating_source_regular_part(geometry, nu, log_nu, e_w, table);
    });
  } else {
    integrate([&](const SourcePairGeometry&, Complex, double y, double z, double eta, double zeta) {
      return pulsating_source_regular_part(y, z, eta, zeta, nu);
    });
  }
}

Result<HeaveRadiationSolution> FrankCloseFit::heave_solution(double omega_radps) const {
  if (!(omega_radps > 0.0) || !std::isfinite(omega_radps)) {
    return Status::invalid_argument("omega_radps = " + std::to_string(omega_radps) + "; must be finite and > 0");
  }
  const double g = options_.gravity_mps2;
  const double nu = omega_radps * omega_radps / g;
  const int n = static_cast<int>(panels_.size());
  const int sources = source_count();
  // Row-major regular-part integrals, then the collocation matrix: body rows
  // σ_i/2 + (1/2π)∫∂G/∂n_i = n_z,i; lid rows ∂φ/∂z(0⁻) = νφ_i − σ_i = 0.
  std::vector<Complex> regular_potential(static_cast<std::size_t>(sources) * sources, 0.0);
  std::vector<Complex> regular_normal(static_cast<std::size_t>(n) * sources, 0.0);
  integrate_regular_part(nu, regular_potential.data(), regular_normal.data());
  std::vector<double> system_re(static_cast<std::size_t>(sources) * sources);
  std::vector<double> system_im(system_re.size());
  std::vector<Complex> sigma(sources, 0.0);
  for (int i = 0; i < sources; ++i) {
    for (int j = 0; j < sources; ++j) {
      const std::size_t ij = static_cast<std::size_t>(i) * sources + j;
      const std::size_t column_major = static_cast<std::size_t>(j) * sources + i;
      Complex a;
      if (i < n) {
        a = ((i == j) ? 0.5 : 0.0) + (log_normal_derivative_[ij] + regular_normal[ij]) * kInverseTwoPi;
      } else {
        a = nu * kInverseTwoPi * (log_potential_[ij] + regular_potential[ij]) - ((i == j) ? 1.0 : 0.0);
      }
      system_re[column_major] = a.real();
      system_im[column_major] = a.imag();
    }
    if (i < n) sigma[i] = panels_[i].nz;
  }
  DenseComplexLu lu;
  lu.factorize(sources, system_re, system_im);
  lu.solve(sigma.data());
  std::vector<Complex> phi(n, 0.0);  // φ_i = (1/2π) Σ_j (∫ln r + ln r1 + G_reg) σ_j
  for (int i = 0; i < n; ++i) {
    Complex sum = 0.0;
    for (int j = 0; j < sources; ++j) {
      const std::size_t ij = static_cast<std::size_t>(i) * sources + j;
      sum += mul(log_potential_[ij] + regular_potential[ij], sigma[j]);
    }
    phi[i] = sum * kInverseTwoPi;
  }

  HeaveRadiationSolution solution;
  solution.panel_potential = phi;
  SectionHeaveCoefficients& out = solution.coefficients;
  out.omega_radps = omega_radps;
  Complex pressure_integral = 0.0, far = 0.0;
  for (int j = 0; j < n; ++j) pressure_integral += 2.0 * phi[j] * panels_[j].nz * panels_[j].length;
  for (int j = 0; j < sources; ++j) {
    double strength_integral = 0.0;  // ∫ e^(νζ) cos νη ds over the panel
    for (int q = near_begin_[j]; q < near_begin_[j] + options_.gauss_points_near; ++q) {
      const QuadraturePoint& sp = source_points_[q];
      strength_integral += sp.weight * std::exp(nu * sp.zeta) * std::cos(nu * sp.eta);
    }
    far += sigma[j] * strength_integral;
  }
  const double rho = options_.density_kgpm3;
  out.added_mass_kgpm = -rho * pressure_integral.real();
  out.damping_kgpms = -rho * omega_radps * pressure_integral.imag();
  out.far_field_potential = Complex(0.0, -2.0) * far;  // (1/2π)·(−2πi)·2 cos
  out.amplitude_ratio = omega_radps * omega_radps * std::abs(out.far_field_potential) / g;
  out.damping_from_far_field_kgpms = rho * omega_radps * std::norm(out.far_field_potential);
  out.rcond = lu.rcond();
  out.irregular_frequency_suppressed = !lid_panels_.empty();
  out.above_irregular_frequency_bound =
      nu >= options_.irregular_bound_margin * irregular_wavenumber_lower_bound_radpm();
  const double threshold =
      lid_panels_.empty() ? options_.irregular_rcond_threshold : options_.irregular_rcond_threshold_with_lid;
  out.irregular_frequency_suspected = out.above_irregular_frequency_bound && out.rcond < threshold;
  return solution;
}

}  // namespace seaprop
