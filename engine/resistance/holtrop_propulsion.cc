#include "engine/resistance/holtrop_propulsion.h"

#include <cmath>
#include <string>

#include "engine/resistance/checks.h"
#include "engine/resistance/holtrop_hull.h"

namespace seaprop {
namespace {

using holtrop_internal::HoltropHull;
using resistance_checks::format_value;

// c8, c9, c11, c19 of Holtrop (1984), wake fraction regression.
void wake_coefficients(const HoltropHull& h, double d, HoltropPropulsionFactors* f) {
  const double b_ta = h.B / h.TA;
  f->c8 = b_ta < 5 ? h.B * h.S / (h.L * d * h.TA) : h.S * (7 * b_ta - 25) / (h.L * d * (b_ta - 3));
  f->c9 = f->c8 < 28 ? f->c8 : 32 - 16 / (f->c8 - 24);
  const double ta_d = h.TA / d;
  f->c11 = ta_d < 2 ? ta_d : 0.0833333 * ta_d * ta_d * ta_d + 1.33333;
  f->c19 = h.CP < 0.7 ? 0.12997 / (0.95 - h.CB) - 0.11056 / (0.95 - h.CP)
                      : 0.18567 / (1.3571 - h.CM) - 0.71276 + 0.38648 * h.CP;
  f->c20 = 1 + 0.015 * h.Cstern;
}

}  // namespace

Result<HoltropPropulsionFactors> holtrop_single_screw_factors(const HoltropParticulars& p, const FluidProperties& fluid,
                                                              double speed_mps, const HoltropOptions& options) {
  if (!p.propeller_diameter_m) {
    return Status::invalid_argument("Holtrop propulsion factors: propeller_diameter_m is empty; it is required");
  }
  ASSIGN_OR_RETURN(auto b, holtrop_mennen_resistance(p, fluid, speed_mps, options));
  ASSIGN_OR_RETURN(auto hull, holtrop_internal::resolve_hull(p, options));
  const HoltropHull& h = hull;
  const double d = *p.propeller_diameter_m;

  HoltropPropulsionFactors f;
  f.cv = b.form_factor_1k * b.cf + b.ca;
  f.cp1 = 1.45 * h.CP - 0.315 - 0.0225 * h.lcb;
  if (f.cp1 >= 1) {
    return Status::invalid_argument(
        "Holtrop propulsion factors: CP1 = 1.45 CP - 0.315 - 0.0225 lcb = " + format_value(f.cp1) + " must be < 1");
  }
  if (1 - h.CP + 0.0225 * h.lcb <= 0) {
    return Status::invalid_argument("Holtrop propulsion factors: 1 - CP + 0.0225 lcb = " +
                                    format_value(1 - h.CP + 0.0225 * h.lcb) + " must be > 0 (t)");
  }
  wake_coefficients(h, d, &f);
  // Holtrop (1984), single screw, conventional stern
  f.wake_fraction = f.c9 * f.c20 * f.cv * (h.L / h.TA) * (0.050776 + 0.93405 * f.c11 * f.cv / (1 - f.cp1)) +
                    0.27915 * f.c20 * std::sqrt(h.B / (h.L * (1 - f.cp1))) + f.c19 * f.c20;
  f.thrust_deduction = 0.25014 * std::pow(h.B / h.L, 0.28956) * std::pow(std::sqrt(h.B * h.T) / d, 0.2624) /
                           std::pow(1 - h.CP + 0.0225 * h.lcb, 0.01762) +
                       0.0015 * h.Cstern;
  if (p.expanded_area_ratio) {
    // Holtrop & Mennen (1982)
    f.relative_rotative_efficiency = 0.9922 - 0.05908 * *p.expanded_area_ratio + 0.07424 * (h.CP - 0.0225 * h.lcb);
  }
  return f;
}

}  // namespace seaprop
