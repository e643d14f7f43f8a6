#include "engine/resistance/ittc.h"

#include <cmath>
#include <string>

#include "engine/resistance/checks.h"

namespace seaprop {

using resistance_checks::format_value;
using resistance_checks::require_non_negative;
using resistance_checks::require_positive;

Result<double> friction_coefficient_ittc57(double reynolds) {
  if (!std::isfinite(reynolds) || reynolds <= 100.0) {
    return Status::invalid_argument("ITTC-57 friction line: reynolds = " + format_value(reynolds) +
                                    " must be finite and > 100");
  }
  const double d = std::log10(reynolds) - 2.0;
  return 0.075 / (d * d);  // ITTC 1957 model-ship correlation line
}

Result<double> roughness_allowance_ittc78(double length_m, double roughness_m) {
  SEAPROP_RETURN_IF_ERROR(require_positive("ITTC-78 roughness allowance", "length_m", length_m));
  SEAPROP_RETURN_IF_ERROR(require_non_negative("ITTC-78 roughness allowance", "roughness_m", roughness_m));
  // ITTC 7.5-02-03-01.4: ΔCF = [105 (ks/L)^(1/3) − 0.64]·10⁻³
  return (105.0 * std::cbrt(roughness_m / length_m) - 0.64) * 1e-3;
}

Result<double> air_resistance_allowance_ittc78(double transverse_area_m2, double wetted_surface_m2) {
  SEAPROP_RETURN_IF_ERROR(require_non_negative("ITTC-78 air allowance", "transverse_area_m2", transverse_area_m2));
  SEAPROP_RETURN_IF_ERROR(require_positive("ITTC-78 air allowance", "wetted_surface_m2", wetted_surface_m2));
  return 0.001 * transverse_area_m2 / wetted_surface_m2;  // ITTC-78: CAA = 0.001 AT/S
}

Status validate_scale(const ScaleConditions& s, const char* name) {
  // The common case without building the message context: a scaled
  // resistance table validates its scales at every time step.
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (std::isfinite(s.scale_ratio) && s.scale_ratio >= 1.0 && positive(s.length_m) && positive(s.wetted_surface_m2) &&
      positive(s.density_kgpm3) && positive(s.kinematic_viscosity_m2ps))
    return Status::ok();
  const std::string ctx = std::string("ITTC-78 scaling, ") + name;
  if (!std::isfinite(s.scale_ratio) || s.scale_ratio < 1.0) {
    return Status::invalid_argument(ctx + ": scale_ratio = " + format_value(s.scale_ratio) +
                                    " must be >= 1 (1 = full scale)");
  }
  SEAPROP_RETURN_IF_ERROR(require_positive(ctx, "length_m", s.length_m));
  SEAPROP_RETURN_IF_ERROR(require_positive(ctx, "wetted_surface_m2", s.wetted_surface_m2));
  SEAPROP_RETURN_IF_ERROR(require_positive(ctx, "density_kgpm3", s.density_kgpm3));
  return require_positive(ctx, "kinematic_viscosity_m2ps", s.kinematic_viscosity_m2ps);
}

Status validate_scale_pair(const ScaleConditions& from, const ScaleConditions& to) {
  SEAPROP_RETURN_IF_ERROR(validate_scale(from, "from"));
  SEAPROP_RETURN_IF_ERROR(validate_scale(to, "to"));
  const double ship_from = from.length_m * from.scale_ratio;
  const double ship_to = to.length_m * to.scale_ratio;
  if (std::abs(ship_from - ship_to) > 0.01 * ship_to) {
    return Status::invalid_argument(
        "ITTC-78 scaling: the two scales describe different ships: length_m x scale_ratio = " +
        format_value(ship_from) + " m (from) vs " + format_value(ship_to) + " m (to); they must agree within 1 %");
  }
  return Status::ok();
}

double froude_scaled_speed_mps(double speed_from_mps, const ScaleConditions& from, const ScaleConditions& to) {
  return speed_from_mps * std::sqrt(to.length_m / from.length_m);  // equal Fn
}

namespace {

// ΔCF + CAA of a full-scale side, zero at model scale (smooth model, no
// superstructure). Sets the two parts in *out.
Status full_scale_allowances(const ScaleConditions& s, const Ittc78Options& o, double* delta_cf, double* caa) {
  *delta_cf = 0.0;
  *caa = 0.0;
  if (!s.is_full_scale()) return Status::ok();
  ASSIGN_OR_RETURN(auto dcf, roughness_allowance_ittc78(s.length_m, o.roughness_m));
  ASSIGN_OR_RETURN(auto a, air_resistance_allowance_ittc78(o.transverse_area_m2, s.wetted_surface_m2));
  *delta_cf = dcf;
  *caa = a;
  return Status::ok();
}

Result<double> friction_at(double speed_mps, const ScaleConditions& s) {
  return friction_coefficient_ittc57(speed_mps * s.length_m / s.kinematic_viscosity_m2ps);
}

}  // namespace

Result<ScaledResistance> scale_resistance_ittc78(double speed_from_mps, double resistance_from_n,
                                                 const ScaleConditions& from, const ScaleConditions& to,
                                                 const Ittc78Options& options) {
  SEAPROP_RETURN_IF_ERROR(validate_scale_pair(from, to));
  SEAPROP_RETURN_IF_ERROR(require_positive("ITTC-78 scaling", "speed_from_mps", speed_from_mps));
  SEAPROP_RETURN_IF_ERROR(require_positive("ITTC-78 scaling", "resistance_from_n", resistance_from_n));
  if (!std::isfinite(options.form_factor_k) || options.form_factor_k < 0.0) {
    return Status::invalid_argument("ITTC-78 scaling: form_factor_k = " + format_value(options.form_factor_k) +
                                    " must be finite and >= 0");
  }
  ScaledResistance r;
  r.speed_mps = froude_scaled_speed_mps(speed_from_mps, from, to);
  ASSIGN_OR_RETURN(auto cf_from, friction_at(speed_from_mps, from));
  ASSIGN_OR_RETURN(auto cf_to, friction_at(r.speed_mps, to));
  double dcf_from = 0, caa_from = 0, dcf_to = 0, caa_to = 0;
  SEAPROP_RETURN_IF_ERROR(full_scale_allowances(from, options, &dcf_from, &caa_from));
  SEAPROP_RETURN_IF_ERROR(full_scale_allowances(to, options, &dcf_to, &caa_to));

  const double one_k = 1.0 + options.form_factor_k;
  r.cf_from = cf_from;
  r.cf_to = cf_to;
  r.ct_from = resistance_from_n / (0.5 * from.density_kgpm3 * speed_from_mps * speed_from_mps * from.wetted_surface_m2);
  r.cr = r.ct_from - one_k * r.cf_from - dcf_from - caa_from;  // ITTC-78: CR = CTM − (1+k)CFM
  r.ct_to = one_k * r.cf_to + r.cr + dcf_to + caa_to;          // CTS = (1+k)CFS + CR + ΔCF + CAA
  r.delta_cf = from.is_full_scale() ? dcf_from : dcf_to;
  r.caa = from.is_full_scale() ? caa_from : caa_to;
  r.resistance_n = 0.5 * to.density_kgpm3 * r.speed_mps * r.speed_mps * to.wetted_surface_m2 * r.ct_to;
  return r;
}

Result<double> scale_wake_ittc78(double wake_from, double thrust_deduction, double form_factor_k, double cf_from,
                                 double cf_to, double delta_cf) {
  const std::string ctx = "ITTC-78 wake scaling";
  SEAPROP_RETURN_IF_ERROR(resistance_checks::require_in_range(ctx, "wake_from", wake_from, 0.0, 1.0));
  SEAPROP_RETURN_IF_ERROR(resistance_checks::require_in_range(ctx, "thrust_deduction", thrust_deduction, 0.0, 1.0));
  SEAPROP_RETURN_IF_ERROR(require_non_negative(ctx, "form_factor_k", form_factor_k));
  SEAPROP_RETURN_IF_ERROR(require_positive(ctx, "cf_from", cf_from));
  SEAPROP_RETURN_IF_ERROR(require_positive(ctx, "cf_to", cf_to));
  if (!std::isfinite(delta_cf)) {
    return Status::invalid_argument(ctx + ": delta_cf = " + format_value(delta_cf) + " must be finite");
  }
  const double one_k = 1.0 + form_factor_k;
  // ITTC 7.5-02-03-01.4: wTS = (t + 0.04) + (wTM − t − 0.04)[(1+k)CFS + ΔCF]/[(1+k)CFM]
  return (thrust_deduction + 0.04) +
         (wake_from - thrust_deduction - 0.04) * (one_k * cf_to + delta_cf) / (one_k * cf_from);
}

Result<double> scale_wake_ittc78(double wake_from, double thrust_deduction, double speed_from_mps,
                                 const ScaleConditions& from, const ScaleConditions& to, const Ittc78Options& options) {
  SEAPROP_RETURN_IF_ERROR(validate_scale_pair(from, to));
  SEAPROP_RETURN_IF_ERROR(require_positive("ITTC-78 wake scaling", "speed_from_mps", speed_from_mps));
  if (from.is_full_scale()) {
    return Status::invalid_argument(
        "ITTC-78 wake scaling: from.scale_ratio = 1 (full scale); the formula maps a model wake to another scale");
  }
  ASSIGN_OR_RETURN(auto cf_from, friction_at(speed_from_mps, from));
  ASSIGN_OR_RETURN(auto cf_to, friction_at(froude_scaled_speed_mps(speed_from_mps, from, to), to));
  double dcf_to = 0, caa_to = 0;
  SEAPROP_RETURN_IF_ERROR(full_scale_allowances(to, options, &dcf_to, &caa_to));
  return scale_wake_ittc78(wake_from, thrust_deduction, options.form_factor_k, cf_from, cf_to, dcf_to);
}

}  // namespace seaprop
