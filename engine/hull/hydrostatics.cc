#include "engine/hull/hydrostatics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace seaprop {
namespace {

// Sums over the wetted surface (waterline frame, z = 0 the waterplane).
struct WetSums {
  double area = 0;
  double v = 0, vx = 0, vy = 0, vz = 0;            // ∫ {1, x, y, z} dV
  double a = 0, ax = 0, ay = 0, axx = 0, ayy = 0;  // waterplane ∫ {1, x, y, x², y²} dA
  double contour_area = 0;                         // waterplane area by Green's theorem
  double wl_xmin = kInf, wl_xmax = -kInf, wl_ymin = kInf, wl_ymax = -kInf;
  double sub_xmin = kInf, sub_xmax = -kInf;
  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

// Integrals over one flat triangle (a, b, c), N = (b − a) × (c − a). The
// edge-midpoint rule is exact for quadratic integrands.
void add_triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, WetSums& s) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double half_nz = 0.5 * n.z();
  s.area += 0.5 * n.norm();
  const Eigen::Vector3d m[3] = {0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)};
  double xz = 0, yz = 0, zz = 0, xx = 0, yy = 0;
  for (const Eigen::Vector3d& p : m) {
    xz += p.x() * p.z();
    yz += p.y() * p.z();
    zz += p.z() * p.z();
    xx += p.x() * p.x();
    yy += p.y() * p.y();
  }
  const double mean_x = (a.x() + b.x() + c.x()) / 3, mean_y = (a.y() + b.y() + c.y()) / 3;
  s.v += half_nz * (a.z() + b.z() + c.z()) / 3;  // F = (0, 0, z)
  s.vx += half_nz * xz / 3;                      // F = (0, 0, xz)
  s.vy += half_nz * yz / 3;                      // F = (0, 0, yz)
  s.vz += half_nz * zz / 6;                      // F = (0, 0, z²/2)
  s.a -= half_nz;                                // closure: ∫wp f dA = −∫wet f n_z dS
  s.ax -= half_nz * mean_x;
  s.ay -= half_nz * mean_y;
  s.axx -= half_nz * xx / 3;
  s.ayy -= half_nz * yy / 3;
  for (const Eigen::Vector3d* p : {&a, &b, &c}) {
    s.sub_xmin = std::min(s.sub_xmin, p->x());
    s.sub_xmax = std::max(s.sub_xmax, p->x());
  }
}

// Clips triangle (p0, p1, p2) to z < 0 (points at z = 0 count as dry, so a
// triangle lying in the waterplane drops out) and accumulates the wet part;
// the cut segment adds −∫ x dy to the contour area (the wetted surface's
// boundary runs opposite to the waterplane's counter-clockwise boundary).
void add_clipped(const Eigen::Vector3d* p, WetSums& s) {
  Eigen::Vector3d poly[4];
  bool cut[4];
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d& a = p[k];
    const Eigen::Vector3d& b = p[(k + 1) % 3];
    const bool wet_a = a.z() < 0, wet_b = b.z() < 0;
    if (wet_a) poly[n] = a, cut[n++] = false;
    if (wet_a != wet_b) {
      // Interpolate from the wet end so both triangles sharing the edge
      // produce the same point up to rounding.
      const Eigen::Vector3d& w = wet_a ? a : b;
      const Eigen::Vector3d& d = wet_a ? b : a;
      Eigen::Vector3d q = w + (d - w) * (w.z() / (w.z() - d.z()));
      q.z() = 0;
      poly[n] = q, cut[n++] = true;
    }
  }
  if (n < 3) return;
  for (int k = 1; k + 1 < n; ++k) add_triangle(poly[0], poly[k], poly[k + 1], s);
  for (int k = 0; k < n; ++k) {
    const int j = (k + 1) % n;
    if (!cut[k] || !cut[j]) continue;
    s.contour_area -= 0.5 * (poly[k].x() + poly[j].x()) * (poly[j].y() - poly[k].y());
    for (const Eigen::Vector3d* q : {&poly[k], &poly[j]}) {
      s.wl_xmin = std::min(s.wl_xmin, q->x());
      s.wl_xmax = std::max(s.wl_xmax, q->x());
      s.wl_ymin = std::min(s.wl_ymin, q->y());
      s.wl_ymax = std::max(s.wl_ymax, q->y());
    }
  }
}

WetSums integrate_wetted(const TriangleMesh& mesh, const WaterlinePlacement& placement) {
  WetSums s;
  Eigen::Vector3d tri[3];
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    for (int k = 0; k < 3; ++k) tri[k] = placement.to_waterline(mesh.vertices[3 * t + k]);
    add_clipped(tri, s);
  }
  if (s.v < 0) {  // inward-oriented normals: every signed integral flips
    for (double* q : {&s.v, &s.vx, &s.vy, &s.vz, &s.a, &s.ax, &s.ay, &s.axx, &s.ayy, &s.contour_area}) *q = -*q;
  }
  return s;
}

Status check_closed_below_water(const WetSums& s) {
  const double tol = 1e-6 * std::max(std::abs(s.a), std::abs(s.contour_area)) + 1e-14;
  if (std::abs(s.a - s.contour_area) > std::max(tol, 1e-9 * s.area)) {
    return Status::failed_precondition(
        "hull surface is not closed below the waterline (or not consistently oriented): waterplane area " +
        std::to_string(s.a) + " m² from the wetted surface vs " + std::to_string(s.contour_area) +
        " m² from the waterline contour");
  }
  return Status::ok();
}

}  // namespace

Result<Hydrostatics> compute_hydrostatics(const TriangleMesh& mesh, const HydrostaticsInput& input) {
  RETURN_IF_ERROR(validate_placement(input.placement));
  if (!(input.density_kgpm3 > 0) || !(input.gravity_mps2 > 0)) {
    return Status::invalid_argument("density_kgpm3 = " + std::to_string(input.density_kgpm3) +
                                    ", gravity_mps2 = " + std::to_string(input.gravity_mps2) + ": must be > 0");
  }
  const WetSums s = integrate_wetted(mesh, input.placement);
  if (s.area > 0) {
    RETURN_IF_ERROR(check_closed_below_water(s));
  }
  if (!(s.v > 0) || !(s.a > 0)) {
    return Status::failed_precondition(
        "hull is not immersed at draughts aft " + std::to_string(input.placement.draughts.aft_m) + " m, fore " +
        std::to_string(input.placement.draughts.fore_m) + " m (volume " + std::to_string(s.v) + " m³)");
  }
  const WaterlinePlacement& pl = input.placement;
  const double rho_g = input.density_kgpm3 * input.gravity_mps2;
  Hydrostatics h;
  h.volume_m3 = s.v;
  h.displacement_kg = input.density_kgpm3 * s.v;
  const Eigen::Vector3d b_w(s.vx / s.v, s.vy / s.v, s.vz / s.v);
  h.centre_of_buoyancy_m = pl.to_keel(b_w);
  h.waterplane_area_m2 = s.a;
  const double xf = s.ax / s.a, yf = s.ay / s.a;
  h.lcf_m = pl.to_keel({xf, yf, 0}).x();
  h.waterplane_inertia_transverse_m4 = s.ayy - s.a * yf * yf;
  h.waterplane_inertia_longitudinal_m4 = s.axx - s.a * xf * xf;
  h.bm_transverse_m = h.waterplane_inertia_transverse_m4 / s.v;
  h.bm_longitudinal_m = h.waterplane_inertia_longitudinal_m4 / s.v;
  const double kb = h.centre_of_buoyancy_m.z(), kg = input.reference_point_m.z();
  h.gm_transverse_m = kb + h.bm_transverse_m - kg;
  h.gm_longitudinal_m = kb + h.bm_longitudinal_m - kg;
  h.wetted_surface_m2 = s.area;
  h.waterline_x_min_m = s.wl_xmin;
  h.waterline_x_max_m = s.wl_xmax;
  h.waterline_beam_m = s.wl_ymax - s.wl_ymin;
  h.submerged_x_min_m = s.sub_xmin;
  h.submerged_x_max_m = s.sub_xmax;
  const Eigen::Vector3d r_w = pl.to_waterline(input.reference_point_m);
  h.c33_npm = rho_g * s.a;
  h.c35_n = -rho_g * (s.ax - r_w.x() * s.a);
  const double i_ref = s.axx - 2 * r_w.x() * s.ax + r_w.x() * r_w.x() * s.a;
  h.c55_nm = rho_g * (i_ref + s.v * (b_w.z() - r_w.z()));
  return h;
}

EquilibriumCheck check_equilibrium(const Hydrostatics& h, const HydrostaticsInput& input, double mass_kg) {
  EquilibriumCheck c;
  c.displacement_kg = h.displacement_kg;
  c.mass_kg = mass_kg;
  c.imbalance_kg = h.displacement_kg - mass_kg;
  c.imbalance_fraction = c.imbalance_kg / mass_kg;
  c.lcb_m = h.centre_of_buoyancy_m.x();
  c.lcg_m = input.reference_point_m.x();
  const WaterlinePlacement& pl = input.placement;
  c.lever_m = pl.to_waterline(h.centre_of_buoyancy_m).x() - pl.to_waterline(input.reference_point_m).x();
  c.trimming_moment_nm = -input.gravity_mps2 * h.displacement_kg * c.lever_m;
  return c;
}

Result<Draughts> solve_equilibrium_draughts(const TriangleMesh& mesh, const HydrostaticsInput& input, double mass_kg,
                                            const EquilibriumOptions& options) {
  if (!(mass_kg > 0)) return Status::invalid_argument("mass_kg = " + std::to_string(mass_kg) + ": must be > 0");
  const double lpp = input.placement.lpp_m;
  // Unknowns u = (TA, TF); residuals r = (ρ∇/m − 1, lever/Lpp).
  auto residual = [&](const Eigen::Vector2d& u, Eigen::Vector2d& r) -> Status {
    HydrostaticsInput in = input;
    in.placement.draughts = {u[0], u[1]};
    ASSIGN_OR_RETURN(auto h, compute_hydrostatics(mesh, in));
    const EquilibriumCheck c = check_equilibrium(h, in, mass_kg);
    r = {c.imbalance_fraction, c.lever_m / lpp};
    return Status::ok();
  };
  Eigen::Vector2d u(input.placement.draughts.aft_m, input.placement.draughts.fore_m), r;
  RETURN_IF_ERROR(residual(u, r));
  const double step = 1e-5 * std::max(u.mean(), 1e-3 * lpp);
  for (int it = 0; it < options.max_iterations; ++it) {
    if (r.cwiseAbs().maxCoeff() < options.tolerance_fraction) return Draughts{u[0], u[1]};
    Eigen::Matrix2d jac;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d up = u, rp;
      up[k] += step;
      RETURN_IF_ERROR(residual(up, rp));
      jac.col(k) = (rp - r) / step;
    }
    Eigen::Vector2d du = -jac.fullPivLu().solve(r);
    // Limit a step to a fraction of the mean draught: Newton from a poor
    // start must not jump out of the hull.
    const double limit = 0.25 * std::max(u.mean(), 1e-3 * lpp);
    if (du.cwiseAbs().maxCoeff() > limit) du *= limit / du.cwiseAbs().maxCoeff();
    u += du;
    RETURN_IF_ERROR(residual(u, r));
  }
  return Status::failed_precondition("equilibrium draughts did not converge in " +
                                     std::to_string(options.max_iterations) + " iterations (residuals " +
                                     std::to_string(r[0]) + ", " + std::to_string(r[1]) + ")");
}

}  // namespace seaprop
