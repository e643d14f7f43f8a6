// Discrete Fourier transform.
//
//   X_k = Σ_{n=0}^{N−1} x_n e^{−2πi kn/N},   inverse: x_n = (1/N) Σ_k X_k e^{+2πi kn/N}.
//
// Any length N: powers of two use an iterative radix-2 Cooley–Tukey
// transform; other lengths use Bluestein's chirp-z algorithm on top of it, so
// every length costs O(N log N) and gives the exact DFT (no implicit padding).
// Twiddle factors are computed directly (no recurrence), so the error grows
// only like log N. Empty input gives empty output.
#pragma once

#include <complex>
#include <cstddef>
#include <vector>

namespace seaprop {

std::vector<std::complex<double>> fft(std::vector<std::complex<double>> x);
std::vector<std::complex<double>> inverse_fft(std::vector<std::complex<double>> x);

// DFT of a real signal: the N/2 + 1 non-negative-frequency bins (k = 0..⌊N/2⌋).
std::vector<std::complex<double>> real_fft(const std::vector<double>& x);

// Smallest power of two ≥ n (1 for n = 0).
std::size_t next_power_of_two(std::size_t n);

// x followed by zeros up to length n (n ≥ x.size(); otherwise x unchanged).
std::vector<double> zero_padded(const std::vector<double>& x, std::size_t n);

}  // namespace seaprop
