// A recorded time series: every output sample of a run, all channels.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/common/sample_sink.h"

namespace seaprop {

struct Series {
  std::vector<ChannelInfo> channels;
  std::vector<double> times_s;
  std::vector<double> values;  // row-major rows × channels

  std::size_t rows() const { return times_s.size(); }
  std::optional<std::size_t> channel_index(const std::string& name) const {
    for (std::size_t i = 0; i < channels.size(); ++i)
      if (channels[i].name == name) return i;
    return std::nullopt;
  }
  double at(std::size_t row, std::size_t channel) const { return values[row * channels.size() + channel]; }
  // Values of one channel over rows [first, rows()).
  std::vector<double> column(std::size_t channel, std::size_t first_row = 0) const {
    std::vector<double> out;
    out.reserve(rows() - first_row);
    for (std::size_t r = first_row; r < rows(); ++r) out.push_back(at(r, channel));
    return out;
  }
  // First row with t >= t_s (rows() when none).
  std::size_t first_row_at(double t_s) const {
    std::size_t r = 0;
    while (r < rows() && times_s[r] < t_s) ++r;
    return r;
  }
};

}  // namespace seaprop
