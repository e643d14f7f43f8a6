// Savitzky–Golay smoothing (Savitzky & Golay 1964): each output sample is
// the value at that sample of the least-squares polynomial of degree `order`
// through the `window` samples around it. In the interior this is a
// convolution with fixed weights (the centre row of the window's hat matrix
// H = V (VᵀV)⁻¹ Vᵀ, V the Vandermonde matrix of the window offsets); within
// half a window of either end the first/last full window's polynomial is
// evaluated at the edge samples ("fit at edges": the rows of H off centre),
// so no padding is invented and a polynomial of degree ≤ order is preserved
// everywhere.
//
// The thesis (Section 6.3.2) filters thrust and torque with a window of 1/20
// of the encounter period; savitzky_golay_preset gives that window.
//
// Usage:
//   auto sg = savitzky_golay_preset(encounter_period_s, dt_s);
//   auto smooth = savitzky_golay_smooth(thrust_N, sg->window_samples, sg->order);
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <vector>

#include "engine/common/status.h"

namespace seaprop {

// window × window hat matrix: row i holds the weights giving the fitted
// value at sample i of the window. Errors (kInvalidArgument): window even
// or < 3, order ≥ window.
Result<Eigen::MatrixXd> savitzky_golay_projection(std::size_t window, std::size_t order);

// The interior convolution weights (centre row of the hat matrix); for
// window 5, order 2: (−3, 12, 17, 12, −3)/35. Errors as above.
Result<std::vector<double>> savitzky_golay_coefficients(std::size_t window, std::size_t order);

// Smoothed series, same length as `values`. Errors as above, plus fewer
// samples than the window, or a non-finite sample.
Result<std::vector<double>> savitzky_golay_smooth(const std::vector<double>& values, std::size_t window,
                                                  std::size_t order);

struct SavitzkyGolayWindow {
  std::size_t window_samples = 0;
  std::size_t order = 0;
};

// The thesis's preset: window = the odd number of samples nearest to
// fraction · period / Δt (fraction = 1/20 of the encounter period, thesis
// Section 6.3.2), but at least the smallest odd number ≥ order + 2 (a
// window of order + 1 samples would reproduce the data). The thesis does
// not state the polynomial order; 2 is our default. Errors
// (kInvalidArgument): period, Δt or fraction not positive and finite.
inline constexpr double kThesisWindowFraction = 1.0 / 20.0;
Result<SavitzkyGolayWindow> savitzky_golay_preset(double period_s, double dt_s, std::size_t order = 2,
                                                  double fraction = kThesisWindowFraction);

}  // namespace seaprop
