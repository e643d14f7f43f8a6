#include "engine/propeller/pitching_disk_orbital_mean.h"

#include <cmath>
#include <cstdio>

namespace seaprop {
namespace {

constexpr double kLargestSeriesArgument = 0.2;  // q = k ρ |ε|; see the header

}  // namespace

Result<PitchingDiskOrbitalMean> PitchingDiskOrbitalMean::create(const LinearWaveField& field,
                                                                const std::vector<Eigen::Vector3d>& points,
                                                                const std::vector<double>& weights) {
  if (field.depth_m())
    return Status::invalid_argument("pitching disk orbital mean: deep water only (the field has a finite depth)");
  if (points.empty() || points.size() != weights.size()) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "pitching disk orbital mean: %zu points, %zu weights; need equal, >= 1",
                  points.size(), weights.size());
    return Status::invalid_argument(buf);
  }
  double total = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (std::size_t p = 0; p < points.size(); ++p) {
    if (!std::isfinite(weights[p]) || weights[p] < 0)
      return Status::invalid_argument("pitching disk orbital mean: weights[" + std::to_string(p) +
                                      "] must be finite and >= 0");
    total += weights[p];
    centre += weights[p] * points[p];
  }
  if (!(total > 0)) return Status::invalid_argument("pitching disk orbital mean: weights sum to zero");
  PitchingDiskOrbitalMean mean;
  mean.centre_body_m_ = centre / total;
  std::vector<std::complex<double>> offsets;  // ζ_p = d_z + i d_x
  for (const auto& p : points) {
    const Eigen::Vector3d d = p - mean.centre_body_m_;
    offsets.emplace_back(d.z(), d.x());
    mean.largest_offset_m_ = std::max(mean.largest_offset_m_, std::hypot(d.x(), d.z()));
  }
  const auto& components = field.components();
  for (std::size_t j = 0; j < components.size(); ++j) {
    const WaveComponent& c = components[j];
    Term term{};
    term.wavenumber = c.wavenumber_radpm;
    term.omega_e = field.encounter_frequency_radps(j);
    term.phase = c.phase_rad;
    for (std::size_t p = 0; p < points.size(); ++p) {
      const std::complex<double> base = weights[p] * std::exp(c.wavenumber_radpm * offsets[p]);
      std::complex<double> power = 1.0;
      for (int m = 0; m < kSeriesTerms; ++m) {
        term.sums[m] += base * power;
        power *= offsets[p];
      }
    }
    double factorial = 1;
    for (int m = 0; m < kSeriesTerms; ++m) {
      if (m > 0) factorial *= m;
      term.sums[m] *= -c.amplitude_m * c.omega_radps / (total * factorial);
    }
    mean.largest_wavenumber_radpm_ = std::max(mean.largest_wavenumber_radpm_, c.wavenumber_radpm);
    mean.terms_.push_back(term);
  }
  return mean;
}

bool PitchingDiskOrbitalMean::applies(const RigidBodyState& pose) const {
  const Eigen::Quaterniond& q = pose.orientation;
  if (q.x() != 0 || q.z() != 0) return false;  // not a pure rotation about y
  const Eigen::Vector3d centre = pose.to_reference(centre_body_m_);
  if (centre.z() + largest_offset_m_ > 0) return false;  // a point may reach the surface
  const double epsilon = 2.0 * std::abs(q.y());  // |e^{iθ} − 1| = 2 |sin(θ/2)|
  return largest_wavenumber_radpm_ * largest_offset_m_ * epsilon <= kLargestSeriesArgument;
}

Eigen::Vector3d PitchingDiskOrbitalMean::mean_velocity_mps(const RigidBodyState& pose, double t_s) const {
  const Eigen::Quaterniond& q = pose.orientation;
  const double s = q.y() * (q.w() < 0 ? -1.0 : 1.0), w = std::abs(q.w());  // sin(θ/2), cos(θ/2)
  const std::complex<double> epsilon(-2.0 * s * s, 2.0 * w * s);      // e^{iθ} − 1 without cancellation
  const Eigen::Vector3d centre = pose.to_reference(centre_body_m_);
  std::complex<double> velocity = 0.0;  // u + i w
  for (const Term& t : terms_) {
    const std::complex<double> k_epsilon = t.wavenumber * epsilon;
    std::complex<double> series = t.sums[kSeriesTerms - 1];
    for (int m = kSeriesTerms - 2; m >= 0; --m) series = series * k_epsilon + t.sums[m];  // Horner
    const std::complex<double> at_centre =
        std::polar(std::exp(t.wavenumber * centre.z()), t.wavenumber * centre.x() + t.omega_e * t_s + t.phase);
    velocity += at_centre * series;
  }
  return {velocity.real(), 0.0, velocity.imag()};
}

}  // namespace seaprop
