#include "engine/analysis/wave_reflection.h"

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "engine/common/constants.h"

namespace seaprop {
namespace {

constexpr int kHarmonics = 3;
constexpr double kOmegaSearch = 0.05;  // ± of the nominal ω
constexpr int kGoldenSteps = 40;       // (0.618)^40 × 0.1 ω: far below the fit's own accuracy

Status check_record(const std::vector<double>& t, const std::vector<double>& eta) {
  if (t.size() != eta.size())
    return Status::invalid_argument("wave record: " + std::to_string(t.size()) + " times and " +
                                    std::to_string(eta.size()) + " elevations");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(eta[i]))
      return Status::invalid_argument("wave record: sample " + std::to_string(i) + " is not finite");
    if (i > 0 && t[i] <= t[i - 1])
      return Status::invalid_argument("wave record: times do not increase at sample " + std::to_string(i));
  }
  return Status::ok();
}

struct Window {
  std::size_t first = 0, last = 0;  // [first, last)
};

Window samples_in(const std::vector<double>& t, double t0, double t1) {
  Window w;
  while (w.first < t.size() && t[w.first] < t0) ++w.first;
  w.last = w.first;
  while (w.last < t.size() && t[w.last] <= t1) ++w.last;
  return w;
}

// Least squares on {1, cos nωt, sin nωt}, n = 1..harmonics: the
// coefficients (mean, a1, b1, a2, b2, ...) and the rms residual.
std::pair<Eigen::VectorXd, double> harmonic_fit(const std::vector<double>& t, const std::vector<double>& eta,
                                                Window w, double omega, int harmonics) {
  const int n = static_cast<int>(w.last - w.first), m = 1 + 2 * harmonics;
  Eigen::MatrixXd basis(n, m);
  Eigen::VectorXd values(n);
  for (int i = 0; i < n; ++i) {
    const double ti = t[w.first + i];
    basis(i, 0) = 1.0;
    for (int h = 1; h <= harmonics; ++h) {
      basis(i, 2 * h - 1) = std::cos(h * omega * ti);
      basis(i, 2 * h) = std::sin(h * omega * ti);
    }
    values(i) = eta[w.first + i];
  }
  Eigen::VectorXd c = basis.colPivHouseholderQr().solve(values);
  return {c, std::sqrt((basis * c - values).squaredNorm() / n)};
}

}  // namespace

Result<WaveHarmonics> fit_wave_harmonics(const std::vector<double>& t, const std::vector<double>& eta,
                                         double nominal_omega, double t0, double t1) {
  RETURN_IF_ERROR(check_record(t, eta));
  if (!(nominal_omega > 0) || !std::isfinite(nominal_omega))
    return Status::invalid_argument("wave record: the nominal frequency must be positive");
  const double period = kTwoPi / nominal_omega;
  if (!t.empty()) t1 = std::min(t1, t.back());
  const int periods = static_cast<int>(std::floor((t1 - t0) / period + 1e-9));
  if (periods < 2)
    return Status::invalid_argument("wave record: the window " + std::to_string(t0) + " - " + std::to_string(t1) +
                                    " s holds fewer than 2 wave periods of " + std::to_string(period) + " s");
  WaveHarmonics out;
  out.periods = periods;
  out.window_end_s = t1;
  out.window_start_s = t1 - periods * period;
  const Window w = samples_in(t, out.window_start_s, out.window_end_s);
  out.samples = w.last - w.first;
  if (out.samples < static_cast<std::size_t>(8 * periods))
    return Status::invalid_argument("wave record: " + std::to_string(out.samples) + " samples over " +
                                    std::to_string(periods) + " periods, fewer than 8 per period");
  // Golden-section search of the residual over ω.
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = (1.0 - kOmegaSearch) * nominal_omega, hi = (1.0 + kOmegaSearch) * nominal_omega;
  auto residual = [&](double omega) { return harmonic_fit(t, eta, w, omega, kHarmonics).second; };
  double a = hi - ratio * (hi - lo), b = lo + ratio * (hi - lo), fa = residual(a), fb = residual(b);
  for (int i = 0; i < kGoldenSteps; ++i) {
    if (fa < fb) {
      hi = b, b = a, fb = fa;
      a = hi - ratio * (hi - lo), fa = residual(a);
    } else {
      lo = a, a = b, fa = fb;
      b = lo + ratio * (hi - lo), fb = residual(b);
    }
  }
  out.omega_radps = 0.5 * (lo + hi);
  out.period_s = kTwoPi / out.omega_radps;
  const auto [c, rms] = harmonic_fit(t, eta, w, out.omega_radps, kHarmonics);
  out.mean_m = c(0);
  out.first_amplitude_m = std::hypot(c(1), c(2));
  out.second_amplitude_m = std::hypot(c(3), c(4));
  out.first_complex = {c(1), -c(2)};
  out.rms_residual_m = rms;
  return out;
}

Result<std::complex<double>> first_harmonic_at(const std::vector<double>& t, const std::vector<double>& eta,
                                               double omega, double t0, double t1) {
  RETURN_IF_ERROR(check_record(t, eta));
  const Window w = samples_in(t, t0, t1);
  if (w.last - w.first < 8)
    return Status::invalid_argument("wave record: fewer than 8 samples in " + std::to_string(t0) + " - " +
                                    std::to_string(t1) + " s");
  const auto [c, rms] = harmonic_fit(t, eta, w, omega, 1);
  return std::complex<double>(c(1), -c(2));
}

Result<ReflectionEstimate> separate_incident_reflected(const std::vector<double>& x,
                                                       const std::vector<std::complex<double>>& z, double k) {
  if (x.size() != z.size() || x.size() < 3)
    return Status::invalid_argument("reflection: needs 3 or more gauges with one first harmonic each (" +
                                    std::to_string(x.size()) + " positions, " + std::to_string(z.size()) +
                                    " harmonics)");
  if (!(k > 0)) return Status::invalid_argument("reflection: the wavenumber must be positive");
  const int n = static_cast<int>(x.size());
  Eigen::MatrixXcd basis(n, 2);
  Eigen::VectorXcd values(n);
  for (int p = 0; p < n; ++p) {
    basis(p, 0) = std::polar(1.0, -k * x[p]);
    basis(p, 1) = std::polar(1.0, k * x[p]);
    values(p) = z[p];
  }
  // Singular when every gauge pair is a multiple of λ/2 apart (the two waves
  // are then indistinguishable at the gauges).
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(basis, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& sv = svd.singularValues();
  if (sv(1) < 1e-6 * sv(0))
    return Status::invalid_argument("reflection: the gauges cannot separate the two waves (spacing a multiple of λ/2)");
  const Eigen::Vector2cd ab = svd.solve(values);
  ReflectionEstimate out;
  out.incident_amplitude_m = std::abs(ab(0));
  out.reflected_amplitude_m = std::abs(ab(1));
  out.reflection_coefficient = out.reflected_amplitude_m / out.incident_amplitude_m;
  out.wavenumber_radpm = k;
  out.rms_misfit_m = std::sqrt((basis * ab - values).squaredNorm() / n);
  return out;
}

}  // namespace seaprop
