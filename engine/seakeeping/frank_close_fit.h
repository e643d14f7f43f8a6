// Frank close-fit method for the heave added mass and damping of a symmetric
// ship section in deep water (Frank 1967, "Oscillation of cylinders in or
// below the free surface of deep fluids", NSRDC Report 2375; docs/engine.md §3.1).
//
// The radiation potential of heave with unit velocity amplitude is a source
// distribution over the wetted contour (constant strength per straight
// panel, mirrored on the port side) with the pulsating source G
// (pulsating_source.h): φ = (1/2π)∫σG ds. Collocation at panel midpoints of
//   σ_i/2 + (1/2π) Σ_j σ_j ∫_j ∂G/∂n_i ds = n_z,i
// (n out of the body into the fluid). ln r and ln r1 are integrated
// analytically over each panel, the regular rest by Gauss–Legendre.
// Pressure p = iωρφ gives the force −∫p n_z ds = (iω a33 − b33)·V, so
//   a33 = −ρ Re ∮φ n_z ds,  b33 = −ρω Im ∮φ n_z ds   (both sides of the contour).
// The far field φ → Φ_far e^(νz) e^(iν|y|) gives the amplitude ratio
// Ā = ω²|Φ_far|/g and the energy identity b33 = ρω|Φ_far|².
//
// Submerged sections (SectionContourKind::kSubmerged, a bulb below the
// water at its station; Frank 1967 treats cylinders "in or below" the free
// surface): the same source distribution and Green function over the closed
// contour, lowest centreplane point → highest and mirrored. The contour does
// not meet z = 0, so there is no waterline beam and no lid, and a fully
// submerged body has no irregular frequencies (below): the flags stay false.
// For a deeply submerged circle of radius R at depth h the heave solution
// tends to the dipole R²·∂G/∂ζ, Φ_far = −2πiνR²e^(−νh), so
// b33 → 4π²ρων²R⁴e^(−2νh) and a33 → ρπR² (submerged_section_test).
//
// Irregular frequencies (surface-piercing sections). The plain source formulation fails where the
// interior Dirichlet problem (φ = 0 on the contour, ∂φ/∂z = νφ on the
// interior waterline) has an eigenvalue (John 1950). They are removed
// (default, `remove_irregular_frequencies`) by the interior-lid method of
// Ohmatsu (1975): sources also on the interior waterline ("lid", |y| < B/2,
// z = 0) with the condition that the interior flow has no vertical velocity
// there. At z = 0⁻ the source layer gives ∂φ/∂z = νφ − σ (∂G/∂z = νG on
// z = 0 away from the source, and −2π δ from a source on z = 0), so the lid
// rows read νφ_i − σ_i = 0. Uniqueness at every ν: with n_z = 0 the exterior
// potential vanishes, the single layer is continuous, so the interior
// potential is 0 on the contour with ∂φ/∂z = 0 on the lid, hence 0; both
// source jumps then vanish. (The semicircle's first symmetric irregular
// frequency, where the plain system is singular, is νR = 1.82: 1.824, 1.820,
// 1.820, 1.818 with 20, 40, 80, 160 panels.)
// Detection and report (documented rule, per frequency, never silently
// smoothed): a frequency is flagged when
//   (1) ν ≥ 0.9·ν_rect, ν_rect = (π/B) coth(πT/B) the first symmetric eigenvalue of the
//       circumscribing B × T rectangle, which is a lower bound of the
//       section's own first irregular frequency (domain monotonicity); and
//   (2) the reciprocal condition number of the collocation matrix (LAPACK-
//       style 1-norm estimate) is below `irregular_rcond_threshold`, or
//       below `irregular_rcond_threshold_with_lid` for the lid system, whose
//       rcond is lower but smooth in ν (0.015–0.3 on the semicircle and the
//       B/T = 2 rectangle up to 1.5 ν_rect, no dip at their irregular
//       frequencies; frank_close_fit_test): a value below 1e-3
//       there means the lid did not remove a near-singularity.
// The coefficients also say whether the lid was used and whether ν was above
// the bound (1), i.e. where the plain formulation could have been spoilt.
// Cost: the regular part from a table (ScaledE1PlusLogTable), one evaluation
// per pair of mutually far midpoints, a plain-arithmetic LU
// (frank_close_fit_linear_system.h): ~0.06–0.08 ms CPU per (section,
// frequency) at 30 panels + lid (bench/seakeeping_section_bench).
// Usage:
//   auto fit = FrankCloseFit::create(contour, {});
//   auto c = fit->heave(omega_radps);   // c->added_mass_kgpm, c->damping_kgpms
#pragma once

#include <complex>
#include <vector>

#include "engine/common/status.h"
#include "engine/seakeeping/pulsating_source.h"
#include "engine/seakeeping/section_contour.h"

namespace seaprop {

struct FrankCloseFitOptions {
  double density_kgpm3 = 1025.0;
  double gravity_mps2 = 9.80665;
  // Gauss points for the regular part: more where the collocation point is
  // within near_distance_panels panel lengths of the panel's image (the ln r1
  // gradient singularity). Accuracy at 30 panels is limited by the panels,
  // not by these (frank_close_fit_test).
  int gauss_points_near = 4;
  int gauss_points_far = 1;
  double near_distance_panels = 2.0;
  double irregular_rcond_threshold = 0.1;
  double irregular_rcond_threshold_with_lid = 1e-3;
  double irregular_bound_margin = 0.9;  // discretisation lowers the eigenvalue a little
  // Interior-lid irregular-frequency removal (see above); lid_panel_count 0
  // chooses one lid panel per 4 mean body panel lengths (at least 2).
  bool remove_irregular_frequencies = true;
  int lid_panel_count = 0;
  // The wave part of G from ScaledE1PlusLogTable (default) or from the direct
  // E1 evaluation per quadrature point (the slower reference path).
  bool tabulated_green_function = true;
};

// Per unit length of section, for heave with velocity amplitude 1 m/s.
struct SectionHeaveCoefficients {
  double omega_radps = 0.0;
  double added_mass_kgpm = 0.0;                  // a33
  double damping_kgpms = 0.0;                    // b33
  std::complex<double> far_field_potential;      // Φ_far (m²/s per m/s)
  double amplitude_ratio = 0.0;                  // Ā = wave amplitude / heave amplitude
  double damping_from_far_field_kgpms = 0.0;     // ρω|Φ_far|²
  double rcond = 0.0;                            // of the collocation matrix
  bool irregular_frequency_suspected = false;    // rule (1) and (2): do not use silently
  bool irregular_frequency_suppressed = false;   // solved with the interior lid
  bool above_irregular_frequency_bound = false;  // rule (1) alone
};

// The radiation solution on the panels, for the sectional exciting force the
// strip theory computes from it (Froude–Krylov + diffraction, STF 1970 /
// Haskind): φ̂ at each panel midpoint for unit heave velocity.
struct HeaveRadiationSolution {
  SectionHeaveCoefficients coefficients;
  std::vector<std::complex<double>> panel_potential;  // φ̂ at midpoints (m²/s per m/s)
};

class FrankCloseFit {
 public:
  // Validates the contour (y ≥ 0, z ≤ 0, no zero-length panel; surface-
  // piercing: ≥ 2 points, first on y = 0, last on z = 0; submerged: ≥ 3
  // points, first and last on y = 0, every z < 0, anticlockwise) and
  // precomputes the frequency-independent ln r + ln r1 influence matrices.
  static Result<FrankCloseFit> create(const SectionContour& contour, const FrankCloseFitOptions& options);

  // Heave coefficients at ω > 0 (InvalidArgument otherwise).
  Result<SectionHeaveCoefficients> heave(double omega_radps) const;
  // The same plus the panel potentials.
  Result<HeaveRadiationSolution> heave_solution(double omega_radps) const;

  // ∮ e^(kz) n_z ds over both sides (m): the Froude–Krylov heave force per
  // unit length of a head- or following-sea incident wave of amplitude ζa
  // and wavenumber k is −ρgζa·(this)·e^(−ikx) (n into the fluid, so the
  // integral is −B at k = 0: the hydrostatic restoring ρgB). For a submerged
  // section the contour is closed and, by the divergence theorem, the
  // integral is k·∬e^(kz) dA over the section: 0 at k = 0 (no waterplane),
  // ≈ kA·e^(k z̄) for a small section with centroid depth −z̄, and
  // 2πR·I1(kR)·e^(−kh) for a circle of radius R at depth h; the force is
  // −ρgkζa∬e^(kz)dA, the fluid mass times the incident vertical acceleration.
  double froude_krylov_heave_integral_m(double wavenumber_radpm) const;

  // ν_rect = (π/B) coth(πT/B) in rad/m (see the irregular-frequency rule);
  // +∞ for a submerged section (no irregular frequencies).
  double irregular_wavenumber_lower_bound_radpm() const;

  bool submerged() const { return submerged_; }
  int panel_count() const { return static_cast<int>(panels_.size()); }
  int lid_panel_count() const { return static_cast<int>(lid_panels_.size()); }

  struct Panel {
    double ya, za, yb, zb;  // end points
    double ym, zm;          // midpoint (collocation point)
    double length, ny, nz;  // unit normal into the fluid
  };
  struct QuadraturePoint {
    double eta, zeta, weight;
  };

  // Panels (starboard half, in the contour's order) the potentials refer to.
  const std::vector<Panel>& panels() const { return panels_; }

 private:
  FrankCloseFit() = default;

  // One quadrature point of a source panel (or its port mirror) seen from one
  // collocation point: the frequency-independent part of the wave term.
  struct PairTerm {
    SourcePairGeometry geometry;
    double weight;
    int source_point;  // index into source_points_
    int kind;          // kDirect, kDirectNegativeY, kMirrored
  };
  // Influence of panel j at collocation point i by its quadrature points.
  struct PanelPair {
    int row, column;
    int begin, end;  // into pair_terms_
  };
  // Panels i < j far from each other's images, both integrated by their
  // midpoint: the regular part is symmetric in the two midpoints (it depends
  // on |y − η| and z + ζ), so one evaluation serves (i, j) and (j, i).
  struct MidpointPair {
    int i, j;
    SourcePairGeometry direct;    // field m_i, source m_j
    SourcePairGeometry mirrored;  // field m_i, source (−η_j, ζ_j)
  };

  void build_panels(const SectionContour& contour);
  void build_influences();
  int source_count() const { return static_cast<int>(panels_.size() + lid_panels_.size()); }
  const Panel& source_panel(int j) const;
  int far_points(int j) const;  // Gauss points of source panel j away from its image
  // ∫ of the regular part of G and of its normal derivative at ν, row-major
  // rows × sources (the normal derivative for body rows only).
  void integrate_regular_part(double nu, std::complex<double>* potential, std::complex<double>* normal) const;

  FrankCloseFitOptions options_;
  bool submerged_ = false;
  double beam_m_ = 0.0;
  double draught_m_ = 0.0;
  std::vector<Panel> panels_;      // body: collocation rows 0..n_b−1, sources 0..n_b−1
  std::vector<Panel> lid_panels_;  // interior waterline, after the body in both
  std::vector<QuadraturePoint> source_points_;
  std::vector<int> near_begin_, far_begin_;  // per source panel into source_points_
  std::vector<PairTerm> pair_terms_;
  std::vector<PanelPair> panel_pairs_;
  std::vector<MidpointPair> midpoint_pairs_;
  std::vector<double> log_potential_;          // rows × sources, ∫(ln r + ln r1)
  std::vector<double> log_normal_derivative_;  // body rows × sources
};

}  // namespace seaprop
