#include "engine/hull/stl_reader.h"

#include <zlib.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace seaprop {
namespace {

constexpr std::size_t kBinaryHeaderBytes = 84;  // 80-byte header + uint32 count
constexpr std::size_t kBinaryFacetBytes = 50;   // normal, 3 vertices, attribute

std::string where(std::string_view source, const std::string& what) { return std::string(source) + ": " + what; }

// Tokenizer over ASCII STL that tracks the line number for messages.
class AsciiCursor {
 public:
  explicit AsciiCursor(std::string_view text) : text_(text) {}

  // Next whitespace-delimited word; empty at end of input.
  std::string_view word() {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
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
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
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

Result<TriangleMesh> parse_ascii(std::string_view text, std::string_view source, const StlReadOptions& options) {
  TriangleMesh mesh;
  AsciiCursor c(text);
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
      if (Status s = parse_ascii_facet(c, source, mesh); !s.is_ok()) return s;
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

Result<TriangleMesh> parse_stl(std::string_view bytes, std::string_view source, const StlReadOptions& options) {
  // Binary files may begin with "solid" too: the exact size decides first.
  if (bytes.size() >= kBinaryHeaderBytes &&
      bytes.size() == kBinaryHeaderBytes + kBinaryFacetBytes * binary_count(bytes)) {
    return parse_binary(bytes, source, options);
  }
  if (starts_with_solid(bytes)) return parse_ascii(bytes, source, options);
  return parse_binary(bytes, source, options);
}

Result<TriangleMesh> read_stl_file(const std::string& path, const StlReadOptions& options) {
  gzFile file = gzopen(path.c_str(), "rb");  // reads plain files transparently
  if (file == nullptr) return Status::not_found("STL file '" + path + "' cannot be opened");
  // An ASCII facet takes well under 1 kB: a bound on the decompressed size
  // that follows from max_triangles (also guards against gzip bombs).
  const std::size_t max_bytes = kBinaryHeaderBytes + 1024 * options.max_triangles;
  std::string bytes;
  std::size_t used = 0;
  while (true) {
    if (bytes.size() - used < (1u << 20)) bytes.resize(std::max<std::size_t>(2 * bytes.size(), 1u << 22));
    const unsigned chunk = static_cast<unsigned>(std::min<std::size_t>(bytes.size() - used, 1u << 30));
    const int got = gzread(file, bytes.data() + used, chunk);
    if (got < 0) {
      int err = 0;
      const std::string msg = gzerror(file, &err);
      gzclose(file);
      return Status::data_loss("STL file '" + path + "': corrupt gzip stream (" + msg + ")");
    }
    if (got == 0) break;
    used += static_cast<std::size_t>(got);
    if (used > max_bytes) {
      gzclose(file);
      return Status::resource_exhausted("STL file '" + path + "': larger than " + std::to_string(max_bytes) +
                                        " bytes (max_triangles = " + std::to_string(options.max_triangles) + ")");
    }
  }
  gzclose(file);
  bytes.resize(used);
  return parse_stl(bytes, path, options);
}

}  // namespace seaprop
