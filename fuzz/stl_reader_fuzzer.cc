// Fuzzes the STL reader (engine/hull/stl_reader.h) as the worker reads an
// uploaded hull artifact: parse_stl() of the bytes, plain or gzip.
//
// The first input byte picks the form, the rest is the content:
//   0  the content as it is (ASCII, binary, or gzip bytes the fuzzer made);
//   1  the content gzip-compressed here, so that mutations reach the
//      streamed gzip ASCII parser with valid deflate data;
//   2  as 1, inflated in pieces of 1..256 bytes (second byte), which puts
//      piece boundaries inside words.
// For 1 and 2 the gzip result must equal the plain one (stl_reader.h: both
// paths fail alike): a mesh with the same vertices, or an error for both.
#include <zlib.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "engine/hull/stl_reader.h"
#include "tests/support/gzip_text.h"

namespace {

void check_mesh(const seaprop::TriangleMesh& mesh) {
  if (mesh.vertices.size() % 3 != 0) std::abort();
  for (const Eigen::Vector3d& p : mesh.vertices) {
    if (!p.allFinite()) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const int form = data[0] % 3;
  std::string_view content(reinterpret_cast<const char*>(data) + 1, size - 1);
  seaprop::StlReadOptions options;
  if (form == 2 && !content.empty()) {
    options.gzip_piece_bytes = 1 + static_cast<unsigned char>(content[0]);
    content.remove_prefix(1);
  }
  const seaprop::Result<seaprop::TriangleMesh> plain = seaprop::parse_stl(content, "fuzz", options);
  if (plain.is_ok()) check_mesh(*plain);
  // gzip inside gzip is refused by design, while the plain gzip reads.
  const bool content_is_gzip = content.size() >= 2 && content[0] == '\x1f' && content[1] == '\x8b';
  if (form == 0 || content_is_gzip) return 0;
  const std::string gz = seaprop::testing::gzip_text(content, Z_BEST_SPEED);
  if (gz.empty()) std::abort();
  const seaprop::Result<seaprop::TriangleMesh> zipped = seaprop::parse_stl(gz, "fuzz", options);
  if (zipped.is_ok() != plain.is_ok() || (plain.is_ok() && zipped->vertices != plain->vertices)) {
    std::fprintf(stderr, "stl_reader_fuzzer: plain %s, gzip %s\n",
                 plain.is_ok() ? "ok" : plain.status().message().c_str(),
                 zipped.is_ok() ? "ok" : zipped.status().message().c_str());
    std::abort();
  }
  return 0;
}
