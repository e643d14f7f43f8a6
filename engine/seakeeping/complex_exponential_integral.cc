#include "engine/seakeeping/complex_exponential_integral.h"

#include <algorithm>
#include <cmath>

#include "engine/common/constants.h"
#include "engine/seakeeping/plain_complex.h"

namespace seaprop {
namespace {

using Complex = std::complex<double>;

constexpr double kTolerance = 1e-16;
constexpr int kMaxTerms = 500;

using plain_complex::inv;
using plain_complex::mul;

// Upper side of the cut for Im w == 0 (either sign of zero), Re w < 0.
Complex upper_side(Complex w) { return (w.imag() == 0.0) ? Complex(w.real(), 0.0) : w; }

// Σ (−w)^n / (n·n!), n ≥ 1: minus Ein(w) of A&S 5.1.11, E1 = −γ − ln w − this.
Complex ein_series_sum(Complex w) {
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
  return sum;
}

// ln w by hand: glibc's clog sorts terms for accuracy near |w| = 1 and is
// several times slower; the plain form loses nothing measurable here.
Complex log_upper_side(Complex w) {
  const Complex u = upper_side(w);
  return {0.5 * std::log(std::norm(u)), std::atan2(u.imag(), u.real())};
}

// A&S 5.1.11: E1(w) = −γ − ln w − Σ (−w)^n / (n·n!).
Complex e1_series(Complex w) { return -kEulerGamma - log_upper_side(w) - ein_series_sum(w); }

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

// A&S 5.1.51: e^w E1(w) ~ Σ (−1)^n n! / w^(n+1); truncated at its smallest
// term. Sizes are compared squared: std::abs goes through hypot, several
// times the cost of a product.
Complex scaled_e1_asymptotic(Complex w) {
  const Complex inv_w = inv(w);
  Complex term = inv_w;
  Complex sum = term;
  double last_sq = std::norm(term);
  for (int n = 1; n < kMaxTerms; ++n) {
    const Complex next = mul(term, inv_w) * -static_cast<double>(n);
    const double size_sq = std::norm(next);
    if (size_sq >= last_sq) break;
    term = next;
    sum += term;
    last_sq = size_sq;
    if (size_sq <= kTolerance * kTolerance * std::norm(sum)) break;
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

std::complex<double> scaled_e1_plus_log(std::complex<double> w) {
  if (w == Complex(0.0, 0.0)) return -kEulerGamma;
  if (std::norm(w) <= 0.25) {
    // H = e^w(−γ − Σ) + (1 − e^w) ln w: no cancellation of ln w against itself.
    const Complex ew = std::exp(w);
    return mul(ew, -kEulerGamma - ein_series_sum(w)) + mul(1.0 - ew, log_upper_side(w));
  }
  return scaled_exponential_integral_e1(w) + log_upper_side(w);
}

std::complex<double> ScaledE1PlusLogTable::direct(double log_modulus, double theta) {
  if (!(log_modulus > -700.0)) return -kEulerGamma;
  const double r = std::exp(log_modulus);
  // θ = π is the negative real axis, upper side: keep Im w = 0 exactly there.
  const Complex w(r * std::cos(theta), theta >= kPi ? 0.0 : r * std::sin(theta));
  return scaled_e1_plus_log(w);
}

ScaledE1PlusLogTable::ScaledE1PlusLogTable() {
  coefficients_.assign(2 * kTerms * kLogModulusNodes * kArgumentNodes, 0.0);
  const double theta_step = 0.5 * kPi / (kArgumentNodes - 1);
  for (int row = 0; row < kLogModulusNodes; ++row) {
    const double s = kLogModulusMin + row * kLogModulusStep;
    for (int node = 0; node < kArgumentNodes; ++node) {
      const double theta = 0.5 * kPi + node * theta_step;
      const double r = std::exp(s);
      const Complex w(r * std::cos(theta), node == kArgumentNodes - 1 ? 0.0 : r * std::sin(theta));
      // g^(k) = d^k/du^k of e^w E1(w): g′ = w g − 1, g^(k+1) = w Σ C(k,m) g^(m).
      Complex g[kTerms];
      g[0] = scaled_exponential_integral_e1(w);
      g[1] = mul(w, g[0]) - 1.0;
      for (int k = 1; k + 1 < kTerms; ++k) {
        Complex sum = 0.0;
        double binomial = 1.0;
        for (int m = 0; m <= k; ++m) {
          sum += binomial * g[m];
          binomial = binomial * (k - m) / (m + 1);
        }
        g[k + 1] = mul(w, sum);
      }
      // H = g + u: Taylor coefficients H^(k)/k!.
      double* c = &coefficients_[2 * kTerms * (row * kArgumentNodes + node)];
      double factorial = 1.0;
      for (int k = 0; k < kTerms; ++k) {
        if (k > 0) factorial *= k;
        Complex ck = g[k] / factorial;
        if (k == 0) ck += Complex(s, theta);
        if (k == 1) ck += 1.0;
        c[2 * k] = ck.real();
        c[2 * k + 1] = ck.imag();
      }
    }
  }
}

const ScaledE1PlusLogTable& ScaledE1PlusLogTable::instance() {
  static const ScaledE1PlusLogTable table;
  return table;
}

ScaledE1PlusLogTable::Argument ScaledE1PlusLogTable::argument(double theta) const {
  const double theta_step = 0.5 * kPi / (kArgumentNodes - 1);
  Argument a;
  a.theta = std::clamp(theta, 0.5 * kPi, kPi);
  a.node = static_cast<int>(std::lround((a.theta - 0.5 * kPi) / theta_step));
  a.offset = a.theta - (0.5 * kPi + a.node * theta_step);
  return a;
}

}  // namespace seaprop
