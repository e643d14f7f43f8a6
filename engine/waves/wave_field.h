// Linear (Airy) wave kinematics seen from the ship.
//
// Positions are in the reference frame that advances with the ship's mean
// speed U: x forward (from the aft perpendicular), z up from the calm
// waterline. Head seas (heading 180°) travel towards −x. For one component of
// amplitude a, circular frequency ω, wavenumber k and phase φ:
//   ζ(x, t) = a cos(k x + ωe t + φ),  ωe = ω + k U  (encounter frequency)
// and the orbital velocity at depth z (deep water; cosh form in finite depth)
//   u = −a ω e^{kz} cos(k x + ωe t + φ),  w = −a ω e^{kz} sin(k x + ωe t + φ).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace seaprop {

// The sea a case runs in: calm water, one regular wave, or a spectrum's components.
enum class SeaKind { kCalm, kRegular, kIrregular };

struct WaveComponent {
  double amplitude_m = 0;
  double omega_radps = 0;       // absolute (earth-fixed) circular frequency
  double wavenumber_radpm = 0;  // from the dispersion relation
  double phase_rad = 0;
};

// Superposition of linear components, long-crested, head seas.
class WaveField {
 public:
  virtual ~WaveField() = default;
  // Free-surface elevation at longitudinal position x (reference frame), m.
  virtual double elevation_m(double x_m, double t_s) const = 0;
  // Orbital velocity (u, 0, w) at a point (reference frame), m/s. Points above
  // the calm waterline use the z = 0 value (no stretching).
  virtual Eigen::Vector3d orbital_velocity_mps(const Eigen::Vector3d& point_m, double t_s) const = 0;
};

}  // namespace seaprop
