#include "engine/seakeeping/complex_exponential_integral.h"

#include <cmath>

namespace seaprop {
namespace {

using Complex = std::complex<double>;

constexpr double kEulerGamma = 0.57721566490153286061;
constexpr double kTolerance = 1e-16;
constexpr int kMaxTerms = 500;

// Complex product and quotient in plain real arithmetic: std::complex's
// operators go through the C99 Annex G NaN/inf-recovering helpers
// (__muldc3/__divdc3), which dominate the cost of these loops. The arguments
// here are finite and of moderate size, so the textbook formulas are exact
// enough.
inline Complex mul(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}
inline Complex inv(Complex a) {
  const double d = a.real() * a.real() + a.imag() * a.imag();
  return {a.real() / d, -a.imag() / d};
}

// Upper side of the cut for Im w == 0 (either sign of zero), Re w < 0.
Complex upper_side(Complex w) { return (w.imag() == 0.0) ? Complex(w.real(), 0.0) : w; }

// A&S 5.1.11: E1(w) = −γ − ln w − Σ (−w)^n / (n·n!).
Complex e1_series(Complex w) {
  Complex sum(0.0, 0.0);
  Complex term(1.0, 0.0);
  const Complex minus_w = -w;
  for (int n = 1; n <= kMaxTerms; ++n) {
    const double inv_n = 1.0 / static_cast<double>(n);
    term = mul(term, minus_w) * inv_n;
    const Complex add = term * inv_n;
    sum += add;
    if (std::norm(add) <= kTolerance * kTolerance * std::norm(sum)) break;
  }
  // ln w by hand: glibc's clog sorts terms for accuracy near |w| = 1 and is
  // several times slower; the plain form loses nothing measurable here.
  const Complex u = upper_side(w);
  const Complex log_w(0.5 * std::log(std::norm(u)), std::atan2(u.imag(), u.real()));
  return -kEulerGamma - log_w - sum;
}

// A&S 5.1.22 as a continued fraction in the even form
// e^w E1(w) = 1/(w+1− 1²/(w+3− 2²/(w+5− …))), evaluated by modified Lentz.
Complex scaled_e1_continued_fraction(Complex w) {
  constexpr double kTiny = 1e-300;
  Complex b = w + 1.0;
  Complex c = 1.0 / kTiny;
  Complex d = inv(b);
  Complex h = d;
  for (int i = 1; i <= 4 * kMaxTerms; ++i) {
    const double an = -static_cast<double>(i) * i;
    b += 2.0;
    d = inv(an * d + b);
    c = b + an * inv(c);
    const Complex del = mul(c, d);
    h = mul(h, del);
    if (std::norm(del - 1.0) < kTolerance * kTolerance) break;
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
  const double r = std::sqrt(std::norm(w));
  return r <= 2.0 || (w.real() < 0.0 && r + w.real() <= 4.0);
}

}  // namespace

std::complex<double> scaled_exponential_integral_e1(std::complex<double> w) {
  if (std::norm(w) > 1600.0) return scaled_e1_asymptotic(w);
  if (use_series(w)) return mul(std::exp(w), e1_series(w));
  return scaled_e1_continued_fraction(w);
}

std::complex<double> exponential_integral_e1(std::complex<double> w) {
  if (std::norm(w) <= 1600.0 && use_series(w)) return e1_series(w);
  return mul(std::exp(-w), scaled_exponential_integral_e1(w));
}

}  // namespace seaprop
