#include "engine/seakeeping/pulsating_source.h"

#include <cmath>

#include "engine/common/constants.h"
#include "engine/seakeeping/complex_exponential_integral.h"

namespace seaprop {
namespace {

using Complex = std::complex<double>;

}  // namespace

SourceInfluence pulsating_source_regular_part(double y_m, double z_m, double eta_m, double zeta_m, double nu_radpm) {
  const double big_y = y_m - eta_m;
  const double big_z = z_m + zeta_m;
  const double r1_sq = big_y * big_y + big_z * big_z;
  if (r1_sq == 0.0) {
    return {Complex(2.0 * kEulerGamma + 2.0 * std::log(nu_radpm), -2.0 * kPi), 0.0, 0.0};
  }
  // C = P + iQ = PV∫ e^(k(Z + i|Y|))/(k − ν) dk (analytic continuation of the
  // real-axis value e^w(−Ei(−w)) into Im w > 0).
  const Complex w(nu_radpm * big_z, nu_radpm * std::fabs(big_y));
  // e^w = decay·(cos ν|Y| + i sin ν|Y|); real arithmetic throughout (the
  // std::complex operators' inf/NaN recovery costs more than the physics).
  const double decay = std::exp(nu_radpm * big_z);
  const double cos_ny = std::cos(nu_radpm * big_y);
  const double sin_ny = std::sin(nu_radpm * big_y);
  const double sin_abs = (big_y < 0.0 ? -1.0 : 1.0) * sin_ny;  // sin ν|Y|
  const Complex scaled = scaled_exponential_integral_e1(w);
  const double p = scaled.real() - kPi * decay * sin_abs;
  const double q_abs = scaled.imag() + kPi * decay * cos_ny;
  const double q = (big_y < 0.0 ? -1.0 : 1.0) * q_abs;  // Q is odd in Y
  const double wave = 2.0 * kPi * decay;
  SourceInfluence out;
  out.potential = Complex(-2.0 * p - std::log(r1_sq), -wave * cos_ny);
  // ∂P/∂Z = −Z/r1² + νP and ∂P/∂Y = −Y/r1² − νQ; the 1/r1 terms cancel against
  // the gradient of −2 ln r1.
  out.d_dy = Complex(2.0 * nu_radpm * q, wave * nu_radpm * sin_ny);
  out.d_dz = Complex(-2.0 * nu_radpm * p, -wave * nu_radpm * cos_ny);
  return out;
}

SourceInfluence pulsating_source(double y_m, double z_m, double eta_m, double zeta_m, double nu_radpm) {
  SourceInfluence out = pulsating_source_regular_part(y_m, z_m, eta_m, zeta_m, nu_radpm);
  const double dy = y_m - eta_m;
  const double dz = z_m - zeta_m;
  const double dz1 = z_m + zeta_m;
  const double r_sq = dy * dy + dz * dz;
  const double r1_sq = dy * dy + dz1 * dz1;
  out.potential += 0.5 * std::log(r_sq) + 0.5 * std::log(r1_sq);
  out.d_dy += dy / r_sq + dy / r1_sq;
  out.d_dz += dz / r_sq + dz1 / r1_sq;
  return out;
}

SourcePairGeometry source_pair_geometry(double y_m, double z_m, double eta_m, double zeta_m) {
  const double big_y = y_m - eta_m;
  const double big_z = z_m + zeta_m;
  SourcePairGeometry pair;
  const double r1 = std::hypot(big_y, big_z);
  pair.log_r1 = (r1 == 0.0) ? -std::numeric_limits<double>::infinity() : std::log(r1);
  pair.sign_y = big_y < 0.0 ? -1.0 : 1.0;
  pair.argument = ScaledE1PlusLogTable::instance().argument(std::atan2(std::fabs(big_y), big_z));
  return pair;
}

}  // namespace seaprop
