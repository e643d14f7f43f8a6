#include "engine/waves/linear_wave_field.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace seaprop {

LinearWaveField::LinearWaveField(std::vector<WaveComponent> components, double ship_speed_mps,
                                 std::optional<double> depth_m)
    : components_(std::move(components)), ship_speed_mps_(ship_speed_mps), depth_m_(depth_m) {
  omega_e_.reserve(components_.size());
  for (const WaveComponent& c : components_)
    omega_e_.push_back(c.omega_radps + c.wavenumber_radpm * ship_speed_mps_);  // head seas
}

double LinearWaveField::elevation_m(double x_m, double t_s) const {
  double zeta = 0.0;
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const WaveComponent& c = components_[i];
    zeta += c.amplitude_m * std::cos(c.wavenumber_radpm * x_m + omega_e_[i] * t_s + c.phase_rad);
  }
  return zeta;
}

// cosh k(z+h)/sinh kh = (e^{kz} + e^{−k(z+2h)})/(1 − e^{−2kh}), and the sinh
// ratio with a minus sign: the exponential form cannot overflow for large kh.
std::pair<double, double> LinearWaveField::attenuation(std::size_t i, double z_m) const {
  const double k = components_[i].wavenumber_radpm;
  double z = std::min(z_m, 0.0);
  if (!depth_m_) {
    const double e = std::exp(k * z);
    return {e, e};
  }
  const double h = *depth_m_;
  z = std::max(z, -h);
  const double direct = std::exp(k * z);
  const double image = std::exp(-k * (z + 2.0 * h));
  const double denom = -std::expm1(-2.0 * k * h);
  return {(direct + image) / denom, (direct - image) / denom};
}

Eigen::Vector3d LinearWaveField::orbital_velocity_mps(const Eigen::Vector3d& p, double t_s) const {
  double u = 0.0, w = 0.0;
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const WaveComponent& c = components_[i];
    const double theta = c.wavenumber_radpm * p.x() + omega_e_[i] * t_s + c.phase_rad;
    const auto [fu, fw] = attenuation(i, p.z());
    const double a_omega = c.amplitude_m * c.omega_radps;
    u -= a_omega * fu * std::cos(theta);
    w -= a_omega * fw * std::sin(theta);
  }
  return {u, 0.0, w};
}

void LinearWaveField::orbital_velocities_along_line(const Eigen::Vector3d& start, const Eigen::Vector3d& step,
                                                   std::size_t count, double t_s, Eigen::Vector3d* out) const {
  if (count == 0) return;
  const double last_z = start.z() + static_cast<double>(count - 1) * step.z();
  if (depth_m_ || start.z() > 0.0 || last_z > 0.0) {  // finite depth or the waterline's clamp: point by point
    for (std::size_t j = 0; j < count; ++j) out[j] = orbital_velocity_mps(start + static_cast<double>(j) * step, t_s);
    return;
  }
  for (std::size_t j = 0; j < count; ++j) out[j] = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const WaveComponent& c = components_[i];
    const double k = c.wavenumber_radpm;
    const double theta = k * start.x() + omega_e_[i] * t_s + c.phase_rad;
    // (u, w) of the component at the current point, and the factor e^{k(Δz + i Δx)} = (a_re, a_im) to the next.
    const double magnitude = -c.amplitude_m * c.omega_radps * std::exp(k * start.z());
    double u = magnitude * std::cos(theta), w = magnitude * std::sin(theta);
    const double growth = std::exp(k * step.z());
    const double a_re = growth * std::cos(k * step.x()), a_im = growth * std::sin(k * step.x());
    for (std::size_t j = 0; j < count; ++j) {
      out[j].x() += u;
      out[j].z() += w;
      const double next_u = u * a_re - w * a_im;
      w = u * a_im + w * a_re;
      u = next_u;
    }
  }
}

Result<WeightedMeanOrbitalVelocity> WeightedMeanOrbitalVelocity::create(
    const LinearWaveField& field, const std::vector<Eigen::Vector3d>& points,
    const std::vector<double>& weights) {
  char buf[160];
  if (points.empty() || points.size() != weights.size()) {
    std::snprintf(buf, sizeof buf, "weighted mean orbital velocity: %zu points, %zu weights; need equal, >= 1",
                  points.size(), weights.size());
    return Status::invalid_argument(buf);
  }
  double total = 0.0;
  for (std::size_t j = 0; j < weights.size(); ++j) {
    if (!std::isfinite(weights[j]) || weights[j] < 0.0) {
      std::snprintf(buf, sizeof buf, "weighted mean orbital velocity: weights[%zu] = %.6g; must be finite, >= 0",
                    j, weights[j]);
      return Status::invalid_argument(buf);
    }
    total += weights[j];
  }
  if (!(total > 0.0)) return Status::invalid_argument("weighted mean orbital velocity: weights sum to zero");
  std::vector<Term> terms;
  const auto& comps = field.components();
  for (std::size_t i = 0; i < comps.size(); ++i) {
    Term t{0, 0, 0, 0, field.encounter_frequency_radps(i), comps[i].phase_rad, comps[i].wavenumber_radpm};
    for (std::size_t j = 0; j < points.size(); ++j) {
      const auto [fu, fw] = field.attenuation(i, points[j].z());
      const double kx = comps[i].wavenumber_radpm * points[j].x();
      const double c = std::cos(kx), s = std::sin(kx);
      t.u_cos += weights[j] * fu * c;
      t.u_sin += weights[j] * fu * s;
      t.w_cos += weights[j] * fw * c;
      t.w_sin += weights[j] * fw * s;
    }
    const double scale = -comps[i].amplitude_m * comps[i].omega_radps / total;
    t.u_cos *= scale;
    t.u_sin *= scale;
    t.w_cos *= scale;
    t.w_sin *= scale;
    terms.push_back(t);
  }
  return WeightedMeanOrbitalVelocity(std::move(terms));
}

Eigen::Vector3d WeightedMeanOrbitalVelocity::mean_velocity_mps(double t_s, double x_offset_m) const {
  double u = 0.0, w = 0.0;
  for (const Term& t : terms_) {
    const double psi = t.omega_e * t_s + t.phase + t.wavenumber * x_offset_m;
    const double cp = std::cos(psi), sp = std::sin(psi);
    u += t.u_cos * cp - t.u_sin * sp;  // cos(kx + ψ)
    w += t.w_sin * cp + t.w_cos * sp;  // sin(kx + ψ)
  }
  return {u, 0.0, w};
}

}  // namespace seaprop
