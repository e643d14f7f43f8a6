#include "engine/analysis/harmonics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "engine/common/constants.h"

namespace seaprop {

SignalStatistics signal_statistics(const std::vector<double>& values) {
  SignalStatistics s;
  s.samples = values.size();
  if (values.empty()) return s;
  double sum = 0;
  s.min = s.max = values.front();
  for (double v : values) {
    sum += v;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  }
  s.mean = sum / values.size();
  double squares = 0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.standard_deviation = std::sqrt(squares / values.size());
  s.peak_to_peak = s.max - s.min;
  return s;
}

Harmonic harmonic_at(const std::vector<double>& times_s, const std::vector<double>& values, double omega) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < values.size(); ++i) {
    const Eigen::Vector3d basis(1.0, std::cos(omega * times_s[i]), std::sin(omega * times_s[i]));
    normal += basis * basis.transpose();
    rhs += basis * values[i];
  }
  const Eigen::Vector3d c = normal.ldlt().solve(rhs);
  // a cos ωt + b sin ωt = A cos(ωt + φ) with A = √(a² + b²), φ = atan2(−b, a).
  return Harmonic{c(0), std::hypot(c(1), c(2)), std::atan2(-c(2), c(1))};
}

double whole_period_window_start(double t_start_s, double t_end_s, double omega) {
  const double period = kTwoPi / omega;
  const double periods = std::floor((t_end_s - t_start_s) / period + 1e-9);
  return t_end_s - periods * period;
}

}  // namespace seaprop
