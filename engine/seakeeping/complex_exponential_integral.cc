#include "engine/seakeeping/complex_exponential_integral.h"

#include <cmath>

namespace seaprop {
namespace {

using Complex = std::complex<double>;

constexpr double kEulerGamma = 0.57721566490153286061;
constexpr double kTolerance = 1e-16;
constexpr int kMaxTerms = 500;

// Upper side of the cut for Im w == 0 (either sign of zero), Re w < 0.
Complex upper_side(Complex w) {
  return (w.imag() == 0.0) ? Complex(w.real(), 0.0) : w;
}

// A&S 5.1.11: E1(w) = −γ − ln w − Σ (−w)^n / (n·n!).
Complex e1_series(Complex w) {
  Complex sum(0.0, 0.0);
  Complex term(1.0, 0.0);
  for (int n = 1; n <= kMaxTerms; ++n) {
    term *= -w / static_cast<double>(n);
    const Complex add = term / static_cast<double>(n);
    sum += add;
    if (std::abs(add) <= kTolerance * std::abs(sum)) break;
  }
  return -kEulerGamma - std::log(upper_side(w)) - sum;
}

// A&S 5.1.22 as a continued fraction in the even form
// e^w E1(w) = 1/(w+1− 1²/(w+3− 2²/(w+5− …))), evaluated by modified Lentz.
Complex scaled_e1_continued_fraction(Complex w) {
  constexpr double kTiny = 1e-300;
  Complex b = w + 1.0;
  Complex c = 1.0 / kTiny;
  Complex d = 1.0 / b;
  Complex h = d;
  for (int i = 1; i <= 4 * kMaxTerms; ++i) {
    const double an = -static_cast<double>(i) * i;
    b += 2.0;
    d = 1.0 / (an * d + b);
    c = b + an / c;
    const Complex del = c * d;
    h *= del;
    if (std::abs(del - 1.0) < kTolerance) break;
  }
  return h;
}

// A&S 5.1.51: e^w E1(w) ~ Σ (−1)^n n! / w^(n+1); truncated at its smallest term.
Complex scaled_e1_asymptotic(Complex w) {
  Complex term = 1.0 / w;
  Complex sum = term;
  double last = std::abs(term);
  for (int n = 1; n < kMaxTerms; ++n) {
    const Complex next = -term * static_cast<double>(n) / w;
    const double size = std::abs(next);
    if (size >= last) break;
    term = next;
    sum += term;
    last = size;
    if (size <= kTolerance * std::abs(sum)) break;
  }
  return sum;
}

// The series has no cancellation where |w| + Re w is small (near the negative
// real axis); its largest term grows like e^(|w| + Re w) relative to the result.
bool use_series(Complex w) {
  const double r = std::abs(w);
  return r <= 2.0 || (w.real() < 0.0 && r + w.real() <= 4.0);
}

}  // namespace

std::complex<double> scaled_exponential_integral_e1(std::complex<double> w) {
  if (std::abs(w) > 40.0) return scaled_e1_asymptotic(w);
  if (use_series(w)) return std::exp(w) * e1_series(w);
  return scaled_e1_continued_fraction(w);
}

std::complex<double> exponential_integral_e1(std::complex<double> w) {
  if (std::abs(w) <= 40.0 && use_series(w)) return e1_series(w);
  return std::exp(-w) * scaled_exponential_integral_e1(w);
}

}  // namespace seaprop
