#include "engine/hull/stl_reader.h"

#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <optional>

namespace seaprop {
namespace {

constexpr std::size_t kBinaryHeaderBytes = 84;  // 80-byte header + uint32 count
constexpr std::size_t kBinaryFacetBytes = 50;   // normal, 3 vertices, attribute

std::string where(std::string_view source, const std::string& what) { return std::string(source) + ": " + what; }

// Tokenizer over ASCII STL that tracks the line number for messages. It reads
// either a whole text or a stream: `refill` appends the next piece of the
// input to the buffer and returns false when there is no more. Views returned
// by word() are valid until the next call.
class AsciiCursor {
 public:
  using Refill = std::function<bool(std::string&)>;
  explicit AsciiCursor(std::string_view text) : text_(text) {}
  // `start`: the input's first bytes, already read.
  AsciiCursor(std::string start, Refill refill)
      : refill_(std::move(refill)), buffer_(std::move(start)), text_(buffer_) {}

  // Next whitespace-delimited word; empty at end of input.
  std::string_view word() {
    skip_space();
    // A streamed word is cut after kLongestWord bytes: no STL token is that
    // long, so a cut word is an error either way.
    while (text_.size() - pos_ < kLongestWord && refill()) {
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  void skip_line() {
    do {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } while (pos_ == text_.size() && refill());
  }
  bool number(double& out) {
    const std::string_view w = word();
    if (w.empty()) return false;
    const auto [ptr, ec] = std::from_chars(w.data(), w.data() + w.size(), out);
    return ec == std::errc() && ptr == w.data() + w.size() && std::isfinite(out);
  }
  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  int line() const { return line_; }

 private:
  static constexpr std::size_t kLongestWord = 4096;
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  void skip_space() {
    do {
      while (pos_ < text_.size() && is_space(text_[pos_])) {
        if (text_[pos_] == '\n') ++line_;
        ++pos_;
      }
    } while (pos_ == text_.size() && refill());
  }
  // The next piece of a streamed input; the consumed part of the buffer is
  // dropped first, so the buffer stays near two pieces.
  bool refill() {
    if (!refill_) return false;
    if (pos_ > 0 && pos_ >= buffer_.size() / 2) {
      buffer_.erase(0, pos_);
      pos_ = 0;
    }
    const bool more = refill_(buffer_);
    text_ = buffer_;
    return more;
  }
  Refill refill_;
  std::string buffer_;
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

Status expected(std::string_view source, const AsciiCursor& c, std::string_view what, std::string_view got) {
  const std::string found = got.empty() ? "end of file" : "'" + std::string(got.substr(0, 40)) + "'";
  return Status::data_loss(
      where(source, "line " + std::to_string(c.line()) + ": expected " + std::string(what) + ", found " + found));
}

// One facet after its "facet" keyword: normal, outer loop, 3 vertices.
Status parse_ascii_facet(AsciiCursor& c, std::string_view source, TriangleMesh& mesh) {
  std::string_view w = c.word();
  if (w != "normal") return expected(source, c, "'normal'", w);
  double ignored;
  for (int k = 0; k < 3; ++k) {
    if (!c.number(ignored)) return expected(source, c, "a normal component (finite number)", "");
  }
  if ((w = c.word()) != "outer") return expected(source, c, "'outer'", w);
  if ((w = c.word()) != "loop") return expected(source, c, "'loop'", w);
  for (int v = 0; v < 3; ++v) {
    if ((w = c.word()) != "vertex") return expected(source, c, "'vertex'", w);
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) {
      if (!c.number(p[k])) return expected(source, c, "a vertex coordinate (finite number)", "");
    }
    mesh.vertices.push_back(p);
  }
  if ((w = c.word()) != "endloop") return expected(source, c, "'endloop' (a facet has 3 vertices)", w);
  if ((w = c.word()) != "endfacet") return expected(source, c, "'endfacet'", w);
  return Status::ok();
}

// `text_bytes`: the text's (expected) length, for the reservation.
Result<TriangleMesh> parse_ascii(AsciiCursor& c, std::size_t text_bytes, std::string_view source,
                                 const StlReadOptions& options) {
  TriangleMesh mesh;
  // A facet is ≥ ~130 characters in practice: reserving for that many spares
  // the regrowth copies (the unused tail is never touched, so costs nothing).
  mesh.vertices.reserve(3 * std::min(options.max_triangles, text_bytes / 100 + 1));
  int solids = 0;
  while (!c.at_end()) {  // several solids may be concatenated in one file
    std::string_view w = c.word();
    if (w != "solid") return expected(source, c, "'solid'", w);
    c.skip_line();  // the solid's name is free text
    ++solids;
    while (true) {
      w = c.word();
      if (w == "endsolid") {
        c.skip_line();
        break;
      }
      if (w != "facet") return expected(source, c, "'facet' or 'endsolid'", w);
      if (mesh.triangle_count() >= options.max_triangles) {
        return Status::resource_exhausted(
            where(source, "more than max_triangles = " + std::to_string(options.max_triangles) + " facets"));
      }
      RETURN_IF_ERROR(parse_ascii_facet(c, source, mesh));
    }
  }
  if (solids == 0) return Status::data_loss(where(source, "empty ASCII STL (no 'solid')"));
  return mesh;
}

float read_float_le(const unsigned char* p) {
  std::uint32_t bits =
      std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

std::uint64_t binary_count(std::string_view bytes) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data()) + 80;
  return std::uint64_t(p[0]) | std::uint64_t(p[1]) << 8 | std::uint64_t(p[2]) << 16 | std::uint64_t(p[3]) << 24;
}

Result<TriangleMesh> parse_binary(std::string_view bytes, std::string_view source, const StlReadOptions& options) {
  if (bytes.size() < kBinaryHeaderBytes) {
    return Status::data_loss(
        where(source, "binary STL header truncated (" + std::to_string(bytes.size()) + " bytes, need 84)"));
  }
  const std::uint64_t n = binary_count(bytes);
  if (n > options.max_triangles) {
    return Status::resource_exhausted(
        where(source, "header declares " + std::to_string(n) +
                          " facets, more than max_triangles = " + std::to_string(options.max_triangles)));
  }
  const std::uint64_t need = kBinaryHeaderBytes + kBinaryFacetBytes * n;
  if (bytes.size() < need) {
    const std::uint64_t complete = (bytes.size() - kBinaryHeaderBytes) / kBinaryFacetBytes;
    return Status::data_loss(where(source, "facet " + std::to_string(complete + 1) + ": truncated (header declares " +
                                               std::to_string(n) + " facets = " + std::to_string(need) +
                                               " bytes, file has " + std::to_string(bytes.size()) + ")"));
  }
  TriangleMesh mesh;
  mesh.vertices.reserve(3 * n);
  const auto* base = reinterpret_cast<const unsigned char*>(bytes.data()) + kBinaryHeaderBytes;
  for (std::uint64_t i = 0; i < n; ++i) {
    const unsigned char* f = base + i * kBinaryFacetBytes + 12;  // skip the normal
    for (int v = 0; v < 3; ++v) {
      Eigen::Vector3d p(read_float_le(f + 12 * v), read_float_le(f + 12 * v + 4), read_float_le(f + 12 * v + 8));
      if (!p.allFinite()) {
        return Status::data_loss(where(source, "facet " + std::to_string(i + 1) + ": non-finite vertex coordinate"));
      }
      mesh.vertices.push_back(p);
    }
  }
  return mesh;
}

bool starts_with_solid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && (bytes[i] == ' ' || bytes[i] == '\t' || bytes[i] == '\r' || bytes[i] == '\n')) ++i;
  return bytes.substr(i, 5) == "solid";
}

// An ASCII facet takes well under 1 kB: a bound on the decompressed size
// that follows from max_triangles (also guards against gzip bombs).
std::size_t max_stl_bytes(const StlReadOptions& options) { return kBinaryHeaderBytes + 1024 * options.max_triangles; }

bool is_gzip(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

// Deflate expands its input at most 1032:1 (zlib's technical details,
// "Maximum compression factor"); more per input byte is a lying trailer.
constexpr std::size_t kMaxDeflateRatio = 1032;

// One gzip input (RFC 1952) inflated piece by piece into the caller's memory;
// concatenated members (gzip -c a b) are one stream.
class GzipInflater {
 public:
  explicit GzipInflater(std::string_view in) : in_(in) {
    z_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
    z_.avail_in = static_cast<uInt>(std::min<std::size_t>(in.size(), std::numeric_limits<uInt>::max()));
    fed_ = z_.avail_in;
    state_ = inflateInit2(&z_, 16 + MAX_WBITS) == Z_OK ? State::kRunning : State::kNoZlib;
  }
  ~GzipInflater() {
    if (state_ != State::kNoZlib) inflateEnd(&z_);
  }
  GzipInflater(const GzipInflater&) = delete;
  GzipInflater& operator=(const GzipInflater&) = delete;

  // Fills [out, out + room) as far as the stream goes; returns the bytes written.
  std::size_t inflate_into(char* out, std::size_t room);
  bool running() const { return state_ == State::kRunning; }
  bool ended() const { return state_ == State::kEnded; }
  bool zlib_unavailable() const { return state_ == State::kNoZlib; }
  const std::string& error() const { return error_; }  // when neither running nor ended

  // The last member's length mod 2³² from its trailer (RFC 1952 §2.3): the
  // whole length for a single member under 4 GiB, 0 when there is no trailer.
  // It is the input's claim (a cut or crafted stream has any bytes there),
  // so it is bounded by what deflate can expand `in` to: it sizes buffers.
  static std::size_t trailer_size(std::string_view in) {
    if (in.size() < 18) return 0;
    const auto* t = reinterpret_cast<const unsigned char*>(in.data() + in.size() - 4);
    const std::size_t claimed =
        std::size_t(t[0]) | std::size_t(t[1]) << 8 | std::size_t(t[2]) << 16 | std::size_t(t[3]) << 24;
    return std::min(claimed, kMaxDeflateRatio * in.size());
  }

 private:
  enum class State { kRunning, kEnded, kFailed, kNoZlib };
  void fail() {
    state_ = State::kFailed;
    error_ = z_.msg != nullptr ? z_.msg : "truncated stream";
  }
  std::string_view in_;
  z_stream z_{};
  std::size_t fed_ = 0;
  State state_ = State::kNoZlib;
  std::string error_;
};

std::size_t GzipInflater::inflate_into(char* out, std::size_t room) {
  std::size_t produced = 0;
  while (produced < room && state_ == State::kRunning) {
    const std::size_t chunk = std::min<std::size_t>(room - produced, std::numeric_limits<uInt>::max());
    z_.next_out = reinterpret_cast<Bytef*>(out + produced);
    z_.avail_out = static_cast<uInt>(chunk);
    const int rc = inflate(&z_, Z_NO_FLUSH);
    produced += chunk - z_.avail_out;
    if (z_.avail_in == 0 && fed_ < in_.size()) {  // inputs over 4 GiB arrive in pieces
      const std::size_t more = std::min<std::size_t>(in_.size() - fed_, std::numeric_limits<uInt>::max());
      z_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in_.data() + fed_));
      z_.avail_in = static_cast<uInt>(more);
      fed_ += more;
    }
    if (rc == Z_STREAM_END) {
      // Go on after each member while another one follows.
      if (z_.avail_in == 0 || !is_gzip({reinterpret_cast<const char*>(z_.next_in), z_.avail_in})) {
        state_ = State::kEnded;
      } else if (inflateReset(&z_) != Z_OK) {
        fail();
      }
      continue;
    }
    if ((rc != Z_OK && rc != Z_BUF_ERROR) || (rc == Z_BUF_ERROR && z_.avail_in == 0))
      fail();  // corrupt, or cut inside a member
  }
  return produced;
}

// Decompressed bytes without zero fill: the output buffer is sized once from
// the gzip trailer's ISIZE (bounded by kMaxDeflateRatio), and grown only when
// that is short (several members, or ≥ 4 GiB).
class Inflated {
 public:
  std::string_view view() const { return {data_.get(), size_}; }
  Status inflate_gzip(std::string_view in, std::string_view source, std::size_t max_bytes);

 private:
  void reserve(std::size_t capacity) {
    std::unique_ptr<char[]> bigger(new char[capacity]);
    if (size_ > 0) std::memcpy(bigger.get(), data_.get(), size_);
    data_ = std::move(bigger);
    capacity_ = capacity;
  }
  std::unique_ptr<char[]> data_;
  std::size_t size_ = 0, capacity_ = 0;
};

Status Inflated::inflate_gzip(std::string_view in, std::string_view source, std::size_t max_bytes) {
  GzipInflater inflater(in);
  if (inflater.zlib_unavailable()) return Status::internal(where(source, "zlib inflateInit2 failed"));
  reserve(std::clamp<std::size_t>(GzipInflater::trailer_size(in), 1 << 16, max_bytes + 1));
  while (inflater.running()) {
    if (size_ == capacity_) {
      if (capacity_ > max_bytes) break;
      reserve(std::min(2 * capacity_, max_bytes + 1));
    }
    size_ += inflater.inflate_into(data_.get() + size_, capacity_ - size_);
  }
  if (size_ > max_bytes) {
    return Status::resource_exhausted(where(
        source, "decompresses to more than " + std::to_string(max_bytes) + " bytes (max_triangles bounds the size)"));
  }
  if (!inflater.ended()) return Status::data_loss(where(source, "corrupt gzip stream (" + inflater.error() + ")"));
  return Status::ok();
}

}  // namespace

BoundingBox TriangleMesh::bounds() const {
  BoundingBox box;
  if (vertices.empty()) return box;
  box.min = box.max = vertices.front();
  for (const Eigen::Vector3d& p : vertices) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

// Holds about two pieces of text instead of all of it (the DTC hull is 21 MB
// of text in 3.5 MB of gzip).
std::optional<TriangleMesh> parse_gzipped_ascii_stl(std::string_view in, std::string_view source,
                                                    const StlReadOptions& options) {
  GzipInflater inflater(in);
  if (inflater.zlib_unavailable()) return std::nullopt;
  const std::size_t max_bytes = max_stl_bytes(options);
  const std::size_t piece = std::max<std::size_t>(options.gzip_piece_bytes, 1);
  std::size_t total = 0;
  auto next_piece = [&](std::string& buffer) {
    if (!inflater.running() || total > max_bytes) return false;
    const std::size_t old_size = buffer.size();
    buffer.resize(old_size + piece);
    const std::size_t got = inflater.inflate_into(buffer.data() + old_size, piece);
    buffer.resize(old_size + got);
    total += got;
    return got > 0 && total <= max_bytes;
  };
  // The format test on the first bytes, as parse_stl does it on the whole:
  // binary when the trailer's length is 84 + 50·n, else ASCII after "solid".
  std::string head;
  while (head.size() < kBinaryHeaderBytes && next_piece(head)) {
  }
  const std::size_t expected_bytes = GzipInflater::trailer_size(in);
  if (is_gzip(head) || !starts_with_solid(head)) return std::nullopt;
  if (head.size() >= kBinaryHeaderBytes &&
      expected_bytes == kBinaryHeaderBytes + kBinaryFacetBytes * binary_count(head))
    return std::nullopt;
  AsciiCursor cursor(std::move(head), next_piece);
  Result<TriangleMesh> mesh = parse_ascii(cursor, expected_bytes, source, options);
  if (!mesh.is_ok() || !inflater.ended() || total > max_bytes) return std::nullopt;
  return std::move(*mesh);
}

Result<TriangleMesh> parse_stl(std::string_view bytes, std::string_view source, const StlReadOptions& options) {
  if (is_gzip(bytes)) {
    // Streamed when it is a clean gzipped ASCII file; everything else (binary
    // content, a malformed file, a corrupt or oversized stream) takes the
    // whole-buffer path, which decides binary by exact size and words every
    // error, so both paths fail alike.
    if (std::optional<TriangleMesh> streamed = parse_gzipped_ascii_stl(bytes, source, options)) {
      return std::move(*streamed);
    }
    Inflated text;
    RETURN_IF_ERROR(text.inflate_gzip(bytes, source, max_stl_bytes(options)));
    if (is_gzip(text.view())) return Status::data_loss(where(source, "gzip inside gzip: not an STL"));
    return parse_stl(text.view(), source, options);
  }
  // Binary files may begin with "solid" too: the exact size decides first.
  if (bytes.size() >= kBinaryHeaderBytes &&
      bytes.size() == kBinaryHeaderBytes + kBinaryFacetBytes * binary_count(bytes)) {
    return parse_binary(bytes, source, options);
  }
  if (starts_with_solid(bytes)) {
    AsciiCursor cursor(bytes);
    return parse_ascii(cursor, bytes.size(), source, options);
  }
  return parse_binary(bytes, source, options);
}

Result<TriangleMesh> read_stl_file(const std::string& path, const StlReadOptions& options) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return Status::not_found("STL file '" + path + "' cannot be opened");
  std::string bytes;
  std::size_t used = 0;
  const std::size_t max_bytes = max_stl_bytes(options);
  // The file is read whole (compressed, it is a fraction of its content):
  // one allocation of the file's size, no zero fill, no regrowth.
  if (std::fseek(file, 0, SEEK_END) == 0) {
    const long size = std::ftell(file);
    if (size > 0) bytes.reserve(std::min<std::size_t>(static_cast<std::size_t>(size), max_bytes + 1));
    std::rewind(file);
  }
  char chunk[1 << 16];
  while (std::size_t got = std::fread(chunk, 1, sizeof chunk, file)) {
    used += got;
    if (used > max_bytes) break;
    bytes.append(chunk, got);
  }
  const bool read_error = std::ferror(file) != 0;
  std::fclose(file);
  if (read_error) return Status::data_loss("STL file '" + path + "': read error");
  if (used > max_bytes) {
    return Status::resource_exhausted("STL file '" + path + "': larger than " + std::to_string(max_bytes) +
                                      " bytes (max_triangles = " + std::to_string(options.max_triangles) + ")");
  }
  return parse_stl(bytes, path, options);
}

}  // namespace seaprop
