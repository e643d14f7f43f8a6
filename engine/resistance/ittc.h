// ITTC-57 friction line and the ITTC-78 extrapolation between scales.
//
// Friction line (ITTC 1957):        CF = 0.075 / (log10 Re − 2)²
// Roughness allowance (ITTC-78, 7.5-02-03-01.4 §2.4):
//                                   ΔCF = [105 (ks/L)^(1/3) − 0.64]·10⁻³
// Air resistance allowance:         CAA = 0.001 AT/S
// Scaling (form-factor method, k the same at every scale):
//   CR       = CT_from − (1+k) CF_from [− ΔCF − CAA if "from" is full scale]
//   CT_to    = (1+k) CF_to + CR        [+ ΔCF + CAA if "to" is full scale]
// with the speeds Froude-scaled (V_to = V_from √(L_to/L_from)) and each
// scale's Reynolds number from its own speed, length and viscosity. The
// residuary coefficient CR (mostly wave resistance) is a function of Fn only.
//
// Wake scaling (ITTC-78):
//   wT_to = (t + 0.04) + (wT_from − t − 0.04)·[(1+k)CF_to + ΔCF]/[(1+k)CF_from]
// where 0.04 accounts for the rudder. Between two model scales ΔCF = 0: the
// roughness allowance is a full-scale correction, and model hulls are smooth.
//
// Usage:
//   ScaleConditions dtc_sva{59.407, 5.976, 6.243, 998.8, 1.090e-6};
//   ScaleConditions ship{1.0, 355.0, 22032.0, 1025.0, 1.1892e-6};
//   auto r = scale_resistance_ittc78(1.335, 20.34, dtc_sva, ship, {0.094});
#pragma once

#include "engine/common/status.h"

namespace seaprop {

// Default equivalent sand roughness of a new painted hull, ITTC-78.
inline constexpr double kIttcHullRoughness_m = 150e-6;

// CF = 0.075/(log10 Re − 2)². Re must be finite and > 100 (where the line is
// defined); the line itself is meant for Re ≳ 1e5.
Result<double> friction_coefficient_ittc57(double reynolds);

// ΔCF = [105 (ks/L)^(1/3) − 0.64]·10⁻³ (ITTC-78). length_m > 0 (LWL),
// roughness_m ≥ 0.
Result<double> roughness_allowance_ittc78(double length_m, double roughness_m = kIttcHullRoughness_m);

// CAA = 0.001·AT/S (ITTC-78), AT the transverse projected area above the
// waterline. Leave it out (AT = 0) when the air resistance is modelled
// separately (air_resistance.h), or it is counted twice.
Result<double> air_resistance_allowance_ittc78(double transverse_area_m2, double wetted_surface_m2);

// One scale of a hull: the model (scale_ratio > 1) or the ship (exactly 1).
struct ScaleConditions {
  double scale_ratio = 1.0;  // λ = L_ship / L_this
  double length_m = 0.0;     // Lpp (or LWL) at this scale: Froude and Re length
  double wetted_surface_m2 = 0.0;
  double density_kgpm3 = 1025.0;
  double kinematic_viscosity_m2ps = 1.1892e-6;

  bool is_full_scale() const { return scale_ratio == 1.0; }
};

// Checks every field (positive, finite) and, for a pair, that the two
// lengths agree with the two scale ratios within 1 % (L_a λ_a ≈ L_b λ_b).
Status validate_scale(const ScaleConditions& s, const char* name);
Status validate_scale_pair(const ScaleConditions& from, const ScaleConditions& to);

struct Ittc78Options {
  double form_factor_k = 0.0;                 // k in 1+k, the same at both scales
  double roughness_m = kIttcHullRoughness_m;  // for ΔCF at full scale
  double transverse_area_m2 = 0.0;            // AT for CAA at full scale (0: none)
};

// What one conversion produced; every coefficient is on its own scale's S.
struct ScaledResistance {
  double speed_mps = 0.0;     // at the "to" scale (Froude-scaled)
  double resistance_n = 0.0;  // at the "to" scale
  double ct_from = 0.0, ct_to = 0.0;
  double cf_from = 0.0, cf_to = 0.0;
  double cr = 0.0;        // residuary, the same at both scales
  double delta_cf = 0.0;  // ΔCF applied at the full-scale side (0 if none)
  double caa = 0.0;       // CAA applied at the full-scale side (0 if none)
};

// Converts a total resistance resistance_from_n at speed_from_mps, measured
// at scale `from`, to scale `to` by ITTC-78 (see the header comment). Same
// scale in and out returns the input unchanged (up to rounding).
Result<ScaledResistance> scale_resistance_ittc78(double speed_from_mps, double resistance_from_n,
                                                 const ScaleConditions& from, const ScaleConditions& to,
                                                 const Ittc78Options& options);

// Froude-scaled speed: V_to = V_from √(L_to/L_from). Inputs assumed valid.
double froude_scaled_speed_mps(double speed_from_mps, const ScaleConditions& from, const ScaleConditions& to);

// ITTC-78 wake scaling with given coefficients (see the header comment).
// wake_from is the Taylor wake at the "from" scale, thrust_deduction t; pass
// delta_cf = 0 between two model scales.
Result<double> scale_wake_ittc78(double wake_from, double thrust_deduction, double form_factor_k, double cf_from,
                                 double cf_to, double delta_cf);

// The same, computing CF at each scale from the Froude-scaled speed and
// ΔCF only when `to` is full scale. speed_from_mps is at the "from" scale,
// which must be a model scale (scale_ratio > 1).
Result<double> scale_wake_ittc78(double wake_from, double thrust_deduction, double speed_from_mps,
                                 const ScaleConditions& from, const ScaleConditions& to, const Ittc78Options& options);

}  // namespace seaprop
