// Goldstein optimum radial load shape of the actuator disk (thesis Eqs. 41–43).
//
//   r' = (|R| − r_h)/(r − r_h)                         (Eq. 43)
//   axial weight       r' √(1 − r')                     (Eq. 41)
//   tangential weight  r' √(1 − r') / (r'(1 − r_h') + r_h')   (Eq. 42)
//
// with r the propeller radius, r_h the hub radius and r_h' = r_h / r (Eq. 42
// is written with the non-dimensional hub radius, as in OpenFOAM's
// actuationDiskSource and Algorithm 1 line 12). Both weights vanish at the
// hub and at the tip.
#pragma once

namespace seaprop {

struct GoldsteinWeights {
  double axial = 0;
  double tangential = 0;
};

// Weights at radius `radius_m`; zero outside [hub, tip].
GoldsteinWeights goldstein_weights(double radius_m, double propeller_radius_m, double hub_radius_m);

}  // namespace seaprop
