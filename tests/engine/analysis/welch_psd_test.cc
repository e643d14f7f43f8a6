#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "engine/analysis/welch_psd.h"
#include "engine/common/constants.h"

namespace seaprop {
namespace {

// Gaussian white noise, bit-exact on every platform: uniforms from the top
// 53 bits of std::mt19937_64 (whose output sequence the standard fixes) and
// our own Box–Muller transform.
std::vector<double> white_noise(std::size_t n, double sigma, std::uint64_t seed) {
  std::mt19937_64 bits(seed);
  auto uniform_open = [&] { return (static_cast<double>(bits() >> 11) + 0.5) * 0x1.0p-53; };  // in (0, 1)
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; i += 2) {
    const double radius = sigma * std::sqrt(-2.0 * std::log(uniform_open()));
    const double angle = kTwoPi * uniform_open();
    x[i] = radius * std::cos(angle);
    if (i + 1 < n) x[i + 1] = radius * std::sin(angle);
  }
  return x;
}

double population_variance(const std::vector<double>& x) {
  double mean = 0, sum = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  for (double v : x) sum += (v - mean) * (v - mean);
  return sum / static_cast<double>(x.size());
}

std::vector<double> periodic_hann(std::size_t length) {
  std::vector<double> w(length);
  for (std::size_t n = 0; n < length; ++n) w[n] = 0.5 * (1 - std::cos(kTwoPi * n / static_cast<double>(length)));
  return w;
}

constexpr std::size_t kRecord = 1 << 16, kSegment = 1024;
constexpr double kSigma = 0.7, kDt = 0.05;

TEST(WelchPsd, WhiteNoiseIntegratesToItsVarianceWithinSamplingError) {
  const auto x = white_noise(kRecord, kSigma, 20261213);
  auto psd = welch_psd(x, kDt, {.segment_samples = kSegment, .overlap_fraction = 0.5});
  ASSERT_TRUE(psd.is_ok()) << psd.status().message();
  EXPECT_EQ(psd->segments, (kRecord - kSegment) / (kSegment / 2) + 1);
  // Σ S Δf = Σ_m W_m x_m² (W_m: the summed w² of the segments covering m,
  // over K Σw²): mean σ²(1 − 1/L) (per-segment mean removal), variance
  // 2σ⁴ Σ W_m² for Gaussian samples. Tolerance: 5 standard deviations.
  const auto w = periodic_hann(kSegment);
  double w2 = 0;
  for (double v : w) w2 += v * v;
  std::vector<double> weight(kRecord, 0.0);
  for (std::size_t s = 0; s < psd->segments; ++s)
    for (std::size_t n = 0; n < kSegment; ++n) weight[s * kSegment / 2 + n] += w[n] * w[n] / (psd->segments * w2);
  double sum_w2 = 0;
  for (double v : weight) sum_w2 += v * v;
  const double variance = kSigma * kSigma;
  const double sd = std::sqrt(2 * sum_w2) * variance;
  EXPECT_NEAR(spectral_variance(*psd), variance * (1 - 1.0 / kSegment), 5 * sd) << "sd " << sd;
}

TEST(WelchPsd, WhiteNoiseLevelIsSigmaSquaredDtOverPiPerRadPerSecond) {
  const auto x = white_noise(kRecord, kSigma, 7);
  auto psd = welch_psd(x, kDt, {.segment_samples = kSegment, .overlap_fraction = 0.5});
  ASSERT_TRUE(psd.is_ok());
  // One-sided white level: σ²/(f_s/2) per Hz = σ²Δt/π per rad/s.
  const double level_radps = kSigma * kSigma * kDt / kPi;
  double sum = 0, sum_hz = 0;
  std::size_t bins = 0;
  for (std::size_t k = 2; k < kSegment / 2; ++k, ++bins) {  // skip DC, the bin next to it, and Nyquist
    sum += psd->density_per_radps[k];
    sum_hz += psd->density_per_hz[k];
  }
  // Each bin averages K segments of χ²₂/2 periodograms; 50 %-overlapping Hann
  // segments correlate by ρ² = (Σ w_n w_{n+L/2}/Σ w²)² = 1/9, so the
  // relative variance per bin is (1 + 2/9)/K. Hann bins k, k±1, k±2
  // correlate by (2/3)² and (1/6)², so the mean over M bins has relative
  // variance (1 + 2/9)(1 + 8/9 + 1/18)/(K M). Tolerance: 5 standard deviations.
  const double k = static_cast<double>(psd->segments), m = static_cast<double>(bins);
  const double relative_sd = std::sqrt((1 + 2.0 / 9) * (1 + 8.0 / 9 + 1.0 / 18) / (k * m));
  EXPECT_NEAR(sum / m / level_radps, 1.0, 5 * relative_sd) << "relative sd " << relative_sd;
  EXPECT_NEAR(sum_hz / m, kSigma * kSigma / (0.5 / kDt) * (sum / m / level_radps), 1e-12);
  EXPECT_NEAR(psd->omega_radps[10], kTwoPi * psd->frequency_hz[10], 1e-12);
  EXPECT_NEAR(psd->d_frequency_hz, 1 / (kSegment * kDt), 1e-15);
}

TEST(WelchPsd, OneRectangularSegmentIntegratesExactlyToTheVariance) {
  // Parseval: Σ_k c_k |X_k|²/(N² Δf) Δf = mean square of the detrended record.
  const auto x = white_noise(3000, 1.3, 99);  // a non-power-of-two length
  auto psd = welch_psd(x, 0.1, {.segment_samples = 3000, .window = SpectralWindow::kRectangular});
  ASSERT_TRUE(psd.is_ok());
  EXPECT_EQ(psd->segments, 1u);
  EXPECT_NEAR(spectral_variance(*psd), population_variance(x), 1e-12 * population_variance(x));
  double by_omega = 0;
  for (double s : psd->density_per_radps) by_omega += s * psd->d_omega_radps;
  EXPECT_NEAR(by_omega, population_variance(x), 1e-12 * population_variance(x));
}

TEST(WelchPsd, SinePowerAppearsAtItsFrequencyAndIntegratesToItsVariance) {
  // 1.3 sin(2π f0 t + 0.7), f0 = 37 bins of a 512-sample segment: every
  // Hann segment holds 37 whole cycles, so Σ S Δf = a²/2 exactly (the
  // window's w² has no content at 2·37 bins).
  const std::size_t length = 512;
  const double dt = 0.02, f0 = 37.0 / (length * dt);
  std::vector<double> x(8192);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 1.3 * std::sin(kTwoPi * f0 * i * dt + 0.7);
  auto psd = welch_psd(x, dt, {.segment_samples = length});
  ASSERT_TRUE(psd.is_ok());
  EXPECT_NEAR(spectral_variance(*psd), 1.3 * 1.3 / 2, 1e-12);
  EXPECT_NEAR(spectral_variance(*psd), population_variance(x), 1e-12);
  auto peak = spectral_peak(*psd, 0.1);
  ASSERT_TRUE(peak.is_ok());
  EXPECT_EQ(peak->bin, 37u);
  EXPECT_NEAR(peak->frequency_hz, f0, 1e-12);
  EXPECT_NEAR(peak->omega_radps, kTwoPi * f0, 1e-12);
  // Hann spreads a bin-centred sine over bins 36..38 only, in the ratio 1:4:1
  // of (1/4, 1/2, 1/4)² weights: the centre holds 2/3 of the power.
  EXPECT_NEAR(spectral_variance(*psd, psd->frequency_hz[36], psd->frequency_hz[38]), 0.845, 1e-12);
  EXPECT_NEAR(psd->density_per_hz[37] * psd->d_frequency_hz, 0.845 * 2 / 3, 1e-12);
}

TEST(WelchPsd, RejectsBadOverlapAndShortSegments) {
  const std::vector<double> x(100, 1.0);
  auto overlap = welch_psd(x, 0.1, {.segment_samples = 32, .overlap_fraction = 1.0});
  ASSERT_FALSE(overlap.is_ok());
  EXPECT_NE(overlap.status().message().find("overlap_fraction"), std::string::npos);
  auto segment = welch_psd(x, 0.1, {.segment_samples = 2});
  ASSERT_FALSE(segment.is_ok());
  EXPECT_NE(segment.status().message().find("segment_samples"), std::string::npos);
  auto peak = spectral_peak(*welch_psd(x, 0.1, {.segment_samples = 32}), 100.0);
  ASSERT_FALSE(peak.is_ok());
}

}  // namespace
}  // namespace seaprop
