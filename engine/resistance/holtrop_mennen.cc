#include "engine/resistance/holtrop_mennen.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/resistance/checks.h"
#include "engine/resistance/holtrop_hull.h"
#include "engine/resistance/ittc.h"

namespace seaprop {

using namespace resistance_checks;  // NOLINT: the require_* helpers
using holtrop_internal::HoltropHull;

namespace {

const char* const kCtx = "Holtrop-Mennen";

Status invalid(const std::string& what) { return Status::invalid_argument(std::string(kCtx) + ": " + what); }

Status validate_dimensions(const HoltropParticulars& p) {
  SEAPROP_RETURN_IF_ERROR(require_positive(kCtx, "length_waterline_m", p.length_waterline_m));
  SEAPROP_RETURN_IF_ERROR(require_positive(kCtx, "length_pp_m", p.length_pp_m));
  SEAPROP_RETURN_IF_ERROR(require_positive(kCtx, "breadth_m", p.breadth_m));
  SEAPROP_RETURN_IF_ERROR(require_positive(kCtx, "draught_aft_m", p.draught_aft_m));
  SEAPROP_RETURN_IF_ERROR(require_positive(kCtx, "draught_fore_m", p.draught_fore_m));
  SEAPROP_RETURN_IF_ERROR(require_positive(kCtx, "displacement_volume_m3", p.displacement_volume_m3));
  if (p.length_waterline_m <= 2.0 * p.breadth_m) {
    return invalid("length_waterline_m / breadth_m = " + format_value(p.length_waterline_m / p.breadth_m) +
                   " must be > 2 (the regression's c17 needs L/B − 2 > 0)");
  }
  SEAPROP_RETURN_IF_ERROR(require_in_range(kCtx, "lcb_percent_l", p.lcb_percent_l, -10.0, 10.0));
  SEAPROP_RETURN_IF_ERROR(require_in_range(kCtx, "midship_coefficient", p.midship_coefficient, 0.3, 1.0));
  SEAPROP_RETURN_IF_ERROR(require_in_range(kCtx, "waterplane_coefficient", p.waterplane_coefficient, 0.3, 1.0));
  SEAPROP_RETURN_IF_ERROR(require_non_negative(kCtx, "bulb_area_m2", p.bulb_area_m2));
  SEAPROP_RETURN_IF_ERROR(require_non_negative(kCtx, "bulb_centre_height_m", p.bulb_centre_height_m));
  SEAPROP_RETURN_IF_ERROR(require_non_negative(kCtx, "transom_area_m2", p.transom_area_m2));
  SEAPROP_RETURN_IF_ERROR(require_non_negative(kCtx, "appendage_area_m2", p.appendage_area_m2));
  SEAPROP_RETURN_IF_ERROR(require_in_range(kCtx, "appendage_form_factor", p.appendage_form_factor, 1.0, 5.0));
  SEAPROP_RETURN_IF_ERROR(require_in_range(kCtx, "stern_coefficient", p.stern_coefficient, -25.0, 10.0));
  if (p.wetted_surface_m2) SEAPROP_RETURN_IF_ERROR(require_positive(kCtx, "wetted_surface_m2", *p.wetted_surface_m2));
  if (p.propeller_diameter_m) {
    SEAPROP_RETURN_IF_ERROR(require_positive(kCtx, "propeller_diameter_m", *p.propeller_diameter_m));
  }
  if (p.expanded_area_ratio) {
    SEAPROP_RETURN_IF_ERROR(require_in_range(kCtx, "expanded_area_ratio", *p.expanded_area_ratio, 0.1, 1.5));
  }
  return Status::ok();
}

// CP and CB from whichever is given (CB = CP·CM).
Status resolve_fullness(const HoltropParticulars& p, double* cp, double* cb) {
  if (!p.prismatic_coefficient && !p.block_coefficient) {
    return invalid("prismatic_coefficient and block_coefficient are both empty; give one of them");
  }
  *cp = p.prismatic_coefficient ? *p.prismatic_coefficient : *p.block_coefficient / p.midship_coefficient;
  *cb = p.block_coefficient ? *p.block_coefficient : *p.prismatic_coefficient * p.midship_coefficient;
  if (p.prismatic_coefficient && p.block_coefficient && std::abs(*cb - *cp * p.midship_coefficient) > 0.005 * *cb) {
    return invalid("block_coefficient = " + format_value(*cb) + " disagrees with prismatic_coefficient x " +
                   "midship_coefficient = " + format_value(*cp * p.midship_coefficient) + " (must agree within 0.5 %)");
  }
  SEAPROP_RETURN_IF_ERROR(require_in_range(kCtx, "block_coefficient", *cb, 0.3, 0.95));
  return require_in_range(kCtx, "prismatic_coefficient", *cp, 0.3, 0.99);
}

// Conditions under which the regressions stay finite and meaningful.
Status validate_shape(const HoltropHull& h, const HoltropOptions& o) {
  if (1.0 - h.CP - 0.0225 * h.lcb <= 0) {
    return invalid("1 - CP - 0.0225 lcb = " + format_value(1.0 - h.CP - 0.0225 * h.lcb) + " must be > 0 (iE)");
  }
  if (o.form_factor == HoltropFormFactor::k1982 && (h.CP >= 0.95 || 1.0 - h.CP + 0.0225 * h.lcb <= 0)) {
    return invalid("the 1982 form factor needs CP < 0.95 and 1 - CP + 0.0225 lcb > 0; CP = " + format_value(h.CP) +
                   ", lcb = " + format_value(h.lcb));
  }
  if (h.LR <= 0) return invalid("the length of run LR = " + format_value(h.LR) + " m must be > 0");
  if (h.ABT > 0 && h.TF - h.hB - 0.25 * std::sqrt(h.ABT) <= 0) {
    return invalid("draught_fore_m - bulb_centre_height_m - 0.25 sqrt(bulb_area_m2) = " +
                   format_value(h.TF - h.hB - 0.25 * std::sqrt(h.ABT)) + " m must be > 0 (bulb submerged)");
  }
  if (h.AT >= h.B * h.T * h.CM) {
    return invalid("transom_area_m2 = " + format_value(h.AT) + " must be < B T CM = " + format_value(h.B * h.T * h.CM));
  }
  return Status::ok();
}

}  // namespace

Status validate_holtrop_particulars(const HoltropParticulars& p, const HoltropOptions& options) {
  return holtrop_internal::resolve_hull(p, options).status();
}

Result<double> holtrop_wetted_surface_m2(const HoltropParticulars& p) {
  SEAPROP_RETURN_IF_ERROR(validate_dimensions(p));
  double cp = 0, cb = 0;
  SEAPROP_RETURN_IF_ERROR(resolve_fullness(p, &cp, &cb));
  const double L = p.length_waterline_m, B = p.breadth_m, T = 0.5 * (p.draught_aft_m + p.draught_fore_m);
  const double CM = p.midship_coefficient;
  // Holtrop & Mennen (1982), wetted surface regression
  return L * (2 * T + B) * std::sqrt(CM) *
             (0.453 + 0.4425 * cb - 0.2862 * CM - 0.003467 * B / T + 0.3696 * p.waterplane_coefficient) +
         2.38 * p.bulb_area_m2 / cb;
}

namespace holtrop_internal {

Result<HoltropHull> resolve_hull(const HoltropParticulars& p, const HoltropOptions& options) {
  SEAPROP_RETURN_IF_ERROR(validate_dimensions(p));
  HoltropHull h{};
  SEAPROP_RETURN_IF_ERROR(resolve_fullness(p, &h.CP, &h.CB));
  h.L = p.length_waterline_m;
  h.B = p.breadth_m;
  h.TA = p.draught_aft_m;
  h.TF = p.draught_fore_m;
  h.T = 0.5 * (h.TA + h.TF);
  h.volume = p.displacement_volume_m3;
  h.lcb = p.lcb_percent_l;
  h.CM = p.midship_coefficient;
  h.CWP = p.waterplane_coefficient;
  h.ABT = p.bulb_area_m2;
  h.hB = p.bulb_centre_height_m;
  h.AT = p.transom_area_m2;
  h.SAPP = p.appendage_area_m2;
  h.k2_eq = p.appendage_form_factor;
  h.Cstern = p.stern_coefficient;
  ASSIGN_OR_RETURN(auto s, p.wetted_surface_m2 ? Result<double>(*p.wetted_surface_m2) : holtrop_wetted_surface_m2(p));
  h.S = s;
  h.LR = h.L * (1 - h.CP + 0.06 * h.CP * h.lcb / (4 * h.CP - 1));  // Holtrop 1982, length of run
  SEAPROP_RETURN_IF_ERROR(validate_shape(h, options));
  return h;
}

}  // namespace holtrop_internal

namespace {

// 1+k1, Holtrop (1984).
double form_factor_1984(const HoltropHull& h) {
  const double c14 = 1 + 0.011 * h.Cstern;
  return 0.93 + 0.487118 * c14 * std::pow(h.B / h.L, 1.06806) * std::pow(h.T / h.L, 0.46106) *
                    std::pow(h.L / h.LR, 0.121563) * std::pow(h.L * h.L * h.L / h.volume, 0.36486) *
                    std::pow(1 - h.CP, -0.604247);
}

// 1+k1, Holtrop & Mennen (1982).
double form_factor_1982(const HoltropHull& h) {
  const double c13 = 1 + 0.003 * h.Cstern;
  const double tl = h.T / h.L;
  const double c12 = tl > 0.05   ? std::pow(tl, 0.2228446)
                     : tl > 0.02 ? 48.20 * std::pow(tl - 0.02, 2.078) + 0.479948
                                 : 0.479948;
  return c13 * (0.93 + c12 * std::pow(h.B / h.LR, 0.92497) * std::pow(0.95 - h.CP, -0.521448) *
                           std::pow(1 - h.CP + 0.0225 * h.lcb, 0.6906));
}

// c2 (bulb effect on wave resistance), Holtrop & Mennen (1982).
double bulb_wave_factor_c2(const HoltropHull& h) {
  if (h.ABT <= 0) return 1.0;
  const double c3 = 0.56 * std::pow(h.ABT, 1.5) / (h.B * h.T * (0.31 * std::sqrt(h.ABT) + h.TF - h.hB));
  return std::exp(-1.89 * std::sqrt(c3));
}

// The factor multiplying exp{...} in RW, the exponent's m-terms and λ
// (Holtrop & Mennen 1982; Holtrop 1984).
struct WaveTerms {
  double c1, c17, c2, c5, m1, m3, c15, lambda;
};

WaveTerms wave_terms(const HoltropHull& h) {
  WaveTerms w{};
  const double bl = h.B / h.L, lb = h.L / h.B;
  const double c7 = bl < 0.11 ? 0.229577 * std::pow(bl, 0.33333) : bl < 0.25 ? bl : 0.5 - 0.0625 * lb;
  const double iE = 1 + 89 * std::exp(-std::pow(lb, 0.80856) * std::pow(1 - h.CWP, 0.30484) *
                                      std::pow(1 - h.CP - 0.0225 * h.lcb, 0.6367) * std::pow(h.LR / h.B, 0.34574) *
                                      std::pow(100 * h.volume / (h.L * h.L * h.L), 0.16302));
  w.c1 = 2223105 * std::pow(c7, 3.78613) * std::pow(h.T / h.B, 1.07961) * std::pow(90 - iE, -1.37565);
  w.c2 = bulb_wave_factor_c2(h);
  w.c5 = 1 - 0.8 * h.AT / (h.B * h.T * h.CM);
  const double cp = h.CP;
  const double c16 = cp < 0.8 ? 8.07981 * cp - 13.8673 * cp * cp + 6.984388 * cp * cp * cp : 1.73014 - 0.7067 * cp;
  w.m1 = 0.0140407 * h.L / h.T - 1.75254 * std::cbrt(h.volume) / h.L - 4.79323 * bl - c16;
  const double l3v = h.L * h.L * h.L / h.volume;
  w.c15 = l3v < 512 ? -1.69385 : l3v < 1726.91 ? -1.69385 + (h.L / std::cbrt(h.volume) - 8) / 2.36 : 0.0;
  w.lambda = lb < 12 ? 1.446 * cp - 0.03 * lb : 1.446 * cp - 0.36;
  // Holtrop (1984), Fn ≥ 0.55
  w.c17 =
      6919.3 * std::pow(h.CM, -1.3346) * std::pow(h.volume / (h.L * h.L * h.L), 2.00977) * std::pow(lb - 2, 1.40692);
  w.m3 = -7.2035 * std::pow(bl, 0.326869) * std::pow(h.T / h.B, 0.605375);
  return w;
}

// RW at Fn ≤ 0.40 (low = true, c1/m1, m4 or m2) or Fn ≥ 0.55 (c17/m3, m4).
double wave_branch(const HoltropHull& h, const WaveTerms& w, double fn, double rho_g, bool low, HoltropWaveTerm term) {
  const double m4 = 0.4 * w.c15 * std::exp(-0.034 * std::pow(fn, -3.29));  // Holtrop 1984
  const double m2 = w.c15 * h.CP * h.CP * std::exp(-0.1 / (fn * fn));      // Holtrop & Mennen 1982
  const double m_cos = (low && term == HoltropWaveTerm::kM2_1982) ? m2 : m4;
  const double c = low ? w.c1 : w.c17;
  const double m = low ? w.m1 : w.m3;
  return c * w.c2 * w.c5 * h.volume * rho_g * std::exp(m * std::pow(fn, -0.9) + m_cos * std::cos(w.lambda / (fn * fn)));
}

double wave_resistance_n(const HoltropHull& h, double fn, double rho_g, HoltropWaveTerm term) {
  const WaveTerms w = wave_terms(h);
  if (fn <= 0.40) return wave_branch(h, w, fn, rho_g, true, term);
  if (fn >= 0.55) return wave_branch(h, w, fn, rho_g, false, term);
  // Holtrop (1984): linear interpolation between Fn 0.40 and 0.55
  const double a = wave_branch(h, w, 0.40, rho_g, true, term);
  const double b = wave_branch(h, w, 0.55, rho_g, false, term);
  return a + (10 * fn - 4) * (b - a) / 1.5;
}

// RB, Holtrop & Mennen (1982). PB⁻² is formed directly so TF = 1.5hB is finite.
double bulb_resistance_n(const HoltropHull& h, double v, double rho, double g) {
  if (h.ABT <= 0) return 0.0;
  const double inv_pb = (h.TF - 1.5 * h.hB) / (0.56 * std::sqrt(h.ABT));
  const double fni = v / std::sqrt(g * (h.TF - h.hB - 0.25 * std::sqrt(h.ABT)) + 0.15 * v * v);
  return 0.11 * std::exp(-3 * inv_pb * inv_pb) * fni * fni * fni * std::pow(h.ABT, 1.5) * rho * g / (1 + fni * fni);
}

// RTR, Holtrop & Mennen (1982).
double transom_resistance_n(const HoltropHull& h, double v, double rho, double g) {
  if (h.AT <= 0) return 0.0;
  const double fnt = v / std::sqrt(2 * g * h.AT / (h.B + h.B * h.CWP));
  const double c6 = fnt < 5 ? 0.2 * (1 - 0.2 * fnt) : 0.0;
  return 0.5 * rho * v * v * h.AT * c6;
}

// CA, Holtrop & Mennen (1982) / Holtrop (1984).
double correlation_allowance(const HoltropHull& h) {
  const double c4 = std::min(h.TF / h.L, 0.04);
  return 0.006 * std::pow(h.L + 100, -0.16) - 0.00205 +
         0.003 * std::sqrt(h.L / 7.5) * std::pow(h.CB, 4) * bulb_wave_factor_c2(h) * (0.04 - c4);
}

Status validate_fluid(const FluidProperties& f) {
  SEAPROP_RETURN_IF_ERROR(require_positive(kCtx, "water_density_kgpm3", f.water_density_kgpm3));
  SEAPROP_RETURN_IF_ERROR(require_positive(kCtx, "kinematic_viscosity_m2ps", f.kinematic_viscosity_m2ps));
  return require_positive(kCtx, "gravity_mps2", f.gravity_mps2);
}

}  // namespace

Result<HoltropBreakdown> holtrop_mennen_resistance(const HoltropParticulars& p, const FluidProperties& fluid,
                                                   double speed_mps, const HoltropOptions& options) {
  SEAPROP_RETURN_IF_ERROR(validate_fluid(fluid));
  SEAPROP_RETURN_IF_ERROR(require_positive(kCtx, "speed_mps", speed_mps));
  ASSIGN_OR_RETURN(auto hull, holtrop_internal::resolve_hull(p, options));
  const HoltropHull& h = hull;
  const double rho = fluid.water_density_kgpm3, g = fluid.gravity_mps2, v = speed_mps;
  const double q = 0.5 * rho * v * v;

  HoltropBreakdown b;
  b.speed_mps = v;
  b.froude_number = v / std::sqrt(g * h.L);
  b.reynolds_number = v * h.L / fluid.kinematic_viscosity_m2ps;
  ASSIGN_OR_RETURN(auto cf, friction_coefficient_ittc57(b.reynolds_number));
  b.cf = cf;
  b.form_factor_1k1 = options.form_factor == HoltropFormFactor::k1984 ? form_factor_1984(h) : form_factor_1982(h);
  b.form_factor_1k = b.form_factor_1k1 + (h.k2_eq - b.form_factor_1k1) * h.SAPP / (h.S + h.SAPP);
  b.wetted_surface_m2 = h.S;
  b.ca = correlation_allowance(h);
  b.rf_n = q * h.S * b.cf;
  b.rapp_n = q * h.SAPP * h.k2_eq * b.cf;
  b.rw_n = wave_resistance_n(h, b.froude_number, rho * g, options.wave_term);
  b.rb_n = bulb_resistance_n(h, v, rho, g);
  b.rtr_n = transom_resistance_n(h, v, rho, g);
  b.ra_n = q * h.S * b.ca;
  b.rt_n = b.rf_n * b.form_factor_1k1 + b.rapp_n + b.rw_n + b.rb_n + b.rtr_n + b.ra_n;
  b.effective_power_w = b.rt_n * v;
  if (!std::isfinite(b.rt_n) || b.rt_n <= 0) {
    return Status::internal(std::string(kCtx) + ": non-finite or non-positive RT = " + format_value(b.rt_n) +
                            " N at speed_mps = " + format_value(v) + " (RW = " + format_value(b.rw_n) + " N)");
  }
  return b;
}

Result<HoltropMennen> HoltropMennen::create(const HoltropParticulars& p, const FluidProperties& fluid,
                                            const HoltropOptions& options) {
  SEAPROP_RETURN_IF_ERROR(validate_fluid(fluid));
  SEAPROP_RETURN_IF_ERROR(validate_holtrop_particulars(p, options));
  return HoltropMennen(p, fluid, options);
}

Result<HoltropBreakdown> HoltropMennen::breakdown(double speed_mps) const {
  return holtrop_mennen_resistance(p_, fluid_, speed_mps, options_);
}

Result<double> HoltropMennen::towed_resistance_n(double speed_mps) const {
  ASSIGN_OR_RETURN(auto b, breakdown(speed_mps));
  return b.rt_n;
}

std::string HoltropMennen::source() const {
  const bool k82 = options_.form_factor == HoltropFormFactor::k1982;
  const bool m82 = options_.wave_term == HoltropWaveTerm::kM2_1982;
  return std::string("Holtrop & Mennen estimate (form factor ") + (k82 ? "1982" : "1984") + ", wave term " +
         (m82 ? "m2 1982" : "m4 1984") + (p_.wetted_surface_m2 ? ", S given" : ", S estimated") + ")";
}

}  // namespace seaprop
