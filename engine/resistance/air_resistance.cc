#include "engine/resistance/air_resistance.h"

#include <cmath>

#include "engine/resistance/checks.h"

namespace seaprop {

using namespace resistance_checks;  // NOLINT: the require_* helpers

Result<double> air_resistance_n(const AirResistanceSpec& spec, double air_density_kgpm3, double ship_speed_mps,
                                double head_wind_speed_mps) {
  const std::string ctx = "air resistance";
  SEAPROP_RETURN_IF_ERROR(require_non_negative(ctx, "drag_coefficient_cx", spec.drag_coefficient_cx));
  SEAPROP_RETURN_IF_ERROR(require_non_negative(ctx, "transverse_area_m2", spec.transverse_area_m2));
  SEAPROP_RETURN_IF_ERROR(require_positive(ctx, "air_density_kgpm3", air_density_kgpm3));
  if (!std::isfinite(ship_speed_mps) || !std::isfinite(head_wind_speed_mps)) {
    return Status::invalid_argument(ctx + ": ship_speed_mps = " + format_value(ship_speed_mps) +
                                    " and head_wind_speed_mps = " + format_value(head_wind_speed_mps) +
                                    " must be finite");
  }
  const double u = ship_speed_mps + head_wind_speed_mps;
  return 0.5 * air_density_kgpm3 * spec.drag_coefficient_cx * spec.transverse_area_m2 * u * std::abs(u);
}

}  // namespace seaprop
