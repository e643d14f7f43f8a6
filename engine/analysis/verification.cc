#include "engine/analysis/verification.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace seaprop {
namespace {

Status check_triple(const RefinementTriple& s) {
  char buf[200];
  const double values[] = {s.fine, s.medium, s.coarse};
  const char* names[] = {"fine", "medium", "coarse"};
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(values[i])) {
      std::snprintf(buf, sizeof buf, "grid convergence: %s solution = %.6g; must be finite", names[i], values[i]);
      return Status::invalid_argument(buf);
    }
  }
  if (!(std::isfinite(s.refinement_ratio) && s.refinement_ratio > 1.0)) {
    std::snprintf(buf, sizeof buf, "grid convergence: refinement_ratio = %.6g; must be finite and > 1",
                  s.refinement_ratio);
    return Status::invalid_argument(buf);
  }
  return Status::ok();
}

ConvergenceType classify(double e21, double e32) {
  if (e21 == 0.0 && e32 == 0.0) return ConvergenceType::kAllIdentical;
  if (e21 == 0.0) return ConvergenceType::kFinePairIdentical;
  // R = ±inf, signed like ε21 (see grid_convergence).
  if (e32 == 0.0) return e21 > 0.0 ? ConvergenceType::kMonotonicDivergence : ConvergenceType::kOscillatoryDivergence;
  const double r = e21 / e32;
  if (r >= 1.0) return ConvergenceType::kMonotonicDivergence;
  if (r <= -1.0) return ConvergenceType::kOscillatoryDivergence;
  return r > 0.0 ? ConvergenceType::kMonotonic : ConvergenceType::kOscillatory;
}

// Eq. 51, Eq. 54, Richardson and Stern's UG; only called for 0 < |R| < 1.
RichardsonEstimate richardson(const RefinementTriple& s, double e21, double e32) {
  RichardsonEstimate est;
  const double r = s.refinement_ratio;
  est.observed_order = std::log(std::abs(e32 / e21)) / std::log(r);  // Eq. 51
  est.r_to_p = std::pow(r, est.observed_order);
  const double denominator = est.r_to_p - 1.0;
  est.richardson_error = e21 / denominator;
  est.extrapolated = s.fine - est.richardson_error;
  // Roache's standard form: each pair normalised by its finer solution.
  est.gci21 = 1.25 * std::abs(e21 / s.fine) / denominator;
  est.gci32 = 1.25 * std::abs(e32 / s.medium) / denominator;
  est.asymptotic_ratio = est.gci32 / (est.r_to_p * est.gci21);  // Eq. 54
  constexpr double kTheoreticalOrder = 2.0;
  est.correction_factor = denominator / (std::pow(r, kTheoreticalOrder) - 1.0);
  const double deviation = std::abs(1.0 - est.correction_factor);
  const double factor = deviation < 0.125 ? 9.6 * deviation * deviation + 1.1 : 2.0 * deviation + 1.0;
  est.grid_uncertainty = factor * std::abs(est.richardson_error);
  return est;
}

std::string describe(const GridConvergence& g) {
  char buf[400];
  const char* name = convergence_type_name(g.type);
  if (g.richardson) {
    const RichardsonEstimate& e = *g.richardson;
    std::snprintf(buf, sizeof buf,
                  "%s (R = %.4g): p = %.4g, delta_RE = %.4g, GCI21 = %.4g %%, GCI32 = %.4g %%, "
                  "GCI32/(r^p GCI21) = %.4f, CG = %.4g, UG = %.4g, range U = %.4g",
                  name, g.convergence_ratio, e.observed_order, e.richardson_error, 100 * e.gci21, 100 * e.gci32,
                  e.asymptotic_ratio, e.correction_factor, e.grid_uncertainty, g.range_uncertainty);
  } else {
    std::snprintf(buf, sizeof buf, "%s (R = %.4g): no observed order; range U = %.4g", name, g.convergence_ratio,
                  g.range_uncertainty);
  }
  return buf;
}

}  // namespace

const char* convergence_type_name(ConvergenceType type) {
  switch (type) {
    case ConvergenceType::kMonotonic:
      return "monotonic convergence";
    case ConvergenceType::kOscillatory:
      return "oscillatory convergence";
    case ConvergenceType::kMonotonicDivergence:
      return "monotonic divergence";
    case ConvergenceType::kOscillatoryDivergence:
      return "oscillatory divergence";
    case ConvergenceType::kFinePairIdentical:
      return "fine and medium identical";
    case ConvergenceType::kAllIdentical:
      return "all solutions identical";
  }
  return "unknown";
}

bool is_divergent(ConvergenceType type) {
  return type == ConvergenceType::kMonotonicDivergence || type == ConvergenceType::kOscillatoryDivergence;
}

double range_uncertainty(const std::vector<double>& solutions, double safety_factor) {
  if (solutions.empty()) return 0.0;
  const auto [lo, hi] = std::minmax_element(solutions.begin(), solutions.end());
  return 0.5 * safety_factor * (*hi - *lo);  // Eq. 56
}

Result<GridConvergence> grid_convergence(const RefinementTriple& s) {
  RETURN_IF_ERROR(check_triple(s));
  GridConvergence g;
  g.solutions = s;
  const double scale = std::max({std::abs(s.fine), std::abs(s.medium), std::abs(s.coarse)});
  const double zero = 1e-14 * scale;
  g.epsilon21 = std::abs(s.medium - s.fine) <= zero ? 0.0 : s.medium - s.fine;
  g.epsilon32 = std::abs(s.coarse - s.medium) <= zero ? 0.0 : s.coarse - s.medium;
  g.type = classify(g.epsilon21, g.epsilon32);
  if (g.epsilon32 != 0.0) {
    g.convergence_ratio = g.epsilon21 / g.epsilon32;
  } else if (g.epsilon21 != 0.0) {
    g.convergence_ratio = std::copysign(std::numeric_limits<double>::infinity(), g.epsilon21);
  }
  if (g.type == ConvergenceType::kMonotonic || g.type == ConvergenceType::kOscillatory) {
    g.richardson = richardson(s, g.epsilon21, g.epsilon32);
  }
  g.range_uncertainty = range_uncertainty({s.fine, s.medium, s.coarse});
  g.description = describe(g);
  return g;
}

}  // namespace seaprop
