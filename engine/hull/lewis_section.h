// Lewis-form sections: the two-parameter conformal map of the unit circle
// fitted to a section's beam B, draught T and area coefficient σ
// (F. M. Lewis 1929; docs/reference_formulas.md "Lewis forms"):
//   y = M[(1 + a1) sin θ − a3 sin 3θ],  z = −M[(1 − a1) cos θ + a3 cos 3θ],
// θ from 0 (keel) to π/2 (waterline), with H0 = B/(2T),
//   c1 = 3 + 4σ/π + (1 − 4σ/π)((H0 − 1)/(H0 + 1))²,
//   a3 = (−c1 + 3 + √(9 − 2 c1))/c1,  a1 = (H0 − 1)/(H0 + 1)·(a3 + 1),
//   M = B/(2(1 + a1 + a3)).
// σ outside the admissible range gives re-entrant contours; it is clamped
// to the range and the clamping is reported.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/common/status.h"

namespace seaprop {

struct SigmaRange {
  double min = 0;
  double max = 0;
};

// Admissible σ for H0: 3π/32·(2 − H0) (H0 ≤ 1) or 3π/32·(2 − 1/H0) (H0 > 1)
// up to π/32·(10 + H0 + 1/H0).
SigmaRange lewis_sigma_range(double h0);

struct LewisSection {
  double beam_m = 0;
  double draught_m = 0;
  double sigma_requested = 0;
  double sigma = 0;  // used (clamped into the admissible range)
  bool clamped = false;
  double a1 = 0, a3 = 0, scale_m = 0;  // a1, a3, M

  // The contour point (y, z) at θ ∈ [0, π/2].
  Eigen::Vector2d point(double theta_rad) const;
  // n + 1 points (y ≥ 0, z ≤ 0) at θ = k·π/(2n), keel → waterline.
  std::vector<Eigen::Vector2d> contour(int n) const;
};

// A section of beam B, draught T and area coefficient σ ∈ (0, 1]
// (InvalidArgument naming the value otherwise).
Result<LewisSection> lewis_section(double beam_m, double draught_m, double sigma);

// The fit itself, the one both the hull's sections and the seakeeping's
// Ursell–Tasai sections use: B and T finite and > 0 are the caller's to
// check; any σ > 0 is clamped into the admissible range.
LewisSection fit_lewis_section(double beam_m, double draught_m, double sigma);

}  // namespace seaprop
