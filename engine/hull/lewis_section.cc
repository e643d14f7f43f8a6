#include "engine/hull/lewis_section.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/common/constants.h"

namespace seaprop {

SigmaRange lewis_sigma_range(double h0) {
  const double lower = 3 * kPi / 32 * (2 - (h0 <= 1 ? h0 : 1 / h0));
  return {lower, kPi / 32 * (10 + h0 + 1 / h0)};
}

Result<LewisSection> lewis_section(double beam_m, double draught_m, double sigma) {
  if (!(beam_m > 0) || !(draught_m > 0) || !std::isfinite(beam_m) || !std::isfinite(draught_m)) {
    return Status::invalid_argument("Lewis section: beam_m = " + std::to_string(beam_m) +
                                    ", draught_m = " + std::to_string(draught_m) + ": both must be finite and > 0");
  }
  if (!(sigma > 0) || !(sigma <= 1)) {
    return Status::invalid_argument("Lewis section: sigma = " + std::to_string(sigma) + ": must be in (0, 1]");
  }
  return fit_lewis_section(beam_m, draught_m, sigma);
}

LewisSection fit_lewis_section(double beam_m, double draught_m, double sigma) {
  LewisSection s;
  s.beam_m = beam_m;
  s.draught_m = draught_m;
  s.sigma_requested = sigma;
  const double h0 = beam_m / (2 * draught_m);
  const SigmaRange range = lewis_sigma_range(h0);
  s.sigma = std::clamp(sigma, range.min, range.max);
  s.clamped = s.sigma != sigma;
  const double r = (h0 - 1) / (h0 + 1), q = 4 * s.sigma / kPi;
  const double c1 = 3 + q + (1 - q) * r * r;
  s.a3 = (-c1 + 3 + std::sqrt(std::max(0.0, 9 - 2 * c1))) / c1;
  s.a1 = r * (s.a3 + 1);
  s.scale_m = beam_m / (2 * (1 + s.a1 + s.a3));
  return s;
}

Eigen::Vector2d LewisSection::point(double theta_rad) const {
  return {scale_m * ((1 + a1) * std::sin(theta_rad) - a3 * std::sin(3 * theta_rad)),
          -scale_m * ((1 - a1) * std::cos(theta_rad) + a3 * std::cos(3 * theta_rad))};
}

std::vector<Eigen::Vector2d> LewisSection::contour(int n) const {
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(n + 1);
  for (int k = 0; k <= n; ++k) pts.push_back(point(0.5 * kPi * k / n));
  pts.front().x() = 0;  // exact keel and waterline points
  pts.back().y() = 0;
  return pts;
}

}  // namespace seaprop
