// BladeResolvedPropeller: the thesis's coupled sliding-mesh (CSM) propeller
// (Section 3.2, Algorithm 2) with the resolved flow replaced by blade strips.
//
// z blades × Ns radial strips. Blade k's angle is θ_k = θ0 + s·φ(t) + 2πk/z
// with φ advanced by 2π n Δt per step (= the angle increment at constant n).
// Every strip point is placed as Algorithm 2 places the rotating cell zone:
//   rotationOrigin = shipPosition + R_ship (initialRotationOrigin − initialShipOrigin)
//   rotationAxis   = R_ship · initialRotationAxis
//   point          = rotationOrigin + q(rotationAxis, s·φ) · R_ship (p0 − initialRotationOrigin)
// Each strip reads the local inflow (docs/engine.md §5.2, without the disk's
// momentum induction, which the blade loading represents): its axial
// velocity VA_loc and the in-plane component along the blade's motion, which
// changes the strip's relative rotational speed to n_eff = (2π n r − v_t)/(2π r).
// With J_loc = VA_loc / (n_eff D) the strip carries
//   dT = KT(J_loc) ρ n_eff² D⁴ g_j / z,   dQ = KQ(J_loc) ρ n_eff² D⁵ h_j / z
// where g_j, h_j are the Goldstein shares (thesis Eqs. 41–43) of strip j,
// Σ g_j = Σ h_j = 1. In uniform inflow every J_loc = J, so the totals are
// exactly KT(J) ρ n² D⁴ and KQ(J) ρ n² D⁵: the open-water curve. In a
// non-uniform wake the averaging over the non-linear curve gives blade-rate
// (z·n) harmonics and a relative rotative efficiency ≠ 1.
//
// Options: a first-order lag of each strip's coefficients with time constant
// (lag chords × chord / relative speed); a blade pitch deviation, modelled as
// a shift of the blade's advance ratio by −δ·J0 (J0: zero-thrust advance
// ratio, so a 1 % pitch increase moves the blade's curve 1 % to higher J),
// which puts a shaft-rate component into thrust and torque.
//
// The speed governor sets n from the strips' mean advance velocity
// (quasi-steady), so in a non-uniform wake a set torque or power is met in
// the mean over the disk.
#pragma once

#include <memory>
#include <vector>

#include "engine/propeller/propeller_model.h"

namespace seaprop {

struct BladeResolvedSettings {
  int strips_per_blade = 20;
  double unsteady_lag_chords = 0;        // 0: quasi-steady strips
  std::vector<double> pitch_deviation;   // per blade, relative; missing = 0
  double chord_075_m = 0;                // 0: B-series estimate 2.073 (AE/A0) D / z
  double expanded_area_ratio = 0.6;      // for the chord estimate
  double time_step_s = 0;                // for the lag filter
};

class BladeResolvedPropeller final : public PropellerModel {
 public:
  // With no numerics.time_step_s the angle increment sets the step,
  // Δt = Δθ / (2π n) (docs/engine.md §5.4), at the fixed rate or the rate
  // estimated at J = 0.7; Δθ defaults to 2° (thesis: 1–5°).
  static std::optional<ModelTimeStep> default_time_step(const TimeStepInputs& inputs);
  static Result<std::unique_ptr<BladeResolvedPropeller>> create(const PropellerModelContext& context,
                                                                const BladeResolvedSettings& settings);

  std::string name() const override { return "blade"; }
  Result<PropellerLoads> solve(const InflowConditions& conditions, const SpeedGovernor& governor,
                               bool active) override;
  std::vector<ChannelInfo> extra_channels() const override;
  void append_extra_values(std::vector<double>& row) const override;
  std::vector<std::string> notes() const override;
  void disk_sample_points(std::vector<DiskPoint>& points, std::vector<double>& weights) const override;
  void save_state(StateWriter& out) const override;
  Status load_state(StateReader& in) override;

  // Algorithm 2: reference-frame position of strip j of blade k at the
  // current rotation angle and ship pose.
  Eigen::Vector3d strip_position(int blade, int strip, const RigidBodyState& pose) const;
  double rotation_angle_rad() const { return rotation_angle_rad_; }
  double strip_radius_m(int strip) const { return radius_m_[strip]; }

 private:
  BladeResolvedPropeller(const PropellerModelContext& context, const BladeResolvedSettings& settings);
  void build_strips();
  double pitch_shift(int blade) const;

  PropellerModelContext context_;
  BladeResolvedSettings settings_;
  std::vector<double> radius_m_, circumference_m_, thrust_share_, torque_share_;
  double zero_thrust_advance_ratio_ = 1;
  double chord_m_ = 0;
  // State.
  double rotation_angle_rad_ = 0;
  std::vector<double> lagged_kt_, lagged_kq_;  // per blade × strip
  bool lag_initialised_ = false;
  std::vector<double> blade_thrust_n_, blade_torque_nm_;
  std::vector<double> axial_mps_, tangential_mps_;  // per-step scratch, blade × strip
  PropellerInflow::RadiusPoints strip_points_;        // one blade's strips, for the inflow
  std::vector<Eigen::Vector3d> strip_velocity_;       // per-blade scratch
};

}  // namespace seaprop
