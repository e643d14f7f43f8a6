#include "engine/analysis/savitzky_golay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/analysis/series_checks.h"

namespace seaprop {
namespace {

Status check_filter(std::size_t window, std::size_t order) {
  char buf[200];
  if (window < 3 || window % 2 == 0) {
    std::snprintf(buf, sizeof buf, "Savitzky-Golay: window = %zu samples; must be odd and at least 3", window);
    return Status::invalid_argument(buf);
  }
  if (order >= window) {
    std::snprintf(buf, sizeof buf, "Savitzky-Golay: order = %zu; must be below the window (%zu samples)", order,
                  window);
    return Status::invalid_argument(buf);
  }
  return Status::ok();
}

bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

Result<Eigen::MatrixXd> savitzky_golay_projection(std::size_t window, std::size_t order) {
  RETURN_IF_ERROR(check_filter(window, order));
  const auto w = static_cast<Eigen::Index>(window);
  const auto columns = static_cast<Eigen::Index>(order + 1);
  const double half = static_cast<double>(window / 2);
  // Offsets scaled to [−1, 1] keep the Vandermonde matrix well conditioned;
  // the hat matrix does not depend on the scaling.
  Eigen::MatrixXd v(w, columns);
  for (Eigen::Index i = 0; i < w; ++i) {
    const double x = (static_cast<double>(i) - half) / half;
    double power = 1.0;
    for (Eigen::Index j = 0; j < columns; ++j, power *= x) v(i, j) = power;
  }
  // H = Q Qᵀ with Q the thin orthonormal factor of V (Householder QR).
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(v);
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(w, columns);
  return Eigen::MatrixXd(q * q.transpose());
}

Result<std::vector<double>> savitzky_golay_coefficients(std::size_t window, std::size_t order) {
  ASSIGN_OR_RETURN(auto h, savitzky_golay_projection(window, order));
  const auto centre = static_cast<Eigen::Index>(window / 2);
  std::vector<double> c(window);
  for (std::size_t j = 0; j < window; ++j) c[j] = (h)(centre, static_cast<Eigen::Index>(j));
  return c;
}

Result<std::vector<double>> savitzky_golay_smooth(const std::vector<double>& x, std::size_t window, std::size_t order) {
  ASSIGN_OR_RETURN(auto h, savitzky_golay_projection(window, order));
  RETURN_IF_ERROR(check_min_samples("Savitzky-Golay", x.size(), window));
  RETURN_IF_ERROR(check_finite_samples("Savitzky-Golay", x));
  const std::size_t half = window / 2, n = x.size();
  std::vector<double> y(n);
  // Row `row` of H applied to the window starting at `first`.
  auto fitted = [&](std::size_t first, std::size_t row) {
    double sum = 0.0;
    for (std::size_t j = 0; j < window; ++j)
      sum += (h)(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(j)) * x[first + j];
    return sum;
  };
  for (std::size_t i = 0; i < half; ++i) {
    y[i] = fitted(0, i);
    y[n - 1 - i] = fitted(n - window, window - 1 - i);
  }
  for (std::size_t i = half; i + half < n; ++i) y[i] = fitted(i - half, half);
  return y;
}

Result<SavitzkyGolayWindow> savitzky_golay_preset(double period_s, double dt_s, std::size_t order, double fraction) {
  char buf[200];
  if (!positive_finite(period_s) || !positive_finite(dt_s) || !positive_finite(fraction)) {
    std::snprintf(buf, sizeof buf,
                  "Savitzky-Golay preset: period_s = %.6g, dt_s = %.6g, fraction = %.6g; all must be positive and "
                  "finite",
                  period_s, dt_s, fraction);
    return Status::invalid_argument(buf);
  }
  const double samples = fraction * period_s / dt_s;
  // Nearest odd integer 2m + 1 to `samples`.
  const double m = std::max(0.0, std::round((samples - 1.0) / 2.0));
  std::size_t window = 2 * static_cast<std::size_t>(m) + 1;
  const std::size_t minimum = (order + 2) % 2 == 1 ? order + 2 : order + 3;
  if (window < minimum) window = minimum;
  return SavitzkyGolayWindow{window, order};
}

}  // namespace seaprop
