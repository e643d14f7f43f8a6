// Undisturbed water velocity at the propeller (docs/engine.md §5.2): what the disk
// would see without its own induction.
//
// At a point p of the disk (body frame), the water velocity relative to p is
//   v_rel = R_ship·(−U (1 − w(r, θ)) e_x)   nominal wake, hull-bound
//         + v_orbital(p_ref, t) · ramp      wave orbital velocity at p's
//                                            instantaneous position
//         − v_rigid(p)                      heave/pitch (and surge
//                                            fluctuation) of the point
// and the axial inflow is −v_rel · a with a the current thrust axis. The
// propeller models add their own induction (the actuator disk: momentum
// theory; the blade-resolved model: its blade loading).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "engine/common/pose.h"
#include "engine/propeller/pitching_disk_orbital_mean.h"
#include "engine/propeller/wake_field.h"
#include "engine/waves/linear_wave_field.h"

namespace seaprop {

// Sample points on the disk: body-frame position and polar coordinates.
struct DiskPoint {
  Eigen::Vector3d body_m;
  double radius_ratio = 0;  // r / R
  double theta_rad = 0;     // from the top towards starboard
};

struct InflowConditions {
  double time_s = 0;
  double ship_speed_mps = 0;  // actual forward speed U(t)
  double wave_scale = 1;      // ramp factor applied to the orbital velocity
  RigidBodyState pose;        // origin includes the surge offset from the wave frame
};

class PropellerInflow {
 public:
  // `waves` may be null (calm water); it must outlive this object.
  PropellerInflow(NominalWakeField wake, const LinearWaveField* waves) : wake_(std::move(wake)), waves_(waves) {}

  // Registers the model's fixed disk points so that the orbital velocity
  // over them is taken as its weighted disk mean at O(components) per step
  // instead of O(points × components): while the ship is held in heave and
  // pitch by WeightedMeanOrbitalVelocity, while it heaves and pitches (deep
  // water) by PitchingDiskOrbitalMean at the moved points. The mean of the
  // axial inflow is then exact (to the series' stated remainder); only the
  // models' local induction sees the mean orbital velocity instead of the
  // local one. The nominal wake and the rigid-body velocity stay per point.
  // Other poses (or finite depth in motion) use the exact per-point path.
  Status prepare_disk_mean(const std::vector<DiskPoint>& points, const std::vector<double>& weights);

  // Axial inflow (positive from ahead) at each point, m/s.
  void axial_inflow_mps(const std::vector<DiskPoint>& points, const Eigen::Vector3d& axis_body,
                        const InflowConditions& conditions, std::vector<double>& out) const;

  // Full relative velocity at one point (reference-frame components), m/s.
  Eigen::Vector3d relative_velocity_mps(const DiskPoint& point, const InflowConditions& conditions) const;

  // Points along a disk radius at radii radius_m[j] from the disk centre,
  // evenly spaced (a blade's strips), with the wake's radius part found
  // once; made by radius_points().
  struct RadiusPoints {
    Eigen::Vector3d centre_body_m;
    double first_radius_m = 0, spacing_m = 0;
    std::size_t count = 0;
    NominalWakeField::RadialCells wake_cells;  // at radius_m[j] / tip_radius_m
  };
  RadiusPoints radius_points(const Eigen::Vector3d& centre_body_m, const std::vector<double>& radius_m,
                             double tip_radius_m) const;
  // out[j] = relative_velocity_mps at body point centre + r_j·radial_body,
  // angle θ, to rounding: the point's position, rigid-body velocity and
  // orbital velocity (LinearWaveField::orbital_velocities_along_line) are
  // advanced along the radius instead of computed per point, and the wake
  // at θ is read once for all radii. `out` holds points.count entries.
  void relative_velocities_along_radius(const RadiusPoints& points, const Eigen::Vector3d& radial_body, double theta_rad,
                                        const InflowConditions& conditions, Eigen::Vector3d* out) const;

  NominalWakeField& wake() { return wake_; }
  const NominalWakeField& wake() const { return wake_; }

 private:
  bool fast_path_applies(const std::vector<DiskPoint>& points, const InflowConditions& conditions) const;
  bool moving_path_applies(const std::vector<DiskPoint>& points, const InflowConditions& conditions) const;
  void moving_disk_axial_inflow(const std::vector<DiskPoint>& points, const Eigen::Vector3d& axis,
                                const InflowConditions& conditions, std::vector<double>& out) const;

  NominalWakeField wake_;
  const LinearWaveField* waves_;
  std::optional<WeightedMeanOrbitalVelocity> disk_mean_;
  std::optional<PitchingDiskOrbitalMean> moving_disk_mean_;  // deep water only
  std::size_t disk_mean_points_ = 0;
  std::vector<double> disk_wake_;  // the wake at the prepared points (the fast paths')
  mutable std::vector<double> radius_wake_;             // scratch of relative_velocities_along_radius
  mutable std::vector<Eigen::Vector3d> radius_orbital_;  // (one simulation per thread: simulation.h)
};

}  // namespace seaprop
