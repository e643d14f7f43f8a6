#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "server/series/min_max_decimator.h"

namespace seaprop::server {
namespace {

TEST(MinMaxDecimator, KeepsEveryBucketsMinimumAndMaximumWithinTheBudget) {
  // 100 000 samples of a sine plus single-sample spikes; 200 points budget.
  constexpr int kN = 100000;
  MinMaxDecimator dec(2, 100, 0.0, (kN - 1) * 1e-3);
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (int i = 0; i < kN; ++i) {
    const double t = i * 1e-3;
    double v[2] = {std::sin(t), std::cos(3 * t)};
    if (i == 31337) v[0] = 50.0;   // a spike decimation must not lose
    if (i == 77777) v[1] = -40.0;  // a trough
    for (int c = 0; c < 2; ++c) {
      lo[c] = std::min(lo[c], v[c]);
      hi[c] = std::max(hi[c], v[c]);
    }
    dec.add(t, v);
  }
  dec.finish();
  const auto& vals = dec.values();
  const size_t rows = dec.times_s().size();
  EXPECT_LE(rows, 200u);
  EXPECT_GE(rows, 190u);
  for (int c = 0; c < 2; ++c) {
    double got_lo = 1e300, got_hi = -1e300;
    for (size_t r = 0; r < rows; ++r) {
      got_lo = std::min(got_lo, vals[r * 2 + c]);
      got_hi = std::max(got_hi, vals[r * 2 + c]);
    }
    EXPECT_EQ(got_lo, lo[c]);
    EXPECT_EQ(got_hi, hi[c]);
  }
  EXPECT_TRUE(std::is_sorted(dec.times_s().begin(), dec.times_s().end()));
  EXPECT_EQ(dec.rows_in(), kN);
}

TEST(MinMaxDecimator, EmitsTheExtremesInTheOrderTheyOccurred) {
  MinMaxDecimator dec(1, 1, 0.0, 1.0);
  const double t[] = {0.0, 0.25, 0.5, 1.0};
  const double v[] = {0.0, 5.0, -3.0, 1.0};  // max first, then min
  for (int i = 0; i < 4; ++i) dec.add(t[i], &v[i]);
  dec.finish();
  ASSERT_EQ(dec.values().size(), 2u);
  EXPECT_EQ(dec.values()[0], 5.0);
  EXPECT_EQ(dec.values()[1], -3.0);
  EXPECT_EQ(dec.times_s()[0], 0.0);
  EXPECT_EQ(dec.times_s()[1], 1.0);
}

}  // namespace
}  // namespace seaprop::server
