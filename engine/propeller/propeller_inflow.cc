#include "engine/propeller/propeller_inflow.h"

namespace seaprop {

Status PropellerInflow::prepare_disk_mean(const std::vector<DiskPoint>& points, const std::vector<double>& weights) {
  if (waves_ == nullptr) return Status::ok();
  // The fast paths below serve these fixed points: their wake, read once.
  disk_wake_.clear();
  for (const auto& p : points) disk_wake_.push_back(wake_.wake_fraction(p.radius_ratio, p.theta_rad));
  std::vector<Eigen::Vector3d> positions;
  positions.reserve(points.size());
  for (const auto& p : points) positions.push_back(p.body_m);
  ASSIGN_OR_RETURN(auto mean, WeightedMeanOrbitalVelocity::create(*waves_, positions, weights));
  disk_mean_ = std::move(mean);
  disk_mean_points_ = points.size();
  if (!waves_->depth_m()) {
    ASSIGN_OR_RETURN(auto moving, PitchingDiskOrbitalMean::create(*waves_, positions, weights));
    moving_disk_mean_ = std::move(moving);
  }
  return Status::ok();
}

bool PropellerInflow::moving_path_applies(const std::vector<DiskPoint>& points, const InflowConditions& c) const {
  return moving_disk_mean_.has_value() && points.size() == disk_mean_points_ && moving_disk_mean_->applies(c.pose);
}

// As the exact path, −v_rel · a per point, with the orbital part replaced by
// its mean over the moved disk.
void PropellerInflow::moving_disk_axial_inflow(const std::vector<DiskPoint>& points, const Eigen::Vector3d& axis,
                                               const InflowConditions& c, std::vector<double>& out) const {
  const double orbital_axial =
      c.wave_scale == 0.0 ? 0.0 : -c.wave_scale * moving_disk_mean_->mean_velocity_mps(c.pose, c.time_s).dot(axis);
  const double hull_axial = c.pose.rotate(Eigen::Vector3d::UnitX()).dot(axis);
  // v_rigid(p)·a = v·a + (ω × R(p − cg))·a = v·a + (p − cg)·Rᵀ(a × ω): one dot product per point.
  const Eigen::Vector3d lever_weight = c.pose.orientation.conjugate() * axis.cross(c.pose.angular_velocity_radps);
  const double rigid_at_cg = c.pose.linear_velocity_mps.dot(axis) - c.pose.centre_of_rotation_body_m.dot(lever_weight);
  for (std::size_t i = 0; i < points.size(); ++i) {
    out[i] = c.ship_speed_mps * (1.0 - disk_wake_[i]) * hull_axial + orbital_axial + rigid_at_cg +
             points[i].body_m.dot(lever_weight);
  }
}

// The disk mean was built at the body positions, so it holds while the body
// is only shifted along x (surge) and not rotating or heaving.
bool PropellerInflow::fast_path_applies(const std::vector<DiskPoint>& points, const InflowConditions& c) const {
  return disk_mean_.has_value() && points.size() == disk_mean_points_ &&
         c.pose.orientation.coeffs() == Eigen::Quaterniond::Identity().coeffs() && c.pose.origin_m.y() == 0 &&
         c.pose.origin_m.z() == 0 && c.pose.linear_velocity_mps.isZero(0) && c.pose.angular_velocity_radps.isZero(0);
}

Eigen::Vector3d PropellerInflow::relative_velocity_mps(const DiskPoint& point, const InflowConditions& c) const {
  const double w = wake_.wake_fraction(point.radius_ratio, point.theta_rad);
  Eigen::Vector3d v = c.pose.rotate(Eigen::Vector3d(-c.ship_speed_mps * (1.0 - w), 0, 0));
  if (waves_ != nullptr && c.wave_scale != 0.0)
    v += c.wave_scale * waves_->orbital_velocity_mps(c.pose.to_reference(point.body_m), c.time_s);
  v -= c.pose.velocity_of(point.body_m);
  return v;
}

PropellerInflow::RadiusPoints PropellerInflow::radius_points(const Eigen::Vector3d& centre_body_m,
                                                            const std::vector<double>& radius_m,
                                                            double tip_radius_m) const {
  const std::size_t n = radius_m.size();
  const double spacing = n < 2 ? 0.0 : (radius_m.back() - radius_m.front()) / static_cast<double>(n - 1);
  RadiusPoints points{centre_body_m, n == 0 ? 0.0 : radius_m.front(), spacing, n, {}};
  std::vector<double> radius_ratio;
  for (double r : radius_m) radius_ratio.push_back(r / tip_radius_m);
  points.wake_cells = wake_.radial_cells(radius_ratio);
  return points;
}

// relative_velocity_mps term by term: R(−U(1 − w), 0, 0) = −U(1 − w)·R e_x;
// the points' reference positions and rigid-body velocities are affine in r.
void PropellerInflow::relative_velocities_along_radius(const RadiusPoints& points, const Eigen::Vector3d& radial_body,
                                                       double theta_rad, const InflowConditions& c,
                                                       Eigen::Vector3d* out) const {
  const std::size_t n = points.count;
  radius_wake_.resize(n);
  wake_.wake_fractions(points.wake_cells, theta_rad, radius_wake_.data());
  const Eigen::Vector3d hull = c.pose.rotate(Eigen::Vector3d::UnitX());
  for (std::size_t j = 0; j < n; ++j) out[j] = (-c.ship_speed_mps * (1.0 - radius_wake_[j])) * hull;
  const Eigen::Vector3d first_body = points.centre_body_m + points.first_radius_m * radial_body;
  const Eigen::Vector3d step_body = points.spacing_m * radial_body;
  if (waves_ != nullptr && c.wave_scale != 0.0) {
    radius_orbital_.resize(n);
    waves_->orbital_velocities_along_line(c.pose.to_reference(first_body), c.pose.rotate(step_body), n, c.time_s,
                                          radius_orbital_.data());
    for (std::size_t j = 0; j < n; ++j) out[j] += c.wave_scale * radius_orbital_[j];
  }
  // v_rigid(p) = v_cg + ω × R(p − cg): linear in p.
  const Eigen::Vector3d rigid_first = c.pose.velocity_of(first_body);
  const Eigen::Vector3d rigid_step = c.pose.angular_velocity_radps.cross(c.pose.rotate(step_body));
  for (std::size_t j = 0; j < n; ++j) out[j] -= rigid_first + static_cast<double>(j) * rigid_step;
}

void PropellerInflow::axial_inflow_mps(const std::vector<DiskPoint>& points, const Eigen::Vector3d& axis_body,
                                       const InflowConditions& c, std::vector<double>& out) const {
  out.resize(points.size());
  const Eigen::Vector3d axis = c.pose.rotate(axis_body);
  if (!fast_path_applies(points, c)) {
    if (moving_path_applies(points, c)) return moving_disk_axial_inflow(points, axis, c, out);
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = -relative_velocity_mps(points[i], c).dot(axis);
    return;
  }
  const double orbital_axial =
      c.wave_scale == 0.0 ? 0.0 : -c.wave_scale * disk_mean_->mean_velocity_mps(c.time_s, c.pose.origin_m.x()).dot(axis);
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = c.ship_speed_mps * (1.0 - disk_wake_[i]) * axis.x() + orbital_axial;
}

}  // namespace seaprop
