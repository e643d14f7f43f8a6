// MinMaxDecimator: reduces a multi-channel series to a point budget while
// keeping every extreme.
//
// The time span [t_start, t_end] is split into `buckets` equal intervals.
// For each non-empty bucket two rows are emitted, at the times of the
// bucket's first and last sample; for each channel the first row holds
// whichever of the bucket's minimum and maximum occurred first and the
// second row the other (a bucket with one sample yields one row). So the
// output has at most 2 * buckets rows, and the minimum and maximum of every
// channel over every bucket (hence over the whole series) are preserved
// exactly. Samples are fed in time order, one row at a time; memory is
// O(channels), not O(samples).
#pragma once

#include <vector>

namespace seaprop::server {

class MinMaxDecimator {
 public:
  MinMaxDecimator(int channels, int buckets, double t_start_s, double t_end_s);

  // One row: time and `channels` values (the selected channels in order).
  void add(double t_s, const double* values);
  // Rows first..last of one bucket (bucket_of(t_first) == bucket_of(t_last))
  // given by their extremes per channel, each found as add() finds them
  // (first row on ties, min_row/max_row within the block) and the first
  // row's values not NaN: the result is the same as adding the rows.
  void add_block(double t_first_s, double t_last_s, long rows, const double* min, const double* max,
                 const long* min_row, const long* max_row);
  // The bucket a sample at t_s goes to.
  int bucket_of(double t_s) const;
  // Flushes the last bucket; times_s / values (row-major) hold the result.
  void finish();

  const std::vector<double>& times_s() const { return times_; }
  const std::vector<double>& values() const { return values_; }
  long rows_in() const { return rows_in_; }

 private:
  void flush();

  int channels_;
  int buckets_;
  double t_start_s_;
  double span_s_;
  int current_ = -1;
  long count_ = 0;     // samples in the current bucket
  long rows_in_ = 0;
  double t_first_ = 0, t_last_ = 0;
  std::vector<double> min_, max_;
  std::vector<long> min_at_, max_at_;
  std::vector<double> times_, values_;
};

}  // namespace seaprop::server
