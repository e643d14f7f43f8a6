#include "engine/propeller/goldstein_distribution.h"

#include <cmath>

namespace seaprop {

GoldsteinWeights goldstein_weights(double radius_m, double propeller_radius_m, double hub_radius_m) {
  if (radius_m < hub_radius_m || radius_m > propeller_radius_m) return {};
  const double r_scaled = (radius_m - hub_radius_m) / (propeller_radius_m - hub_radius_m);  // Eq. 43
  const double hub_ratio = hub_radius_m / propeller_radius_m;
  const double axial = r_scaled * std::sqrt(1.0 - r_scaled);                              // Eq. 41
  const double tangential = axial / (r_scaled * (1.0 - hub_ratio) + hub_ratio);           // Eq. 42
  return {axial, tangential};
}

}  // namespace seaprop
