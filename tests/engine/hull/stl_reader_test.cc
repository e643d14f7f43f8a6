#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "engine/hull/analytic_shapes.h"
#include "engine/hull/stl_reader.h"
#include "tests/support/gzip_text.h"

namespace seaprop {
namespace {

using testing::gzip_text;

namespace fs = std::filesystem;

std::string binary_stl(const TriangleMesh& mesh, const std::string& header) {
  std::string out(80, ' ');
  std::memcpy(out.data(), header.data(), std::min<std::size_t>(header.size(), 80));
  const std::uint32_t n = static_cast<std::uint32_t>(mesh.triangle_count());
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((n >> (8 * k)) & 0xff));
  auto put_float = [&](float f) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((bits >> (8 * k)) & 0xff));
  };
  for (std::size_t t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) put_float(0.0f);
    for (int v = 0; v < 3; ++v) {
      for (int k = 0; k < 3; ++k) put_float(static_cast<float>(mesh.vertices[3 * t + v][k]));
    }
    out.append(2, '\0');
  }
  return out;
}

std::string ascii_stl(const TriangleMesh& mesh) {
  std::ostringstream s;
  s.precision(17);
  s << "solid box barge\n";
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    s << "  facet normal 0 0 0\n    outer loop\n";
    for (int v = 0; v < 3; ++v) {
      const Eigen::Vector3d& p = mesh.vertices[3 * t + v];
      s << "      vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    s << "    endloop\n  endfacet\n";
  }
  s << "endsolid box barge\n";
  return s.str();
}

class StlFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("seaprop_hull_stl_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  std::string write_gz(const std::string& name, const std::string& bytes) {
    const std::string path = (dir_ / name).string();
    gzFile f = gzopen(path.c_str(), "wb");
    gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size()));
    gzclose(f);
    return path;
  }
  fs::path dir_;
};

void expect_same_mesh(const TriangleMesh& got, const TriangleMesh& want, double tol) {
  ASSERT_EQ(got.triangle_count(), want.triangle_count());
  for (std::size_t i = 0; i < want.vertices.size(); ++i) {
    EXPECT_LT((got.vertices[i] - want.vertices[i]).norm(), tol) << "corner " << i;
  }
}

TEST_F(StlFiles, BinaryAsciiAndGzippedFilesGiveTheSameBox) {
  const TriangleMesh box = box_mesh(2.0, 0.5, 0.3);
  const std::string ascii = ascii_stl(box);
  for (const std::string& path :
       {write("box.stl", binary_stl(box, "binary box")), write("box_ascii.stl", ascii),
        write_gz("box_ascii.stl.gz", ascii), write_gz("box.stl.gz", binary_stl(box, "binary box"))}) {
    SCOPED_TRACE(path);
    Result<TriangleMesh> m = read_stl_file(path);
    ASSERT_TRUE(m.is_ok()) << m.status().message();
    expect_same_mesh(*m, box, 1e-7);  // binary stores float32
    const BoundingBox b = m->bounds();
    EXPECT_NEAR(b.min.x(), 0, 1e-7);
    EXPECT_NEAR(b.max.x(), 2.0, 1e-7);
    EXPECT_NEAR(b.size().y(), 0.5, 1e-7);
    EXPECT_NEAR(b.max.z(), 0.3, 1e-7);
  }
}

TEST_F(StlFiles, BinaryFileWhoseHeaderStartsWithSolidIsReadAsBinary) {
  const TriangleMesh box = box_mesh(1.0, 1.0, 1.0);
  Result<TriangleMesh> m = read_stl_file(write("solid.stl", binary_stl(box, "solid exported by a CAD tool")));
  ASSERT_TRUE(m.is_ok()) << m.status().message();
  expect_same_mesh(*m, box, 1e-7);
}

TEST_F(StlFiles, MissingFileIsNotFound) {
  Result<TriangleMesh> m = read_stl_file((dir_ / "nope.stl").string());
  ASSERT_FALSE(m.is_ok());
  EXPECT_EQ(m.status().code(), StatusCode::kNotFound);
}

TEST_F(StlFiles, TruncatedGzipStreamIsDataLoss) {
  const std::string path = write_gz("cut.stl.gz", ascii_stl(box_mesh(1, 1, 1)));
  const auto size = fs::file_size(path);
  fs::resize_file(path, size / 2);
  Result<TriangleMesh> m = read_stl_file(path);
  ASSERT_FALSE(m.is_ok());
  EXPECT_EQ(m.status().code(), StatusCode::kDataLoss) << m.status().message();
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Service runs hand the engine an uploaded artifact's bytes, which for a
// .stl.gz are the compressed bytes: parse_stl must accept them as the file
// reader does.
TEST_F(StlFiles, GzippedBytesInMemoryAreParsedLikeTheFile) {
  const TriangleMesh box = box_mesh(2.0, 0.5, 0.3);
  for (const std::string& content : {ascii_stl(box), binary_stl(box, "binary box")}) {
    const std::string gz = file_bytes(write_gz("artifact.stl.gz", content));
    ASSERT_EQ(static_cast<unsigned char>(gz[0]), 0x1f);
    Result<TriangleMesh> m = parse_stl(gz, "artifact");
    ASSERT_TRUE(m.is_ok()) << m.status().message();
    expect_same_mesh(*m, box, 1e-7);
  }
}

// `gzip -c a.stl b.stl > ab.stl.gz` is one stream of two members, and the
// trailer's ISIZE then gives only the last member's length: the reader must
// not stop there or size its buffer by it alone.
TEST_F(StlFiles, ConcatenatedGzipMembersAreOneFile) {
  const TriangleMesh box = box_mesh(1.0, 1.0, 1.0);
  const std::string ascii = ascii_stl(box);
  const std::string first = file_bytes(write_gz("a.gz", ascii.substr(0, ascii.size() - 300)));
  const std::string second = file_bytes(write_gz("b.gz", ascii.substr(ascii.size() - 300)));
  Result<TriangleMesh> m = read_stl_file(write("ab.stl.gz", first + second));
  ASSERT_TRUE(m.is_ok()) << m.status().message();
  expect_same_mesh(*m, box, 1e-7);
}

// A small file that decompresses to far more than max_triangles allows (a
// gzip bomb) is refused without materialising it.
TEST_F(StlFiles, DecompressedSizeIsBoundedByMaxTriangles) {
  StlReadOptions opt;
  opt.max_triangles = 100;  // bound 84 + 1024·100 bytes
  const std::string path = write_gz("bomb.stl.gz", "solid x\n" + std::string(4u << 20, ' '));
  EXPECT_LT(fs::file_size(path), 64u * 1024);
  Result<TriangleMesh> m = read_stl_file(path, opt);
  ASSERT_FALSE(m.is_ok());
  EXPECT_EQ(m.status().code(), StatusCode::kResourceExhausted) << m.status().message();
  EXPECT_NE(m.status().message().find("max_triangles"), std::string::npos) << m.status().message();
}

struct MalformedCase {
  const char* name;
  std::string bytes;
  const char* message_part;  // the "what and where" the message must contain
};

std::vector<MalformedCase> malformed_cases() {
  const TriangleMesh box = box_mesh(1, 1, 1);
  const std::string bin = binary_stl(box, "box");
  const std::string ascii = ascii_stl(box);
  const std::string one_facet =
      "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
  return {
      {"empty", "", "header truncated"},
      {"short binary header", std::string(50, 'x'), "header truncated"},
      {"binary cut in facet 5", bin.substr(0, 84 + 50 * 4 + 17), "facet 5: truncated"},
      {"binary header only", bin.substr(0, 84), "facet 1: truncated"},
      {"ascii cut mid-facet", ascii.substr(0, ascii.size() / 2), "expected"},
      {"ascii missing endsolid", one_facet, "line 9: expected 'facet' or 'endsolid', found end of file"},
      {"ascii bad keyword", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertx 1 0 0\n",
       "line 5: expected 'vertex'"},
      {"ascii bad number", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zero\n",
       "line 4: expected a vertex coordinate"},
      {"ascii nan coordinate", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 nan 0\n",
       "line 4: expected a vertex coordinate"},
      {"ascii four vertices",
       "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\n",
       "line 7: expected 'endloop'"},
      {"ascii garbage after solid", one_facet + "endsolid a\nhello\n", "line 10: expected 'solid', found 'hello'"},
  };
}

TEST(StlParse, MalformedAndTruncatedInputGivesErrorsNamingWhatAndWhere) {
  for (const MalformedCase& c : malformed_cases()) {
    Result<TriangleMesh> m = parse_stl(c.bytes, "test.stl");
    ASSERT_FALSE(m.is_ok()) << c.name;
    EXPECT_EQ(m.status().code(), StatusCode::kDataLoss) << c.name;
    EXPECT_NE(m.status().message().find(c.message_part), std::string::npos)
        << c.name << ": message was \"" << m.status().message() << "\"";
  }
}

TEST(StlParse, TriangleCountAboveTheBoundIsRejected) {
  const TriangleMesh box = box_mesh(1, 1, 1);  // 12 triangles
  StlReadOptions opt;
  opt.max_triangles = 11;
  for (const std::string& bytes : {binary_stl(box, "b"), ascii_stl(box)}) {
    Result<TriangleMesh> m = parse_stl(bytes, "big.stl", opt);
    ASSERT_FALSE(m.is_ok());
    EXPECT_EQ(m.status().code(), StatusCode::kResourceExhausted);
    EXPECT_NE(m.status().message().find("max_triangles = 11"), std::string::npos) << m.status().message();
  }
  opt.max_triangles = 12;
  EXPECT_TRUE(parse_stl(binary_stl(box, "b"), "ok.stl", opt).is_ok());
}

TEST(StlParse, AsciiWithSeveralSolidsAndCrLfIsRead) {
  const std::string facet =
      "solid a\r\n facet normal 0 0 1\r\n  outer loop\r\n   vertex 0 0 0\r\n   vertex 1 0 0\r\n   vertex 0 1.5e0 0\r\n"
      "  endloop\r\n endfacet\r\nendsolid a\r\n";
  Result<TriangleMesh> m = parse_stl(facet + facet, "two.stl");
  ASSERT_TRUE(m.is_ok()) << m.status().message();
  EXPECT_EQ(m->triangle_count(), 2u);
  EXPECT_DOUBLE_EQ(m->vertices[2].y(), 1.5);
}

// A gzipped ASCII file is parsed while it inflates. Piece boundaries anywhere
// (inside keywords, numbers, CR LF pairs and solid names) give the plain
// text's mesh, bit for bit.
TEST(StlParse, GzippedAsciiParsedInPiecesIsThePlainTextsMesh) {
  const std::string crlf_solid =
      "solid a with a long name\r\n facet normal 0 0 1\r\n  outer loop\r\n   vertex 0 0 0\r\n"
      "   vertex 1 0 0\r\n   vertex 0 1.5e0 0\r\n  endloop\r\n endfacet\r\nendsolid a\r\n";
  const std::string text = ascii_stl(box_mesh(2.0, 0.5, 0.3)) + crlf_solid;
  Result<TriangleMesh> plain = parse_stl(text, "plain");
  ASSERT_TRUE(plain.is_ok()) << plain.status().message();
  ASSERT_EQ(plain->triangle_count(), 13u);
  const std::string gz = gzip_text(text);
  for (std::size_t piece :
       {std::size_t{1}, std::size_t{2}, std::size_t{7}, std::size_t{83}, std::size_t{4096}, std::size_t{1} << 20}) {
    StlReadOptions opt;
    opt.gzip_piece_bytes = piece;
    std::optional<TriangleMesh> streamed = parse_gzipped_ascii_stl(gz, "gz", opt);
    ASSERT_TRUE(streamed.has_value()) << "piece " << piece;
    EXPECT_EQ(streamed->vertices, plain->vertices) << "piece " << piece;
    Result<TriangleMesh> via_parse_stl = parse_stl(gz, "gz", opt);
    ASSERT_TRUE(via_parse_stl.is_ok()) << via_parse_stl.status().message();
    EXPECT_EQ(via_parse_stl->vertices, plain->vertices) << "piece " << piece;
  }
}

// Binary content is never taken for ASCII by the streamed path, even when its
// header begins with "solid": parse_stl reads it whole and decides by size.
TEST(StlParse, GzippedBinaryIsLeftToTheWholeBufferPath) {
  const TriangleMesh box = box_mesh(1.0, 2.0, 3.0);
  const std::string gz = gzip_text(binary_stl(box, "solid exported by a CAD tool"));
  StlReadOptions opt;
  opt.gzip_piece_bytes = 16;
  EXPECT_FALSE(parse_gzipped_ascii_stl(gz, "gz", opt).has_value());
  Result<TriangleMesh> m = parse_stl(gz, "gz", opt);
  ASSERT_TRUE(m.is_ok()) << m.status().message();
  expect_same_mesh(*m, box, 1e-6);
}

// Malformed, truncated or oversized gzipped input fails with the plain
// text's code and message, whatever the piece size.
TEST(StlParse, GzippedBadInputFailsAsThePlainText) {
  std::vector<MalformedCase> cases = malformed_cases();
  cases.push_back({"over max_triangles", ascii_stl(box_mesh(1, 1, 1)), ""});
  StlReadOptions opt;
  opt.max_triangles = 11;  // the box has 12; the malformed cases fail first
  for (const MalformedCase& c : cases) {
    const Result<TriangleMesh> plain = parse_stl(c.bytes, "test.stl", opt);
    ASSERT_FALSE(plain.is_ok()) << c.name;
    for (std::size_t piece : {std::size_t{1}, std::size_t{5}, std::size_t{1} << 20}) {
      opt.gzip_piece_bytes = piece;
      const std::string gz = gzip_text(c.bytes);
      EXPECT_FALSE(parse_gzipped_ascii_stl(gz, "test.stl", opt).has_value()) << c.name;
      const Result<TriangleMesh> m = parse_stl(gz, "test.stl", opt);
      ASSERT_FALSE(m.is_ok()) << c.name;
      EXPECT_EQ(m.status().code(), plain.status().code()) << c.name << ", piece " << piece;
      EXPECT_EQ(m.status().message(), plain.status().message()) << c.name << ", piece " << piece;
    }
  }
  // A cut stream is the gzip's fault, not the text's: the whole-buffer path says so.
  std::string cut = gzip_text(ascii_stl(box_mesh(1, 1, 1)));
  cut.resize(cut.size() / 2);
  opt.gzip_piece_bytes = 3;
  EXPECT_FALSE(parse_gzipped_ascii_stl(cut, "cut.stl.gz", opt).has_value());
  const Result<TriangleMesh> m = parse_stl(cut, "cut.stl.gz", opt);
  ASSERT_FALSE(m.is_ok());
  EXPECT_NE(m.status().message().find("corrupt gzip stream"), std::string::npos) << m.status().message();
}

}  // namespace
}  // namespace seaprop
