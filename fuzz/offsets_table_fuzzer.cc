// Fuzzes the offsets-table mesher (engine/hull/offsets_table.h) as a worker
// meshes a case's motions.geometry.offsets: validate, fair (PCHIP), mesh,
// analyse the topology. Sizes stay within the case validator's bounds (400
// stations × 100 waterlines, engine/case/case_validation_parts.h), which is
// what reaches the mesher: 2..257 stations (one count byte) × 2..100.
//
// Input: byte 0 the station count (2 + b % 399, so at most 257), byte 1 the
// waterline count (2 + b % 99), byte 2 the encoding of the values that follow (bit 0) and
// the mesh options (bit 1):
//   bit 0 clear  one byte per value: the axes rise by b/8 from a start of
//                (b - 128)/4 (b = 0 repeats a value), half-breadths are b/16,
//                with b = 255 a NaN and b = 254 a negative value (the
//                validation's cases);
//   bit 0 set    eight bytes per value, a raw double (any bit pattern);
//   bit 1 clear  the worker's mesh options (faired to >= 161 × 41 points);
//   bit 1 set    no fairing (linear between the offsets): a small table
//                meshes a few quads instead of 160 × 40, so more inputs per
//                second reach the mesher's branches.
// Missing bytes read as 0. A table that meshes and whose values are within
// the validator's bound (|value| <= 1e4 m, case_ranges.h kMaxCoordinateM)
// must give a non-empty mesh with finite vertices; beyond the bound a span
// or a fairing may overflow (half-breadths of 1e300 faired to nothing), and
// no case gets there.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#include "engine/case/case_ranges.h"
#include "engine/hull/offsets_table.h"

namespace {

class Reader {
 public:
  Reader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  double raw_double() {
    unsigned char bytes[8];
    for (unsigned char& b : bytes) b = byte();
    double v;
    std::memcpy(&v, bytes, sizeof v);
    return v;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

std::vector<double> axis(Reader& in, size_t n, bool raw) {
  std::vector<double> out(n);
  for (size_t i = 0; i < n; ++i) {
    const uint8_t b = in.byte();
    if (raw) {
      out[i] = in.raw_double();
    } else {
      out[i] = i == 0 ? (b - 128) / 4.0 : out[i - 1] + b / 8.0;
    }
  }
  return out;
}

double half_breadth(Reader& in, bool raw) {
  if (raw) return in.raw_double();
  const uint8_t b = in.byte();
  if (b == 255) return std::numeric_limits<double>::quiet_NaN();
  if (b == 254) return -0.5;
  return b / 16.0;
}

bool within_validator_bound(const seaprop::OffsetsTable& t) {
  using seaprop::case_ranges::kMaxCoordinateM;
  for (const std::vector<double>* values : {&t.station_x_m, &t.waterline_z_m, &t.half_breadth_m}) {
    for (double v : *values) {
      if (!(std::abs(v) <= kMaxCoordinateM)) return false;
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Reader in(data, size);
  const size_t stations = 2 + in.byte() % 399, waterlines = 2 + in.byte() % 99;
  const uint8_t encoding = in.byte();
  const bool raw = (encoding & 1) != 0;
  seaprop::OffsetsMeshOptions options;
  if ((encoding & 2) != 0) options = {.min_mesh_stations = 0, .min_mesh_waterlines = 0};
  seaprop::OffsetsTable table;
  table.station_x_m = axis(in, stations, raw);
  table.waterline_z_m = axis(in, waterlines, raw);
  table.half_breadth_m.resize(stations * waterlines);
  for (double& y : table.half_breadth_m) y = half_breadth(in, raw);
  const seaprop::Result<seaprop::OffsetsHullMesh> hull = seaprop::mesh_offsets_table(table, options);
  if (!hull.is_ok() || !within_validator_bound(table)) return 0;
  if (hull->mesh.triangle_count() == 0) std::abort();
  for (const Eigen::Vector3d& p : hull->mesh.vertices) {
    if (!p.allFinite()) std::abort();
  }
  return 0;
}
