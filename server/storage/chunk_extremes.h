// ChunkExtremes: each channel's minimum and maximum per block of a chunk's
// rows, stored beside the chunk (sample_chunk_extremes, migrations/0007) so
// that a decimated GetSeries reads a block's two extremes instead of its
// rows. A block that lies inside one decimation bucket contributes exactly
// what its rows would have (MinMaxDecimator::add_block); only the blocks a
// bucket edge or the time range cuts are read row by row.
//
// Layout of the blob, little-endian, for block b and channel c (b-major):
//   doubles [2 b], [2 b + 1]                   the block's first and last time
// then, after blocks × 2 doubles,
//   doubles [2 (b C + c)], [2 (b C + c) + 1]   minimum, maximum
// then, after blocks × C × 2 more doubles,
//   uint16  [2 (b C + c)], [2 (b C + c) + 1]   their rows within the block.
// So a block inside one bucket needs no read of the chunk itself.
// The extremes are found as the decimator finds them over a bucket: start
// from the block's first row and replace on a strictly smaller (larger)
// value, so ties keep the first row and a NaN never replaces a number. A
// block whose first value of a channel is NaN has kFirstIsNaN as that
// channel's minimum row: the decimator would keep that NaN only at a bucket's
// start, so such a block is read row by row.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

namespace seaprop::server {

class ChunkExtremes {
 public:
  static constexpr int kBlockRows = 32;  // 1000-row chunks: 32 blocks, 12.8 kB for 20 channels (chunk 168 kB)
  static constexpr uint16_t kFirstIsNaN = 0xffff;

  // Encodes rows' times and rows × channels values (row-major) in blocks
  // of block_rows (1..65535).
  static std::string encode(const double* times_s, const double* values, int64_t rows, int channels,
                            int block_rows = kBlockRows);
  static size_t encoded_bytes(int64_t rows, int channels, int block_rows) {
    return static_cast<size_t>(block_count(rows, block_rows)) * (16 + 20 * static_cast<size_t>(channels));
  }

  // A view of an encoded blob; valid while `data` is.
  ChunkExtremes(const unsigned char* data, size_t bytes, int64_t rows, int channels, int block_rows)
      : data_(data), rows_(rows), channels_(channels), block_rows_(block_rows), blocks_(block_count(rows, block_rows)) {
    valid_ = block_rows > 0 && block_rows < kFirstIsNaN && bytes == encoded_bytes(rows, channels, block_rows);
  }
  // Whether the blob has the size its rows, channels and block size give.
  bool valid() const { return valid_; }

  static int64_t block_count(int64_t rows, int block_rows) {
    return block_rows > 0 ? (rows + block_rows - 1) / block_rows : 0;
  }
  int64_t blocks() const { return blocks_; }
  int block_rows() const { return block_rows_; }
  int64_t block_begin(int64_t b) const { return b * block_rows_; }
  int64_t block_end(int64_t b) const { return std::min<int64_t>(rows_, (b + 1) * block_rows_); }

  double t_first_s(int64_t b) const { return f64(2 * b); }
  double t_last_s(int64_t b) const { return f64(2 * b + 1); }
  double min(int64_t b, int c) const { return f64(2 * blocks_ + 2 * (b * channels_ + c)); }
  double max(int64_t b, int c) const { return f64(2 * blocks_ + 2 * (b * channels_ + c) + 1); }
  uint16_t min_row(int64_t b, int c) const { return u16(2 * (b * channels_ + c)); }
  uint16_t max_row(int64_t b, int c) const { return u16(2 * (b * channels_ + c) + 1); }

 private:
  double f64(int64_t i) const {
    double v;
    std::memcpy(&v, data_ + 8 * i, 8);
    return v;
  }
  uint16_t u16(int64_t i) const {
    uint16_t v;
    std::memcpy(&v, data_ + 16 * blocks_ * (1 + channels_) + 2 * i, 2);
    return v;
  }

  const unsigned char* data_;
  int64_t rows_;
  int channels_;
  int block_rows_;
  int64_t blocks_;
  bool valid_ = false;
};

}  // namespace seaprop::server
