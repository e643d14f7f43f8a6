#include "server/series/min_max_decimator.h"

#include <algorithm>
#include <cmath>

namespace seaprop::server {

MinMaxDecimator::MinMaxDecimator(int channels, int buckets, double t_start_s, double t_end_s)
    : channels_(channels),
      buckets_(std::max(1, buckets)),
      t_start_s_(t_start_s),
      span_s_(t_end_s - t_start_s),
      min_(channels),
      max_(channels),
      min_at_(channels),
      max_at_(channels) {
  times_.reserve(2 * static_cast<size_t>(buckets_));
  values_.reserve(2 * static_cast<size_t>(buckets_) * channels);
}

int MinMaxDecimator::bucket_of(double t_s) const {
  if (!(span_s_ > 0)) return 0;
  const double f = (t_s - t_start_s_) / span_s_ * buckets_;
  return std::clamp(static_cast<int>(std::floor(f)), 0, buckets_ - 1);
}

void MinMaxDecimator::add(double t_s, const double* v) {
  ++rows_in_;
  const int b = bucket_of(t_s);
  if (b != current_) {
    flush();
    current_ = b;
    t_first_ = t_s;
    for (int c = 0; c < channels_; ++c) {
      min_[c] = max_[c] = v[c];
      min_at_[c] = max_at_[c] = 0;
    }
    count_ = 1;
    t_last_ = t_s;
    return;
  }
  for (int c = 0; c < channels_; ++c) {
    // NaN never compares, so a NaN sample never replaces a finite extreme.
    if (v[c] < min_[c]) { min_[c] = v[c]; min_at_[c] = count_; }
    if (v[c] > max_[c]) { max_[c] = v[c]; max_at_[c] = count_; }
  }
  t_last_ = t_s;
  ++count_;
}

void MinMaxDecimator::add_block(double t_first_s, double t_last_s, long rows, const double* min, const double* max,
                                const long* min_row, const long* max_row) {
  rows_in_ += rows;
  const int b = bucket_of(t_first_s);
  if (b != current_) {
    flush();
    current_ = b;
    t_first_ = t_first_s;
    for (int c = 0; c < channels_; ++c) {
      min_[c] = min[c], max_[c] = max[c];
      min_at_[c] = min_row[c], max_at_[c] = max_row[c];
    }
    count_ = rows;
    t_last_ = t_last_s;
    return;
  }
  for (int c = 0; c < channels_; ++c) {
    if (min[c] < min_[c]) { min_[c] = min[c]; min_at_[c] = count_ + min_row[c]; }
    if (max[c] > max_[c]) { max_[c] = max[c]; max_at_[c] = count_ + max_row[c]; }
  }
  t_last_ = t_last_s;
  count_ += rows;
}

void MinMaxDecimator::flush() {
  if (count_ == 0) return;
  if (count_ == 1) {
    times_.push_back(t_first_);
    values_.insert(values_.end(), min_.begin(), min_.end());
  } else {
    times_.push_back(t_first_);
    times_.push_back(t_last_);
    const size_t row0 = values_.size();
    values_.resize(row0 + 2 * static_cast<size_t>(channels_));
    for (int c = 0; c < channels_; ++c) {
      const bool min_first = min_at_[c] <= max_at_[c];
      values_[row0 + c] = min_first ? min_[c] : max_[c];
      values_[row0 + channels_ + c] = min_first ? max_[c] : min_[c];
    }
  }
  count_ = 0;
}

void MinMaxDecimator::finish() { flush(); }

}  // namespace seaprop::server
