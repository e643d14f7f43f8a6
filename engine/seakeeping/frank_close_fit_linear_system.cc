#include "engine/seakeeping/frank_close_fit_linear_system.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "engine/seakeeping/plain_complex.h"

namespace seaprop {
namespace {

using Complex = std::complex<double>;

using plain_complex::divide;
using plain_complex::modulus;
using plain_complex::mul;
using plain_complex::mul_conj;

// a_j[i] −= l[i]·f for i in [begin, end): the LU inner loop, two rows per
// step in GCC/Clang vector types (plain SSE2 on x86-64; -O2 does not
// vectorise this loop by itself).
typedef double Pair __attribute__((vector_size(16)));
inline Pair load(const double* p) {
  Pair v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(double* p, Pair v) { std::memcpy(p, &v, sizeof v); }

void eliminate(const double* lr, const double* li, double fr, double fi, double* ar, double* ai, int begin, int end) {
  int i = begin;
  const Pair vr = {fr, fr}, vi = {fi, fi};
  for (; i + 1 < end; i += 2) {
    const Pair l_re = load(lr + i), l_im = load(li + i);
    store(ar + i, load(ar + i) - (l_re * vr - l_im * vi));
    store(ai + i, load(ai + i) - (l_re * vi + l_im * vr));
  }
  for (; i < end; ++i) {
    ar[i] -= lr[i] * fr - li[i] * fi;
    ai[i] -= lr[i] * fi + li[i] * fr;
  }
}

}  // namespace

void DenseComplexLu::factorize(int n, std::vector<double>& re, std::vector<double>& im) {
  n_ = n;
  re_ = &re;
  im_ = &im;
  pivot_.assign(n, 0);
  singular_ = false;
  norm1_ = 0.0;
  for (int j = 0; j < n; ++j) {
    double column = 0.0;
    for (int i = 0; i < n; ++i) column += std::sqrt(re[j * n + i] * re[j * n + i] + im[j * n + i] * im[j * n + i]);
    norm1_ = std::max(norm1_, column);
  }
  for (int k = 0; k < n; ++k) {
    double* rk = &re[k * n];
    double* ik = &im[k * n];
    int p = k;
    double best = -1.0;
    for (int i = k; i < n; ++i) {
      const double score = std::fabs(rk[i]) + std::fabs(ik[i]);
      if (score > best) best = score, p = i;
    }
    pivot_[k] = p;
    if (best == 0.0) {
      singular_ = true;
      continue;
    }
    if (p != k) {
      for (int j = 0; j < n; ++j) {
        std::swap(re[j * n + k], re[j * n + p]);
        std::swap(im[j * n + k], im[j * n + p]);
      }
    }
    const double d = rk[k] * rk[k] + ik[k] * ik[k];
    const double inv_re = rk[k] / d, inv_im = -ik[k] / d;
    for (int i = k + 1; i < n; ++i) {
      const double a = rk[i], b = ik[i];
      rk[i] = a * inv_re - b * inv_im;
      ik[i] = a * inv_im + b * inv_re;
    }
    for (int j = k + 1; j < n; ++j) {
      const double fr = re[j * n + k], fi = im[j * n + k];
      if (fr == 0.0 && fi == 0.0) continue;
      eliminate(rk, ik, fr, fi, &re[j * n], &im[j * n], k + 1, n);
    }
  }
}

void DenseComplexLu::solve(Complex* b) const {
  const std::vector<double>& re = *re_;
  const std::vector<double>& im = *im_;
  const int n = n_;
  for (int k = 0; k < n; ++k) std::swap(b[k], b[pivot_[k]]);
  for (int k = 0; k < n; ++k) {  // L y = P b, unit diagonal, by columns
    const Complex bk = b[k];
    for (int i = k + 1; i < n; ++i) b[i] -= mul(Complex(re[k * n + i], im[k * n + i]), bk);
  }
  for (int k = n - 1; k >= 0; --k) {  // U x = y
    b[k] = divide(b[k], Complex(re[k * n + k], im[k * n + k]));
    const Complex bk = b[k];
    for (int i = 0; i < k; ++i) b[i] -= mul(Complex(re[k * n + i], im[k * n + i]), bk);
  }
}

void DenseComplexLu::solve_adjoint(Complex* b) const {
  // P A = L U, so Aᴴ = Uᴴ Lᴴ P: Uᴴ y = b, Lᴴ z = y, x = Pᵀ z.
  const std::vector<double>& re = *re_;
  const std::vector<double>& im = *im_;
  const int n = n_;
  for (int k = 0; k < n; ++k) {  // Uᴴ is lower triangular: row k of Uᴴ is column k of U, conjugated
    Complex sum = b[k];
    for (int i = 0; i < k; ++i) sum -= mul_conj(Complex(re[k * n + i], im[k * n + i]), b[i]);
    b[k] = divide(sum, std::conj(Complex(re[k * n + k], im[k * n + k])));
  }
  for (int k = n - 1; k >= 0; --k) {  // Lᴴ upper triangular, unit diagonal
    Complex sum = b[k];
    for (int i = k + 1; i < n; ++i) sum -= mul_conj(Complex(re[k * n + i], im[k * n + i]), b[i]);
    b[k] = sum;
  }
  for (int k = n - 1; k >= 0; --k) std::swap(b[k], b[pivot_[k]]);
}

double DenseComplexLu::rcond() const {
  if (singular_ || n_ == 0 || norm1_ == 0.0) return 0.0;
  const int n = n_;
  std::vector<Complex> x(n, Complex(1.0 / n, 0.0)), z(n);
  double estimate = 0.0;
  int last_j = -1;
  for (int iteration = 0; iteration < 5; ++iteration) {
    solve(x.data());  // x ← A⁻¹ x
    double norm = 0.0;
    for (const Complex& v : x) norm += modulus(v);
    if (iteration > 0 && norm <= estimate) break;
    estimate = norm;
    for (int i = 0; i < n; ++i) {  // ξ = sign(x)
      const double m = modulus(x[i]);
      z[i] = m > 0.0 ? x[i] / m : Complex(1.0, 0.0);
    }
    solve_adjoint(z.data());
    int j = 0;
    double largest = -1.0;
    for (int i = 0; i < n; ++i) {
      if (modulus(z[i]) > largest) largest = modulus(z[i]), j = i;
    }
    if (j == last_j) break;
    last_j = j;
    std::fill(x.begin(), x.end(), Complex(0.0, 0.0));
    x[j] = 1.0;
  }
  // Higham's second vector guards against the greedy iteration's blind spots.
  for (int i = 0; i < n; ++i) x[i] = ((i % 2) ? -1.0 : 1.0) * (1.0 + static_cast<double>(i) / std::max(1, n - 1));
  solve(x.data());
  double alt = 0.0;
  for (const Complex& v : x) alt += modulus(v);
  estimate = std::max(estimate, 2.0 * alt / (3.0 * n));
  return 1.0 / (norm1_ * estimate);
}

}  // namespace seaprop
