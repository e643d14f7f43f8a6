// Complex arithmetic in plain real operations for the seakeeping kernels:
// std::complex's operators go through the C99 Annex G NaN/inf-recovering
// helpers (__muldc3/__divdc3), which dominate the cost of the exponential
// integral and close-fit loops. Their arguments are finite and of moderate
// size, so the textbook formulas are exact enough.
#pragma once

#include <cmath>
#include <complex>

namespace seaprop::plain_complex {

using Complex = std::complex<double>;

inline Complex mul(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}
inline Complex mul_conj(Complex a, Complex b) {  // conj(a)·b
  return {a.real() * b.real() + a.imag() * b.imag(), a.real() * b.imag() - a.imag() * b.real()};
}
inline Complex inv(Complex a) {
  const double d = a.real() * a.real() + a.imag() * a.imag();
  return {a.real() / d, -a.imag() / d};
}
inline Complex divide(Complex a, Complex b) {
  const double d = b.real() * b.real() + b.imag() * b.imag();
  return {(a.real() * b.real() + a.imag() * b.imag()) / d, (a.imag() * b.real() - a.real() * b.imag()) / d};
}
inline double modulus(Complex a) { return std::sqrt(a.real() * a.real() + a.imag() * a.imag()); }

}  // namespace seaprop::plain_complex
