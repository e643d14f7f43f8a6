#include "engine/analysis/fft.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <vector>

#include "engine/common/constants.h"

namespace seaprop {
namespace {

using Complex = std::complex<double>;

// Reference: the O(N²) definition X_k = Σ x_n e^{−2πi kn/N}, with kn reduced
// mod N so the angle stays accurate.
std::vector<Complex> naive_dft(const std::vector<Complex>& x) {
  const std::size_t n = x.size();
  std::vector<Complex> out(n);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < n; ++j)
      out[k] += x[j] * std::polar(1.0, -kTwoPi * static_cast<double>((k * j) % n) / static_cast<double>(n));
  return out;
}

std::vector<Complex> test_signal(std::size_t n) {
  std::vector<Complex> x(n);
  std::uint64_t state = 12345;
  for (auto& v : x) {  // simple LCG: deterministic, irregular values
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double re = static_cast<double>(state >> 40) / 16777216.0 - 0.5;
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    v = {re, static_cast<double>(state >> 40) / 16777216.0 - 0.5};
  }
  return x;
}

TEST(Fft, MatchesNaiveDftForPowerOfTwoAndOtherLengths) {
  for (std::size_t n : {1u, 2u, 3u, 5u, 8u, 12u, 64u, 97u, 100u, 256u, 1000u}) {
    const auto x = test_signal(n);
    const auto fast = fft(x);
    const auto ref = naive_dft(x);
    ASSERT_EQ(fast.size(), n);
    double max_err = 0.0, scale = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      max_err = std::max(max_err, std::abs(fast[k] - ref[k]));
      scale = std::max(scale, std::abs(ref[k]));
    }
    EXPECT_LE(max_err, 1e-12 * std::max(1.0, scale)) << "N = " << n;
  }
}

TEST(Fft, InverseRecoversTheSignal) {
  for (std::size_t n : {16u, 30u}) {
    const auto x = test_signal(n);
    const auto back = inverse_fft(fft(x));
    for (std::size_t i = 0; i < n; ++i) EXPECT_LE(std::abs(back[i] - x[i]), 1e-14);
  }
}

TEST(Fft, RealCosineHasHalfAmplitudeTimesNInItsBin) {
  // a cos(2π k0 n / N) → X_{k0} = a N / 2.
  const std::size_t n = 48, k0 = 5;
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = 0.7 * std::cos(kTwoPi * static_cast<double>(k0 * i) / n);
  const auto spec = real_fft(x);
  ASSERT_EQ(spec.size(), n / 2 + 1);
  EXPECT_NEAR(spec[k0].real(), 0.7 * n / 2, 1e-12);
  EXPECT_NEAR(std::abs(spec[k0 + 1]), 0.0, 1e-12);
}

TEST(Fft, ZeroPaddingHelpers) {
  EXPECT_EQ(next_power_of_two(0), 1u);
  EXPECT_EQ(next_power_of_two(1), 1u);
  EXPECT_EQ(next_power_of_two(1000), 1024u);
  EXPECT_EQ(next_power_of_two(1024), 1024u);
  const auto padded = zero_padded({1.0, 2.0, 3.0}, 4);
  ASSERT_EQ(padded.size(), 4u);
  EXPECT_EQ(padded[3], 0.0);
  EXPECT_TRUE(fft({}).empty());
}

}  // namespace
}  // namespace seaprop
