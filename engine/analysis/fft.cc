#include "engine/analysis/fft.h"

#include <cmath>
#include <cstdint>
#include <utility>

#include "engine/common/constants.h"

namespace seaprop {
namespace {

using Complex = std::complex<double>;

bool is_power_of_two(std::size_t n) { return n != 0 && (n & (n - 1)) == 0; }

// In-place iterative radix-2 transform; sign −1 forward, +1 backward (unscaled).
void radix2(std::vector<Complex>& a, int sign) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {  // bit-reversal permutation
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  std::vector<Complex> twiddle(n / 2);
  for (std::size_t k = 0; k < n / 2; ++k)
    twiddle[k] = std::polar(1.0, sign * kTwoPi * static_cast<double>(k) / static_cast<double>(n));
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::size_t stride = n / len;
    for (std::size_t start = 0; start < n; start += len) {
      for (std::size_t k = 0; k < len / 2; ++k) {
        const Complex u = a[start + k];
        const Complex v = a[start + k + len / 2] * twiddle[k * stride];
        a[start + k] = u + v;
        a[start + k + len / 2] = u - v;
      }
    }
  }
}

// Bluestein: kn = (k² + n² − (k−n)²)/2 turns the DFT into a convolution with
// the chirp c_n = e^{sign·iπ n²/N}, done by power-of-two transforms.
void bluestein(std::vector<Complex>& x, int sign) {
  const std::size_t n = x.size();
  std::vector<Complex> chirp(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t sq = (static_cast<std::uint64_t>(i) * i) % (2 * static_cast<std::uint64_t>(n));
    chirp[i] = std::polar(1.0, sign * kPi * static_cast<double>(sq) / static_cast<double>(n));
  }
  const std::size_t m = next_power_of_two(2 * n - 1);
  std::vector<Complex> a(m), b(m);
  for (std::size_t i = 0; i < n; ++i) a[i] = x[i] * chirp[i];
  b[0] = std::conj(chirp[0]);
  for (std::size_t i = 1; i < n; ++i) b[i] = b[m - i] = std::conj(chirp[i]);
  radix2(a, -1);
  radix2(b, -1);
  for (std::size_t i = 0; i < m; ++i) a[i] *= b[i];
  radix2(a, +1);
  const double scale = 1.0 / static_cast<double>(m);
  for (std::size_t k = 0; k < n; ++k) x[k] = chirp[k] * a[k] * scale;
}

void transform(std::vector<Complex>& x, int sign) {
  if (x.size() <= 1) return;
  if (is_power_of_two(x.size())) {
    radix2(x, sign);
  } else {
    bluestein(x, sign);
  }
}

}  // namespace

std::vector<Complex> fft(std::vector<Complex> x) {
  transform(x, -1);
  return x;
}

std::vector<Complex> inverse_fft(std::vector<Complex> x) {
  transform(x, +1);
  const double scale = x.empty() ? 1.0 : 1.0 / static_cast<double>(x.size());
  for (Complex& v : x) v *= scale;
  return x;
}

std::vector<Complex> real_fft(const std::vector<double>& x) {
  std::vector<Complex> c(x.begin(), x.end());
  c = fft(std::move(c));
  c.resize(x.empty() ? 0 : x.size() / 2 + 1);
  return c;
}

std::size_t next_power_of_two(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

std::vector<double> zero_padded(const std::vector<double>& x, std::size_t n) {
  std::vector<double> out = x;
  if (n > out.size()) out.resize(n, 0.0);
  return out;
}

}  // namespace seaprop
