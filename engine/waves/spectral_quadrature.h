// Quadrature helpers for wave-spectrum moments.
//
// Composite 8-point Gauss–Legendre on equal panels: for the smooth,
// exponentially-bounded integrands of spectral moments it converges far faster
// than Simpson's rule, and its cost is fixed and known (8 × panels calls).
#pragma once

#include <functional>

namespace seaprop {

// ∫_a^b f(x) dx with `panels` panels of 8 Gauss–Legendre nodes each.
double gauss_legendre_integral(const std::function<double(double)>& f, double a, double b,
                               int panels);

}  // namespace seaprop
