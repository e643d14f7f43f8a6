// Discretisation uncertainty from three solutions of a systematic
// refinement (ITTC 7.5-03-01-01; Roache 1998; thesis Eqs. 51–54 and 56).
//
// Solutions S1 (fine), S2 (medium), S3 (coarse) at a constant refinement
// ratio r > 1 (grid spacing, time step or angle increment):
//   ε21 = S2 − S1,  ε32 = S3 − S2,  R = ε21/ε32;
//   0 < R < 1 monotonic convergence, −1 < R < 0 oscillatory convergence,
//   R ≥ 1 monotonic divergence, R ≤ −1 oscillatory divergence;
//   p = ln(ε32/ε21)/ln r                               (Eq. 51)
//   δRE = ε21/(r^p − 1),  S_extrapolated = S1 − δRE   (Richardson)
//   GCI21 = 1.25 |ε21/S1|/(r^p − 1),  GCI32 = 1.25 |ε32/S2|/(r^p − 1)
//   asymptotic ratio GCI32/(r^p GCI21) ≈ 1              (Eq. 54)
//   CG = (r^p − 1)/(r^pth − 1), pth = 2 (Stern's correction factor);
//   UG = [9.6 (1 − CG)² + 1.1] |δRE| if |1 − CG| < 0.125,
//        [2 |1 − CG| + 1] |δRE|       otherwise;
//   range uncertainty U = ½ Fs (φmax − φmin), Fs = 3      (Eq. 56)
//
// Each GCI is normalised by the FINER solution of its pair (Roache's
// standard form). The thesis prints Eqs. 52–53 with the coarser value (and
// 2^p for r^p) in the denominator; only the standard form reproduces the
// ratios the thesis reports for its Table 2 (0.979 KT, 0.964 KQ), see
// tests/engine/analysis/verification_test.cc.
//
// Usage:
//   auto v = grid_convergence({.fine = 0.1708, .medium = 0.1743,
//                              .coarse = 0.18257, .refinement_ratio = std::sqrt(2.0)});
//   if (v.is_ok() && v->richardson) use(v->richardson->gci21);
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/common/status.h"

namespace seaprop {

enum class ConvergenceType {
  kMonotonic,              // 0 < R < 1
  kOscillatory,            // −1 < R < 0
  kMonotonicDivergence,    // R ≥ 1 (includes equal differences, R = 1)
  kOscillatoryDivergence,  // R ≤ −1 (includes R = −1)
  kFinePairIdentical,      // ε21 = 0, ε32 ≠ 0: R = 0, nothing left to converge
  kAllIdentical,           // ε21 = ε32 = 0
};
const char* convergence_type_name(ConvergenceType type);
bool is_divergent(ConvergenceType type);

struct RefinementTriple {
  double fine = 0;              // S1
  double medium = 0;            // S2
  double coarse = 0;            // S3
  double refinement_ratio = 0;  // r > 1
};

// The quantities that exist only when the observed order p is positive and
// finite, i.e. for monotonic and oscillatory convergence (for oscillatory
// convergence p uses |ε32/ε21| and is indicative only: ITTC recommends the
// range uncertainty there). GCIs are fractions (0.0188, not 1.88 %).
struct RichardsonEstimate {
  double observed_order = 0;     // p (Eq. 51)
  double r_to_p = 0;             // r^p
  double richardson_error = 0;   // δRE = ε21/(r^p − 1)
  double extrapolated = 0;       // S1 − δRE
  double gci21 = 0;              // 1.25 |ε21/S1|/(r^p − 1)
  double gci32 = 0;              // 1.25 |ε32/S2|/(r^p − 1)
  double asymptotic_ratio = 0;   // GCI32/(r^p GCI21) (Eq. 54)
  double correction_factor = 0;  // CG, pth = 2
  double grid_uncertainty = 0;   // UG (Stern)
};

struct GridConvergence {
  RefinementTriple solutions;
  double epsilon21 = 0, epsilon32 = 0;
  double convergence_ratio = 0;  // R; ±inf when ε32 = 0 and ε21 ≠ 0, 0 when both are 0
  ConvergenceType type = ConvergenceType::kAllIdentical;
  std::optional<RichardsonEstimate> richardson;
  double range_uncertainty = 0;  // Eq. 56 over the three solutions, Fs = 3
  std::string description;       // one line, e.g. "monotonic convergence (R = 0.423): p = 2.48, ..."
};

// Errors (kInvalidArgument): a non-finite solution, or r not finite and > 1.
// Differences within 1e-14 of the largest |S| count as zero (round-off of
// decimal inputs must not decide the convergence type).
Result<GridConvergence> grid_convergence(const RefinementTriple& solutions);

// U = ½ Fs (φmax − φmin) over any number of solutions (thesis Eq. 56;
// Larsson & Stern). An empty set gives 0.
inline constexpr double kRangeSafetyFactor = 3.0;
double range_uncertainty(const std::vector<double>& solutions, double safety_factor = kRangeSafetyFactor);

}  // namespace seaprop
