// Nominal wake distribution over the propeller disk (docs/engine.md §5.2).
//
// w(r/R, θ) is the fraction of the ship speed lost in the hull's wake at a
// disk point; θ is measured in the disk plane from the top (12 o'clock)
// towards starboard for a viewer looking forward. The distribution's shape
// comes from the case (uniform, parametric single-screw or a user table);
// its level is scaled once so that its volume-weighted mean over the disk
// cells equals the effective wake fraction (an input or Holtrop's estimate).
#pragma once

#include <vector>

#include "engine/common/status.h"

namespace seaprop {

class NominalWakeField {
 public:
  enum class Shape { kUniform, kSingleScrew, kTable };

  static NominalWakeField uniform();
  // w ∝ (r/R)^(−radial_decay) · (1 + Σ a_k cos kθ).
  static NominalWakeField single_screw(std::vector<double> cosine_harmonics, double radial_decay);
  // Bilinear over (r/R, θ), periodic in θ; values row-major radius × angle.
  static Result<NominalWakeField> table(std::vector<double> radius_ratio, std::vector<double> angle_deg,
                                        std::vector<double> wake_fraction);

  // Unscaled shape value at (r/R, θ).
  double shape(double radius_ratio, double theta_rad) const;
  // Scales the shape so that Σ weight_i · w_i / Σ weight_i = mean_wake_fraction
  // over the given sample points (the disk cells).
  void scale_to_mean(double mean_wake_fraction, const std::vector<double>& radius_ratio,
                     const std::vector<double>& theta_rad, const std::vector<double>& weight);
  // Scaled wake fraction at (r/R, θ).
  double wake_fraction(double radius_ratio, double theta_rad) const { return scale_ * shape(radius_ratio, theta_rad); }
  Shape kind() const { return kind_; }

 private:
  double table_shape(double radius_ratio, double theta_rad) const;
  void detect_even_axes();

  Shape kind_ = Shape::kUniform;
  std::vector<double> harmonics_;
  double radial_decay_ = 0;
  std::vector<double> table_r_, table_theta_rad_, table_w_;
  double radius_step_ = 0, angle_step_ = 0;  // > 0: the axis is evenly spaced (cells by division)
  double scale_ = 0.0;  // unscaled: no wake until scale_to_mean()
};

}  // namespace seaprop
