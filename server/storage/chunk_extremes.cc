#include "server/storage/chunk_extremes.h"

#include <cmath>
#include <vector>

namespace seaprop::server {

std::string ChunkExtremes::encode(const double* times_s, const double* values, int64_t rows, int channels,
                                  int block_rows) {
  const int64_t blocks = block_count(rows, block_rows);
  std::vector<double> times(static_cast<size_t>(2 * blocks));
  std::vector<double> extremes(static_cast<size_t>(2 * blocks * channels));
  std::vector<uint16_t> at(extremes.size());
  for (int64_t b = 0; b < blocks; ++b) {
    const int64_t begin = b * block_rows, end = std::min<int64_t>(rows, begin + block_rows);
    times[2 * b] = times_s[begin];
    times[2 * b + 1] = times_s[end - 1];
    for (int c = 0; c < channels; ++c) {
      const size_t e = static_cast<size_t>(2 * (b * channels + c));
      double lo = values[begin * channels + c], hi = lo;
      uint16_t lo_at = 0, hi_at = 0;
      for (int64_t r = begin + 1; r < end; ++r) {
        const double v = values[r * channels + c];
        if (v < lo) lo = v, lo_at = static_cast<uint16_t>(r - begin);
        if (v > hi) hi = v, hi_at = static_cast<uint16_t>(r - begin);
      }
      if (std::isnan(values[begin * channels + c])) lo_at = kFirstIsNaN;
      extremes[e] = lo;
      extremes[e + 1] = hi;
      at[e] = lo_at;
      at[e + 1] = hi_at;
    }
  }
  std::string out(8 * (times.size() + extremes.size()) + 2 * at.size(), '\0');
  std::memcpy(out.data(), times.data(), 8 * times.size());
  std::memcpy(out.data() + 8 * times.size(), extremes.data(), 8 * extremes.size());
  std::memcpy(out.data() + 8 * (times.size() + extremes.size()), at.data(), 2 * at.size());
  return out;
}

}  // namespace seaprop::server
