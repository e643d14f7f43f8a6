// The weighted mean orbital velocity over a set of points fixed in the ship
// (a propeller's disk points) while the ship heaves, pitches and surges, in
// O(components × terms) per call instead of O(points × components).
//
// Deep water, long-crested head seas (linear_wave_field.h): a component gives
// u + i w = −a ω e^{k(z + i x)} e^{i(ωe t + φ)} at a point (x, z) below the
// surface, so the velocity is an analytic function of z + i x. A pitch θ
// about +y maps a point's offset d from the disk centre c to R d, and
// (R d)_z + i (R d)_x = (d_z + i d_x) e^{iθ} = ζ e^{iθ}. With c' the centre's
// moved position, the mean over the points is therefore
//   mean_p e^{k(z' + i x')} = e^{k(c'_z + i c'_x)} · mean_p e^{kζ} e^{kζ ε},
//   ε = e^{iθ} − 1,
//                           = e^{k(c'_z + i c'_x)} · Σ_{m=0..M} (kε)^m/m! · S_m,
//   S_m = Σ_p w_p ζ_p^m e^{kζ_p} / Σ_p w_p   (precomputed per component).
// The series is exact but for its tail: with q = k ρ |ε| (ρ the largest
// offset) the remainder is below q^{M+1}/(M+1)! e^q relative to the mean
// magnitude. applies() accepts a pose only when q ≤ 0.2 (remainder < 4e-9
// with M = 6), the orientation is a pure pitch and every point stays below
// the calm waterline (the field clamps z above it; this path does not).
// Heave, surge and any translation are exact through c'.
#pragma once

#include <complex>
#include <vector>

#include "engine/common/pose.h"
#include "engine/common/status.h"
#include "engine/waves/linear_wave_field.h"

namespace seaprop {

class PitchingDiskOrbitalMean {
 public:
  // Errors (kInvalidArgument): no points, counts differ, a negative or
  // non-finite weight, weights summing to zero, or a finite-depth field
  // (the cosh form is not covered).
  static Result<PitchingDiskOrbitalMean> create(const LinearWaveField& field,
                                                const std::vector<Eigen::Vector3d>& body_points_m,
                                                const std::vector<double>& weights);

  // Whether mean_velocity_mps() holds for `pose` (see above).
  bool applies(const RigidBodyState& pose) const;

  // Σ_p w_p v(pose.to_reference(p), t) / Σ_p w_p, unramped (reference-frame
  // components, v_y = 0). Call only when applies(pose).
  Eigen::Vector3d mean_velocity_mps(const RigidBodyState& pose, double t_s) const;

  static constexpr int kSeriesTerms = 7;  // m = 0..6

 private:
  struct Term {
    std::complex<double> sums[kSeriesTerms];  // −a ω S_m / m!
    double wavenumber, omega_e, phase;
  };
  PitchingDiskOrbitalMean() = default;

  std::vector<Term> terms_;
  Eigen::Vector3d centre_body_m_ = Eigen::Vector3d::Zero();
  double largest_offset_m_ = 0;
  double largest_wavenumber_radpm_ = 0;
};

}  // namespace seaprop
