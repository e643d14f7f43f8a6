// Where the propeller is and how it turns, in the ship's body frame.
#pragma once

#include <Eigen/Core>

namespace seaprop {

struct PropellerGeometry {
  double diameter_m = 0;
  double hub_diameter_ratio = 0.18;
  int blade_count = 4;
  Eigen::Vector3d centre_body_m = Eigen::Vector3d::Zero();
  // Unit thrust direction (forward along the shaft) and the disk's "up"
  // reference direction (θ = 0), both in the body frame.
  Eigen::Vector3d axis_body = Eigen::Vector3d::UnitX();
  Eigen::Vector3d up_body = Eigen::Vector3d::UnitZ();
  // +1: right-handed (clockwise seen from aft, θ increasing from the top
  // towards starboard); −1: left-handed.
  int rotation_sign = 1;

  double radius_m() const { return 0.5 * diameter_m; }
  double hub_radius_m() const { return 0.5 * diameter_m * hub_diameter_ratio; }
  double disk_area_m2() const { return 3.14159265358979323846 * radius_m() * radius_m(); }
  // Unit vector towards starboard in the disk plane (θ = 90°).
  Eigen::Vector3d starboard_body() const { return axis_body.cross(up_body).normalized(); }
};

}  // namespace seaprop
