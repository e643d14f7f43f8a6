// Lewis sections and their heave coefficients by the Ursell–Tasai multipole
// method: the fast option for parametric hulls (docs/engine.md §3.1).
//
// Lewis (1929) map of the unit circle, θ from the keel (θ = 0) to the
// waterline (θ = π/2), depth d = −z (docs/reference_formulas.md "Lewis forms"):
//   y = M[(1 + a1) sin θ − a3 sin 3θ],  d = M[(1 − a1) cos θ + a3 cos 3θ],
// i.e. d + iy = M(ζ − a1/ζ + a3/ζ³) with ζ = ρe^(iθ), ρ ≥ 1 the fluid.
// Coefficients from H0 = B/(2T) and σ = A/(BT); σ is clamped to the
// admissible range 3π/32·(2 − H0) (H0 ≤ 1; 2 − 1/H0 above) ≤ σ ≤
// π/32·(10 + H0 + 1/H0), and the clamp is reported.
//
// Ursell (1949) / Tasai (1959): φ = s·G0 + Σ_m p_m φ_2m with G0 the pulsating
// source at the origin (pulsating_source.h) and the wave-free multipoles
//   φ_2m = Re{ζ^(−2m) + νM[ζ^(1−2m)/(2m−1) + a1 ζ^(−1−2m)/(2m+1)
//                             − 3a3 ζ^(−3−2m)/(2m+3)]},
// which satisfy ∂φ/∂z = νφ on z = 0 exactly (derived from the map; reduces to
// Ursell's cos 2mθ/ρ^2m + νR cos(2m−1)θ/((2m−1)ρ^(2m−1)) for the circle).
// The body condition ∂φ/∂n = n_z is met in the least-squares sense at
// collocation points; the pressure integral is by the midpoint rule in θ.
// Usage:
//   auto lewis = LewisForm::create(beam_m, draught_m, area_m2);
//   auto section = UrsellTasaiSection::create(*lewis, {});   // once per section
//   auto c = section->heave(omega_radps);                      // per frequency
#pragma once

#include <vector>

#include "engine/common/status.h"
#include "engine/hull/lewis_section.h"
#include "engine/seakeeping/frank_close_fit.h"
#include "engine/seakeeping/pulsating_source.h"
#include "engine/seakeeping/section_contour.h"

namespace seaprop {

// A Lewis section (the hull's fit, engine/hull/lewis_section.h) given by its
// area, with the contour in the seakeeping's SectionPoint form.
class LewisForm {
 public:
  // B > 0, T > 0, A > 0 (InvalidArgument naming the parameter otherwise).
  static Result<LewisForm> create(double beam_m, double draught_m, double area_m2);

  double a1() const { return fit_.a1; }
  double a3() const { return fit_.a3; }
  double scale_m() const { return fit_.scale_m; }  // M
  double sigma_requested() const { return fit_.sigma_requested; }
  double sigma_used() const { return fit_.sigma; }
  bool sigma_clamped() const { return fit_.clamped; }
  double beam_m() const { return fit_.beam_m; }
  double draught_m() const { return fit_.draught_m; }

  // Contour point at θ ∈ [0, π/2] (ρ = 1).
  SectionPoint point(double theta_rad) const;
  // n + 1 points from keel to waterline, equally spaced in θ.
  SectionContour contour(int panel_count) const;

 private:
  LewisSection fit_;
};

struct UrsellTasaiOptions {
  double density_kgpm3 = 1025.0;
  double gravity_mps2 = 9.80665;
  int multipoles = 8;           // N wave-free multipoles (6 vs 20: < 0.1 % on the semicircle)
  int collocation_points = 24;  // on 0 < θ < π/2
  int quadrature_points = 48;   // pressure integral
};

// One Lewis form's Ursell–Tasai problem with its frequency-independent part
// done once. Each multipole splits as φ_2m = A_2m + νM·B_2m, with
//   A_2m = Re ζ^(−2m),
//   B_2m = Re[ζ^(1−2m)/(2m−1) + a1 ζ^(−1−2m)/(2m+1) − 3a3 ζ^(−3−2m)/(2m+3)],
// so the contour geometry, A, B and their normal derivatives are tabulated at
// the collocation and quadrature points on creation, and a frequency costs
// the pulsating source at those points and the least-squares solve. A
// parametric hull's strip theory evaluates 40 sections at every wave
// component: the tabulation takes the multipoles out of that loop.
class UrsellTasaiSection {
 public:
  // InvalidArgument unless multipoles >= 1, collocation_points > multipoles
  // and quadrature_points >= 2.
  static Result<UrsellTasaiSection> create(const LewisForm& lewis, const UrsellTasaiOptions& options);

  // Heave a33, b33 and the far-field amplitude at ω > 0 (no irregular
  // frequencies: the flag is always false; rcond is not computed and left 0).
  Result<SectionHeaveCoefficients> heave(double omega_radps) const;

 private:
  // The pulsating source at the origin seen from a contour point, its
  // frequency-independent part: the table coordinates of the regular part
  // and the singular part ln r + ln r1 = ln r² (r = r1 for a source on the
  // surface) with its gradient 2(y, z)/r².
  struct SourcePoint {
    double abs_y_m = 0, z_m = 0;
    SourcePairGeometry pair;
    double log_r_squared = 0, singular_d_dy = 0, singular_d_dz = 0;
  };
  struct CollocationPoint {
    SourcePoint source;
    double ny = 0, nz = 0;
    std::vector<double> a_normal_derivative, b_normal_derivative;  // per multipole m = 1..N
  };
  struct QuadraturePoint {
    SourcePoint source;
    double pressure_weight_m = 0;  // 2 n_z ds for ∮φ n_z ds over both sides
    std::vector<double> a_value, b_value;
  };
  static SourcePoint source_point(double y_m, double z_m);
  // G0 and ∇G0 at ν: the regular part from ScaledE1PlusLogTable (within
  // ~1e-9 of the series, pulsating_source.h) plus the singular part.
  static SourceInfluence source(const SourcePoint& p, double nu_radpm, double log_nu);
  UrsellTasaiOptions options_;
  double scale_m_ = 0.0;  // M of the map
  std::vector<CollocationPoint> collocation_;
  std::vector<QuadraturePoint> quadrature_;
};

// UrsellTasaiSection::create(lewis, options) then heave(ω), for one frequency.
Result<SectionHeaveCoefficients> ursell_tasai_heave(const LewisForm& lewis, double omega_radps,
                                                    const UrsellTasaiOptions& options);

}  // namespace seaprop
