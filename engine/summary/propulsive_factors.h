// Propulsive factors by the thrust identity method (thesis Section 4.2,
// Eqs. 45–50).
//
// For every sample of the window the behind-hull KT = T/(ρn²D⁴) is put
// into the open-water curve: J_TI with KT_ow(J_TI) = KT gives the advance
// velocity VA = J_TI n D (thrust identity) and KQ0 = KQ_ow(J_TI). Then
//   w   = 1 − VA/V                         (Eq. 49)
//   η0  = J_TI KT / (2π KQ0)               (Eq. 46)
//   ηR  = KQ0 / KQ_behind                  (Eq. 50)
// are averaged over the window (the thesis averages instantaneous values,
// Section 5.4.2), and
//   t   = (R_AP − R_towed)/R_AP            (Eq. 48, window means)
//   ηH  = (1 − t)/(1 − w)                  (Eq. 47, computed, never copied)
//   ηD  = η0 ηH ηR                         (Eq. 45).
#pragma once

#include "engine/common/status.h"
#include "engine/propeller/open_water_curve.h"
#include "engine/summary/series.h"

namespace seaprop {

struct PropulsiveFactors {
  double window_start_s = 0, window_end_s = 0;
  double towed_resistance_n = 0;         // mean R_towed
  double resistance_with_propeller_n = 0;  // mean R_AP
  double thrust_n = 0, torque_nm = 0, rps = 0, speed_mps = 0;
  double kt = 0, kq = 0;                 // behind-hull means
  double advance_ratio = 0;              // mean J_TI
  double thrust_deduction = 0, wake_fraction = 0;
  double eta0 = 0, eta_h = 0, eta_r = 0, eta_d = 0;
  std::size_t samples = 0;
};

// Over rows [first_row, last_row) of `series`, which must have the channels
// thrust, torque, n, speed, resistance_towed and resistance_with_propeller.
Result<PropulsiveFactors> thrust_identity_factors(const Series& series, std::size_t first_row, std::size_t last_row,
                                                  const OpenWaterCurve& curve, double density_kgpm3, double diameter_m);

}  // namespace seaprop
