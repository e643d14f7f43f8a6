#include "engine/waves/dispersion.h"

#include <cmath>

#include "engine/common/constants.h"

namespace seaprop {
namespace {

// Solves y tanh(y) = x for y = k h > 0, x = ω² h / g > 0.
double solve_kh(double x) {
  // Guo (2002), "Simple and explicit solution of wave dispersion equation",
  // Coastal Engineering 45: y ≈ x (1 − exp(−x^{5/4}))^{−2/5}, error < 0.75 %.
  double y = x * std::pow(1.0 - std::exp(-std::pow(x, 1.25)), -0.4);
  for (int i = 0; i < 50; ++i) {
    const double t = std::tanh(y);
    const double f = y * t - x;
    const double df = t + y * (1.0 - t * t);
    const double step = f / df;
    y -= step;
    if (std::abs(step) <= 1e-15 * y) break;
  }
  return y;
}

}  // namespace

double wavenumber_radpm(double omega_radps, double gravity_mps2, std::optional<double> depth_m) {
  const double k_deep = omega_radps * omega_radps / gravity_mps2;
  if (!depth_m) return k_deep;
  const double h = *depth_m;
  // Beyond kh ≈ 20 tanh(kh) is 1 to machine precision.
  if (k_deep * h > 20.0) return k_deep;
  return solve_kh(k_deep * h) / h;
}

double omega_for_wavenumber_radps(double wavenumber_radpm, double gravity_mps2,
                                  std::optional<double> depth_m) {
  const double gk = gravity_mps2 * wavenumber_radpm;
  if (!depth_m) return std::sqrt(gk);
  return std::sqrt(gk * std::tanh(wavenumber_radpm * *depth_m));
}

double wavelength_for_period_m(double period_s, double gravity_mps2, std::optional<double> depth_m) {
  return kTwoPi / wavenumber_radpm(kTwoPi / period_s, gravity_mps2, depth_m);
}

double period_for_wavelength_s(double wavelength_m, double gravity_mps2, std::optional<double> depth_m) {
  return kTwoPi / omega_for_wavenumber_radps(kTwoPi / wavelength_m, gravity_mps2, depth_m);
}

double phase_speed_mps(double omega_radps, double gravity_mps2, std::optional<double> depth_m) {
  return omega_radps / wavenumber_radpm(omega_radps, gravity_mps2, depth_m);
}

double encounter_frequency_radps(double omega_radps, double wavenumber_radpm,
                                 double ship_speed_mps, double heading_deg) {
  const double heading_rad = heading_deg * kPi / 180.0;
  return omega_radps - wavenumber_radpm * ship_speed_mps * std::cos(heading_rad);
}

}  // namespace seaprop
