// Deep-water 2-D pulsating source (docs/reference_formulas.md "2-D pulsating
// source (Frank close-fit)"; Wehausen & Laitone 1960 §13; Frank 1967).
//
// Time factor e^(−iωt), ν = ω²/g, y horizontal, z up, fluid z < 0; field point
// (y, z), source point (η, ζ), Y = y − η, Z = z + ζ, r = |(y − η, z − ζ)|,
// r1 = |(Y, Z)| (distance to the image above the free surface):
//
//   G = ln r − ln r1 − 2·PV∫₀^∞ e^(kZ) cos kY/(k − ν) dk − 2πi e^(νZ) cos νY
//
// with PV∫ = Re C, C = e^w (E1(w) + iπ), w = ν(Z + i|Y|). G satisfies
// Laplace's equation, ∂G/∂z = νG on z = 0 and radiates outgoing waves:
// G → −2πi e^(νZ) e^(iν|Y|) as |Y| → ∞.
//
// The close-fit method integrates ln r and ln r1 over panels analytically and
// only the regular part G − ln r − ln r1 by quadrature: near the waterline the
// wave integral behaves like +2 ln r1, which is split off this way.
#pragma once

#include <cmath>
#include <complex>
#include <limits>

#include "engine/common/constants.h"
#include "engine/seakeeping/complex_exponential_integral.h"

namespace seaprop {

// A potential value and its gradient with respect to the FIELD point.
struct SourceInfluence {
  std::complex<double> potential;
  std::complex<double> d_dy;
  std::complex<double> d_dz;
};

// G and ∇G. Contract: ν > 0, z ≤ 0, ζ ≤ 0, (y, z) ≠ (η, ζ), r1 > 0.
SourceInfluence pulsating_source(double y_m, double z_m, double eta_m, double zeta_m, double nu_radpm);

// G − ln r − ln r1 = −2·PV∫ − 2 ln r1 − 2πi e^(νZ) cos νY and its gradient.
// Finite as r1 → 0 (limit 2γ + 2 ln ν); its gradient grows only like ln r1.
// Contract: ν > 0, Z ≤ 0; r1 = 0 returns the limit value with zero gradient.
SourceInfluence pulsating_source_regular_part(double y_m, double z_m, double eta_m, double zeta_m, double nu_radpm);

// The frequency-independent geometry of one (field, source) pair for the
// tabulated evaluation below: w = ν r1 e^(iθ), θ = arg(Z + i|Y|).
struct SourcePairGeometry {
  double log_r1 = 0.0;  // −∞ when the field point is the source's image
  double sign_y = 1.0;  // sign of Y = y − η (Q and ∂/∂y are odd in Y)
  ScaledE1PlusLogTable::Argument argument;
};

SourcePairGeometry source_pair_geometry(double y_m, double z_m, double eta_m, double zeta_m);

// pulsating_source_regular_part from the pair's geometry, with
// C = e^w(E1(w) + iπ) = H(w) − ln w + iπe^w and H from ScaledE1PlusLogTable:
//   G_reg = −2 Re H + 2 ln ν + 2π Im e^w − 2πi Re e^w,
//   ∂G_reg/∂z = −2ν Re C − 2πiν Re e^w,  ∂G_reg/∂y = sign(Y)(2ν Im C + 2πiν Im e^w).
// The caller supplies ln ν and e^w = e^(νZ) e^(iν|Y|): the latter factorises
// into a field-point and a source-point factor, so the close-fit assembly
// gets it by one complex product instead of exp, sin and cos per pair.
// Agrees with the direct evaluation to ~1e-9 (pulsating_source_test).
// (always_inline: it sits in the close-fit assembly's inner loop, where GCC at -O2
// otherwise keeps it out of line and the call costs a fifth of a solve.)
[[gnu::always_inline]] inline SourceInfluence pulsating_source_regular_part(
    const SourcePairGeometry& pair, double nu_radpm, double log_nu, std::complex<double> e_w,
    const ScaledE1PlusLogTable& table = ScaledE1PlusLogTable::instance()) {
  if (pair.log_r1 == -std::numeric_limits<double>::infinity()) {
    return {std::complex<double>(2.0 * kEulerGamma + 2.0 * log_nu, -2.0 * kPi), 0.0, 0.0};
  }
  const double s = log_nu + pair.log_r1;
  const std::complex<double> h = table.evaluate(s, pair.argument);
  const double p = h.real() - s - kPi * e_w.imag();
  const double q_abs = h.imag() - pair.argument.theta + kPi * e_w.real();
  const double wave = 2.0 * kPi * nu_radpm;
  SourceInfluence out;
  out.potential = {-2.0 * h.real() + 2.0 * log_nu + 2.0 * kPi * e_w.imag(), -2.0 * kPi * e_w.real()};
  out.d_dy = {pair.sign_y * 2.0 * nu_radpm * q_abs, pair.sign_y * wave * e_w.imag()};
  out.d_dz = {-2.0 * nu_radpm * p, -wave * e_w.real()};
  return out;
}

}  // namespace seaprop
