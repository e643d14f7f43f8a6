// Binary encoding of simulation state for checkpoints.
//
// Doubles are stored as their IEEE-754 bit patterns (little-endian), so a
// restored state is bit-identical to the saved one. The reader never reads
// past the end: a truncated or corrupt blob gives a DataLoss status.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "engine/common/status.h"

namespace seaprop {

class StateWriter {
 public:
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  void boolean(bool v) { u64(v ? 1 : 0); }
  void text(std::string_view s) {
    u64(s.size());
    bytes_.append(s);
  }
  void f64_vector(const std::vector<double>& v) {
    u64(v.size());
    for (double x : v) f64(x);
  }
  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class StateReader {
 public:
  explicit StateReader(std::string_view bytes) : bytes_(bytes) {}
  bool u64(std::uint64_t& v) {
    if (!need(8)) return false;
    v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[pos_ + i])) << (8 * i);
    pos_ += 8;
    return true;
  }
  bool i64(std::int64_t& v) {
    std::uint64_t u;
    if (!u64(u)) return false;
    v = static_cast<std::int64_t>(u);
    return true;
  }
  bool f64(double& v) {
    std::uint64_t bits;
    if (!u64(bits)) return false;
    std::memcpy(&v, &bits, sizeof v);
    return true;
  }
  bool boolean(bool& v) {
    std::uint64_t u;
    if (!u64(u)) return false;
    v = u != 0;
    return true;
  }
  bool text(std::string& s, std::size_t max_size = 1 << 26) {
    std::uint64_t n;
    if (!u64(n) || n > max_size || !need(n)) return ok_ = false;
    s.assign(bytes_.substr(pos_, n));
    pos_ += n;
    return true;
  }
  bool f64_vector(std::vector<double>& v, std::size_t max_size = 1 << 28) {
    std::uint64_t n;
    if (!u64(n) || n > max_size || !need(8 * n)) return ok_ = false;
    v.resize(n);
    for (auto& x : v) f64(x);
    return true;
  }
  bool ok() const { return ok_; }
  bool at_end() const { return pos_ == bytes_.size(); }

 private:
  bool need(std::size_t n) {
    if (bytes_.size() - pos_ < n) ok_ = false;
    return ok_;
  }
  std::string_view bytes_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace seaprop
