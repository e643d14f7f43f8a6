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

  // The radius part of the wake at fixed radius ratios (a blade's strips),
  // found once, so that wake_fractions() at many angles costs only the angle
  // part. Its values are wake_fraction()'s, bit for bit.
  struct RadialCells {
    std::vector<double> factor;              // single screw: (r/R)^(−decay)
    std::vector<std::size_t> lower, upper;  // table: the radius cell's rows
    std::vector<double> fraction;            // table: position in the cell
  };
  RadialCells radial_cells(const std::vector<double>& radius_ratio) const;
  // out[j] = wake_fraction(radius_ratio[j], theta_rad) for the radii of `cells`.
  void wake_fractions(const RadialCells& cells, double theta_rad, double* out) const;

 private:
  struct RadiusCell {
    std::size_t lower, upper;
    double fraction;
  };
  struct AngleCell {
    std::size_t lower, upper;
    double fraction;
  };
  double table_shape(double radius_ratio, double theta_rad) const;
  RadiusCell radius_cell(double radius_ratio) const;
  AngleCell angle_cell(double theta_rad) const;
  double table_blend(const RadiusCell& r, const AngleCell& a) const;
  double circumferential(double theta_rad) const;
  double radial_factor(double radius_ratio) const;
  void detect_even_axes();

  Shape kind_ = Shape::kUniform;
  std::vector<double> harmonics_;
  double radial_decay_ = 0;
  std::vector<double> table_r_, table_theta_rad_, table_w_;
  double radius_step_ = 0, angle_step_ = 0;  // > 0: the axis is evenly spaced (cells by division)
  double scale_ = 0.0;  // unscaled: no wake until scale_to_mean()
};

}  // namespace seaprop
