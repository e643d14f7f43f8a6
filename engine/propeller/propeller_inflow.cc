#include "engine/propeller/propeller_inflow.h"

namespace seaprop {

Eigen::Vector3d PropellerInflow::relative_velocity_mps(const DiskPoint& point, const InflowConditions& c) const {
  const double w = wake_.wake_fraction(point.radius_ratio, point.theta_rad);
  Eigen::Vector3d v = c.pose.rotate(Eigen::Vector3d(-c.ship_speed_mps * (1.0 - w), 0, 0));
  if (waves_ != nullptr && c.wave_scale != 0.0)
    v += c.wave_scale * waves_->orbital_velocity_mps(c.pose.to_reference(point.body_m), c.time_s);
  v -= c.pose.velocity_of(point.body_m);
  return v;
}

void PropellerInflow::axial_inflow_mps(const std::vector<DiskPoint>& points, const Eigen::Vector3d& axis_body,
                                       const InflowConditions& c, std::vector<double>& out) const {
  out.resize(points.size());
  const Eigen::Vector3d axis = c.pose.rotate(axis_body);
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = -relative_velocity_mps(points[i], c).dot(axis);
}

}  // namespace seaprop
