// LinearWaveField: a superposition of linear (Airy) components seen from the
// frame that advances with the ship's mean speed U (contract: wave_field.h).
// Long-crested head seas: ζ = Σ a cos(k x + ωe t + φ), ωe = ω + k U, and
//   u = −a ω F_u(z) cos(θ),  w = −a ω F_w(z) sin(θ),  θ = k x + ωe t + φ,
// deep water F_u = F_w = e^{kz}; depth h: F_u = cosh k(z+h)/sinh kh,
// F_w = sinh k(z+h)/sinh kh (linear theory, e.g. Newman, Marine
// Hydrodynamics §6.3). The velocity is the earth-fixed fluid velocity (it does
// not include −U). Points above z = 0 use z = 0; points below the bed use z = −h.
//
// Ramp: the field is linear in the amplitudes, so a caller applying a ramp
// factor r(t) (the simulation's half-cosine ramp) multiplies the returned
// elevation and velocity by r(t). Nothing here ramps.
//
// Usage:
//   LinearWaveField field(components, /*ship_speed_mps=*/1.2, std::nullopt);
//   double zeta = field.elevation_m(x, t);
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "engine/common/status.h"
#include "engine/waves/wave_field.h"

namespace seaprop {

class LinearWaveField final : public WaveField {
 public:
  // Components' k must satisfy the dispersion relation for `depth_m` (as
  // produced by RegularWave or discretise); it is not recomputed here.
  LinearWaveField(std::vector<WaveComponent> components, double ship_speed_mps,
                  std::optional<double> depth_m = std::nullopt);

  double elevation_m(double x_m, double t_s) const override;
  Eigen::Vector3d orbital_velocity_mps(const Eigen::Vector3d& point_m, double t_s) const override;

  // The orbital velocity at `count` evenly spaced points p_j = start + j·step
  // (j = 0..count−1) into out[0..count−1]: the values orbital_velocity_mps
  // gives point by point, to rounding (a few ulp per point). In deep water
  // with every point at or below the calm waterline, u + i w of a component
  // is −a ω e^{k(z + i x)} e^{i(ωe t + φ)}, so along the line it advances by
  // the factor e^{k(Δz + i Δx)}: one complex multiplication per point and
  // component instead of an exponential and a sine and cosine (a
  // blade-resolved propeller's strips lie on such lines). Otherwise point by
  // point.
  void orbital_velocities_along_line(const Eigen::Vector3d& start_m, const Eigen::Vector3d& step_m, std::size_t count,
                                     double t_s, Eigen::Vector3d* out) const;

  const std::vector<WaveComponent>& components() const { return components_; }
  double ship_speed_mps() const { return ship_speed_mps_; }
  std::optional<double> depth_m() const { return depth_m_; }
  double encounter_frequency_radps(std::size_t i) const { return omega_e_[i]; }

  // Depth attenuation (F_u, F_w) of component i at depth z (clamped as above).
  std::pair<double, double> attenuation(std::size_t i, double z_m) const;

 private:
  std::vector<WaveComponent> components_;
  std::vector<double> omega_e_;
  double ship_speed_mps_;
  std::optional<double> depth_m_;
};

// The weighted mean orbital velocity over a fixed set of points of the
// reference frame (e.g. an actuator disk's control points), in O(components)
// per call: per component the weighted sums of F(z)cos(kx) and F(z)sin(kx) are
// precomputed, and the time dependence factors out of
//   cos(kx + ψ) = cos kx cos ψ − sin kx sin ψ,  ψ = ωe t + φ.
// mean_velocity_mps(t) equals Σ_j w_j v(p_j, t) / Σ_j w_j from the field, to
// rounding. Apply a ramp by multiplying the result (see LinearWaveField).
class WeightedMeanOrbitalVelocity {
 public:
  // Errors (kInvalidArgument): no points, point/weight counts differ, a
  // negative or non-finite weight, or weights summing to zero.
  static Result<WeightedMeanOrbitalVelocity> create(const LinearWaveField& field,
                                                    const std::vector<Eigen::Vector3d>& points_m,
                                                    const std::vector<double>& weights);

  // x_offset_m shifts every point by the same distance along x (the ship's
  // surge offset from the frame advancing at the mean speed).
  Eigen::Vector3d mean_velocity_mps(double t_s, double x_offset_m = 0.0) const;

 private:
  struct Term {
    double u_cos, u_sin, w_cos, w_sin;  // Σ w_j F(z_j) {cos,sin}(k x_j) / Σ w_j, times −aω
    double omega_e, phase, wavenumber;
  };
  explicit WeightedMeanOrbitalVelocity(std::vector<Term> terms) : terms_(std::move(terms)) {}
  std::vector<Term> terms_;
};

}  // namespace seaprop
