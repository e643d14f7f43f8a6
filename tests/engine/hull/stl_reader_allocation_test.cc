// The STL reader's allocations follow from what the input holds, not from
// what it claims. A test binary of its own: it replaces the global operator
// new to see the largest single allocation.
#include <gtest/gtest.h>
#include <zlib.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "engine/hull/stl_reader.h"
#include "tests/support/gzip_text.h"

namespace {
std::atomic<std::size_t> largest_allocation{0};
}  // namespace

// g++ 12 flags free() of what this operator new returned once both are
// inlined into gtest's code (-Wmismatched-new-delete): they are a matched pair.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t size) {
  std::size_t seen = largest_allocation.load();
  while (size > seen && !largest_allocation.compare_exchange_weak(seen, size)) {
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace seaprop {
namespace {

using testing::gzip_text;

// Found by fuzz/stl_reader_fuzzer.cc under -malloc_limit_mb=256, on its
// seed fuzz/corpus/stl_reader/gzip_truncated: the buffer for a gzip stream
// was sized from the trailer's ISIZE field before inflating, so a gzip cut
// short (its last four bytes, read as ISIZE, are deflate data) allocated
// 277 MB for 130 bytes (and the streamed ASCII parse reserved 360 MB of
// vertices for it), and one whose trailer claims 4 GiB allocated 4 GiB.
// Deflate cannot expand more than 1032:1 (zlib's technical details), which
// now bounds the first reservation.
TEST(StlAllocation, GzipTrailerDoesNotSizeTheBufferBeyondWhatDeflateCanGive) {
  const std::string facets =
      "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
      "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid a\n";
  std::string claims_4_gib = gzip_text("not an STL at all");
  for (int k = 1; k <= 4; ++k) claims_4_gib[claims_4_gib.size() - k] = '\xff';  // ISIZE = 2^32 - 1
  const std::string cut = gzip_text(facets).substr(0, gzip_text(facets).size() - 10);
  for (const std::string& bytes : {claims_4_gib, cut}) {
    largest_allocation = 0;
    const Result<TriangleMesh> mesh = parse_stl(bytes, "bad.stl.gz");
    ASSERT_FALSE(mesh.is_ok());
    EXPECT_EQ(mesh.status().code(), StatusCode::kDataLoss) << mesh.status().message();
    // The streamed parse's piece of text (gzip_piece_bytes, 1 MiB) is the largest.
    EXPECT_LE(largest_allocation.load(), StlReadOptions{}.gzip_piece_bytes + 1) << mesh.status().message();
  }
}

TEST(StlAllocation, GzipMembersLargerThanTheLastTrailerSaysAreStillRead) {
  // A binary STL of 2 000 facets (100 084 bytes) as two gzip members: the
  // trailer read for the size is the last member's, 10 084 bytes.
  std::string stl(80, ' ');
  const std::uint32_t n = 2000;
  for (int k = 0; k < 4; ++k) stl.push_back(static_cast<char>((n >> (8 * k)) & 0xff));
  stl.append(50 * n, '\0');  // all-zero facets: finite vertices at the origin
  const std::string bytes = gzip_text(stl.substr(0, 90'000)) + gzip_text(stl.substr(90'000));
  const Result<TriangleMesh> mesh = parse_stl(bytes, "two-members.stl.gz");
  ASSERT_TRUE(mesh.is_ok()) << mesh.status().message();
  EXPECT_EQ(mesh->triangle_count(), n);
}

}  // namespace
}  // namespace seaprop
