// Deep-water 2-D pulsating source (REFERENCE_FORMULAS.md "2-D pulsating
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

#include <complex>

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

}  // namespace seaprop
