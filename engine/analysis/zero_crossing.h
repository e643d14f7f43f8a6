// Zero up-crossing wave statistics of a uniformly sampled record (the
// time-domain counterpart of record_statistics' spectral H1/3 = 4√m0 and
// Tz = 2π√(m0/m2); definitions as in IAHR (1989), "List of sea-state
// parameters", J. Waterway, Port, Coastal and Ocean Eng. 115(6)).
//
// The record is taken about its mean (or about zero, see options). An
// up-crossing is a pair x_i < 0 ≤ x_{i+1}; its time is linearly
// interpolated. Each individual wave runs from one up-crossing to the next:
// its period is the time between them and its height crest − trough, the
// extremes of its samples refined by the parabola through the extreme
// sample and its two neighbours (error O((ωΔt)⁴) instead of O((ωΔt)²)).
//   mean zero-crossing period Tz = mean of the individual periods;
//   H1/3 = mean height of the highest third (round(n/3) waves, at least 1);
//   Hmax = largest individual height.
// Partial waves before the first and after the last up-crossing are dropped.
#pragma once

#include <cstddef>
#include <vector>

#include "engine/common/status.h"

namespace seaprop {

struct ZeroCrossingStatistics {
  double reference_level = 0;              // the mean removed (0 if not removed)
  std::vector<double> upcrossing_times_s;  // relative to the first sample
  std::vector<double> periods_s;           // one per wave
  std::vector<double> heights;             // one per wave, same unit as the record
  double mean_period_s = 0;                // Tz
  double significant_height = 0;           // H1/3
  double max_height = 0;                   // Hmax
  std::size_t wave_count() const { return periods_s.size(); }
};

struct ZeroCrossingOptions {
  bool remove_mean = true;
};

// Errors (kInvalidArgument): fewer than 3 samples, Δt not positive and
// finite, a non-finite sample, or fewer than two up-crossings (no whole wave).
Result<ZeroCrossingStatistics> zero_crossing_statistics(const std::vector<double>& values, double dt_s,
                                                        const ZeroCrossingOptions& options = {});

}  // namespace seaprop
