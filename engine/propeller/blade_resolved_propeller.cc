#include "engine/propeller/blade_resolved_propeller.h"

#include <cmath>
#include <string>

#include "engine/common/constants.h"
#include "engine/propeller/goldstein_distribution.h"

namespace seaprop {

BladeResolvedPropeller::BladeResolvedPropeller(const PropellerModelContext& context,
                                               const BladeResolvedSettings& settings)
    : context_(context), settings_(settings) {}

Result<std::unique_ptr<BladeResolvedPropeller>> BladeResolvedPropeller::create(const PropellerModelContext& context,
                                                                               const BladeResolvedSettings& settings) {
  if (context.open_water == nullptr || context.inflow == nullptr)
    return Status::internal("blade-resolved propeller: open-water curve and inflow model are required");
  if (settings.strips_per_blade < 2) return Status::invalid_argument("model.blade_resolved.strips_per_blade: must be >= 2");
  if (context.geometry.blade_count < 1) return Status::invalid_argument("propeller.blade_count: must be >= 1");
  if (!(settings.time_step_s > 0)) return Status::internal("blade-resolved propeller: time step must be > 0");
  std::unique_ptr<BladeResolvedPropeller> p(new BladeResolvedPropeller(context, settings));
  p->build_strips();
  // J0 (KT = 0) for the pitch-deviation shift; the curve's end when KT stays positive.
  auto j0 = context.open_water->advance_ratio_for_kt(0.0);
  p->zero_thrust_advance_ratio_ = j0.is_ok() ? *j0 : context.open_water->max_advance_ratio();
  return p;
}

// Strips of equal width between hub and tip; the Goldstein shares of thrust
// (axial weight × r dr, the annulus' share as in Algorithm 1 line 11) and of
// torque (tangential weight × r² dr, line 12) are normalised to sum to 1.
void BladeResolvedPropeller::build_strips() {
  const PropellerGeometry& g = context_.geometry;
  const int ns = settings_.strips_per_blade;
  const double tip = g.radius_m(), hub = g.hub_radius_m(), dr = (tip - hub) / ns;
  double thrust_sum = 0, torque_sum = 0;
  for (int j = 0; j < ns; ++j) {
    const double r = hub + (j + 0.5) * dr;
    const GoldsteinWeights w = goldstein_weights(r, tip, hub);
    radius_m_.push_back(r);
    circumference_m_.push_back(kTwoPi * r);
    thrust_share_.push_back(w.axial * r * dr);
    torque_share_.push_back(w.tangential * r * r * dr);
    thrust_sum += thrust_share_.back();
    torque_sum += torque_share_.back();
  }
  for (int j = 0; j < ns; ++j) {
    thrust_share_[j] /= thrust_sum;
    torque_share_[j] /= torque_sum;
  }
  chord_m_ = settings_.chord_075_m > 0 ? settings_.chord_075_m
                                       : 2.073 * settings_.expanded_area_ratio * g.diameter_m / g.blade_count;
  const std::size_t n = static_cast<std::size_t>(g.blade_count * ns);
  lagged_kt_.assign(n, 0);
  lagged_kq_.assign(n, 0);
  blade_thrust_n_.assign(g.blade_count, 0);
  blade_torque_nm_.assign(g.blade_count, 0);
  strip_points_ = context_.inflow->radius_points(g.centre_body_m, radius_m_, g.radius_m());
  strip_velocity_.resize(radius_m_.size());
}

Eigen::Vector3d BladeResolvedPropeller::strip_position(int blade, int strip, const RigidBodyState& pose) const {
  const PropellerGeometry& g = context_.geometry;
  const double theta0 = kTwoPi * blade / g.blade_count;
  const Eigen::Vector3d initial_point =
      g.centre_body_m + radius_m_[strip] * (std::cos(theta0) * g.up_body + std::sin(theta0) * g.starboard_body());
  // Algorithm 2 (initial ship origin = body origin).
  const Eigen::Vector3d ship_position = pose.to_reference(Eigen::Vector3d::Zero());
  const Eigen::Vector3d rotation_origin = ship_position + pose.orientation * g.centre_body_m;
  const Eigen::Vector3d rotation_axis = pose.orientation * g.axis_body;
  const Eigen::Quaterniond propeller(Eigen::AngleAxisd(g.rotation_sign * rotation_angle_rad_, rotation_axis));
  return rotation_origin + propeller * (pose.orientation * (initial_point - g.centre_body_m));
}

// The pitch deviation as a shift of the blade's advance ratio, δ·J0 (header).
double BladeResolvedPropeller::pitch_shift(int blade) const {
  const double deviation =
      blade < static_cast<int>(settings_.pitch_deviation.size()) ? settings_.pitch_deviation[blade] : 0.0;
  return deviation * zero_thrust_advance_ratio_;
}

Result<PropellerLoads> BladeResolvedPropeller::solve(const InflowConditions& conditions, const SpeedGovernor& governor,
                                                     bool active) {
  const PropellerGeometry& g = context_.geometry;
  const int z = g.blade_count, ns = settings_.strips_per_blade;
  const double rho = context_.fluid.water_density_kgpm3, d = g.diameter_m;
  const Eigen::Vector3d axis = conditions.pose.rotate(g.axis_body);
  std::vector<double>& axial = axial_mps_;
  std::vector<double>& tangential = tangential_mps_;
  axial.resize(static_cast<std::size_t>(z * ns));
  tangential.resize(axial.size());
  double va_mean = 0;
  const Eigen::Vector3d starboard = g.starboard_body();
  for (int k = 0; k < z; ++k) {
    const double theta = g.rotation_sign * rotation_angle_rad_ + kTwoPi * k / z;
    const Eigen::Vector3d radial_body = std::cos(theta) * g.up_body + std::sin(theta) * starboard;
    const Eigen::Vector3d motion = g.rotation_sign * axis.cross(conditions.pose.rotate(radial_body));
    const double blade_angle = std::fmod(theta + kTwoPi * 8, kTwoPi);  // the same for every strip of the blade
    context_.inflow->relative_velocities_along_radius(strip_points_, radial_body, blade_angle, conditions,
                                                      strip_velocity_.data());
    for (int j = 0; j < ns; ++j) {
      const Eigen::Vector3d& v = strip_velocity_[j];
      axial[k * ns + j] = -v.dot(axis);
      tangential[k * ns + j] = v.dot(motion);
      va_mean += thrust_share_[j] * axial[k * ns + j] / z;
    }
  }
  PropellerLoads loads;
  loads.va_mps = loads.vad_mps = va_mean;
  auto op = governor.operating_point(va_mean, *context_.open_water, rho, d);
  if (!active) {
    if (op.is_ok()) loads.rps = op->rps, loads.advance_ratio = op->advance_ratio;
    blade_thrust_n_.assign(z, 0);
    blade_torque_nm_.assign(z, 0);
    return loads;
  }
  if (!op.is_ok()) return op.status();
  const double n = op->rps;
  const bool lag = settings_.unsteady_lag_chords > 0;
  // D⁴ and D⁵ once per step, not per strip: the same values (pow of the same
  // arguments), and pow per strip was ~13 % of a blade-resolved run.
  const double d4 = std::pow(d, 4), d5 = std::pow(d, 5);
  for (int k = 0; k < z; ++k) {
    // Summed in locals, not in the members: the same sums, kept in registers
    // across the open-water calls.
    double blade_thrust = 0, blade_torque = 0;
    const double shift = pitch_shift(k);
    for (int j = 0; j < ns; ++j) {
      const std::size_t i = static_cast<std::size_t>(k * ns + j);
      const double rotational = kTwoPi * n * radius_m_[j] - tangential[i];  // relative in-plane speed
      const double n_eff = rotational / circumference_m_[j];
      auto c = context_.open_water->at(axial[i] / (n_eff * d) - shift);
      if (!c.is_ok()) return Status::out_of_range("blade " + std::to_string(k) + " strip " + std::to_string(j) + ": " + c.status().message());
      double kt = c->kt, kq = c->kq;
      if (lag) {
        if (!lag_initialised_) lagged_kt_[i] = kt, lagged_kq_[i] = kq;
        const double tau = settings_.unsteady_lag_chords * chord_m_ / std::hypot(axial[i], rotational);
        const double alpha = 1.0 - std::exp(-settings_.time_step_s / tau);  // first-order lag
        kt = lagged_kt_[i] += alpha * (kt - lagged_kt_[i]);
        kq = lagged_kq_[i] += alpha * (kq - lagged_kq_[i]);
      }
      blade_thrust += kt * rho * n_eff * n_eff * d4 * thrust_share_[j] / z;
      blade_torque += kq * rho * n_eff * n_eff * d5 * torque_share_[j] / z;
    }
    blade_thrust_n_[k] = blade_thrust;
    blade_torque_nm_[k] = blade_torque;
    loads.thrust_n += blade_thrust;
    loads.torque_nm += blade_torque;
  }
  lag_initialised_ = lag_initialised_ || lag;
  loads.rps = n;
  loads.advance_ratio = va_mean / (n * d);
  loads.kt = loads.thrust_n / (rho * n * n * d4);
  loads.kq = loads.torque_nm / (rho * n * n * d5);
  rotation_angle_rad_ += kTwoPi * n * settings_.time_step_s;  // Algorithm 2: rotationRate × time
  return loads;
}

std::optional<ModelTimeStep> BladeResolvedPropeller::default_time_step(const TimeStepInputs& inputs) {
  const double angle_deg = inputs.angle_increment_deg.value_or(2.0);
  double rps = inputs.fixed_rps;
  if (rps <= 0) rps = inputs.speed_mps * (1.0 - inputs.wake_fraction) / (0.7 * inputs.diameter_m);
  ModelTimeStep step;
  step.time_step_s = angle_deg / (360.0 * rps);
  if (!inputs.angle_increment_deg)
    step.estimate = EstimatedInput{"numerics.angle_increment_deg", angle_deg, "default 2 degrees per step (thesis: 1-5)"};
  return step;
}

std::vector<ChannelInfo> BladeResolvedPropeller::extra_channels() const {
  std::vector<ChannelInfo> out;
  for (int k = 0; k < context_.geometry.blade_count; ++k)
    out.push_back({"blade" + std::to_string(k) + "_thrust", "N", "thrust of blade " + std::to_string(k) + ", + forward"});
  for (int k = 0; k < context_.geometry.blade_count; ++k)
    out.push_back({"blade" + std::to_string(k) + "_torque", "Nm", "torque of blade " + std::to_string(k)});
  out.push_back({"blade_angle", "rad", "rotation angle of blade 0 from the top, in the rotation direction"});
  return out;
}

void BladeResolvedPropeller::append_extra_values(std::vector<double>& row) const {
  row.insert(row.end(), blade_thrust_n_.begin(), blade_thrust_n_.end());
  row.insert(row.end(), blade_torque_nm_.begin(), blade_torque_nm_.end());
  row.push_back(rotation_angle_rad_);
}

std::vector<std::string> BladeResolvedPropeller::notes() const {
  return {"blade-resolved propeller (thesis Section 3.2, Algorithm 2 kinematics): blade strips at their own local "
          "inflow and advance ratio; eta_R differs from 1 in a non-uniform wake"};
}

void BladeResolvedPropeller::disk_sample_points(std::vector<DiskPoint>& points, std::vector<double>& weights) const {
  points.clear();
  weights.clear();
  const PropellerGeometry& g = context_.geometry;
  for (std::size_t j = 0; j < radius_m_.size(); ++j)
    for (int a = 0; a < 72; ++a) {
      const double theta = kTwoPi * (a + 0.5) / 72;
      points.push_back({g.centre_body_m + radius_m_[j] * (std::cos(theta) * g.up_body + std::sin(theta) * g.starboard_body()),
                        radius_m_[j] / g.radius_m(), theta});
      weights.push_back(radius_m_[j]);  // area weight r dr dθ (equal dr, dθ)
    }
}

void BladeResolvedPropeller::save_state(StateWriter& out) const {
  out.f64(rotation_angle_rad_);
  out.boolean(lag_initialised_);
  out.f64_vector(lagged_kt_);
  out.f64_vector(lagged_kq_);
  out.f64_vector(blade_thrust_n_);
  out.f64_vector(blade_torque_nm_);
}

Status BladeResolvedPropeller::load_state(StateReader& in) {
  std::vector<double> kt, kq, thrust, torque;
  if (!(in.f64(rotation_angle_rad_) && in.boolean(lag_initialised_) && in.f64_vector(kt) && in.f64_vector(kq) &&
        in.f64_vector(thrust) && in.f64_vector(torque)))
    return Status::data_loss("checkpoint: the blade-resolved propeller's state is truncated");
  if (kt.size() != lagged_kt_.size() || kq.size() != lagged_kq_.size() || thrust.size() != blade_thrust_n_.size() ||
      torque.size() != blade_torque_nm_.size())
    return Status::data_loss("checkpoint: the blade-resolved propeller's state has " + std::to_string(kt.size()) +
                             " strips, this case " + std::to_string(lagged_kt_.size()));
  lagged_kt_ = std::move(kt);
  lagged_kq_ = std::move(kq);
  blade_thrust_n_ = std::move(thrust);
  blade_torque_nm_ = std::move(torque);
  return Status::ok();
}

}  // namespace seaprop
