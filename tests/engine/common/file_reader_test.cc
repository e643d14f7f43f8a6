// The one file reader: content, and each failure an error naming the path.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/common/file_reader.h"

namespace seaprop {
namespace {

class FileReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("seaprop-file-reader-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& content) {
    const auto path = dir_ / name;
    std::ofstream(path, std::ios::binary) << content;
    return path.string();
  }
  std::filesystem::path dir_;
};

TEST_F(FileReaderTest, ReadsEveryByteIncludingNulsAndALargeFile) {
  const std::string binary("a\0b\r\n\xff", 6);
  EXPECT_EQ(*read_file(write("binary", binary)), binary);
  std::string large(300000, 'x');  // several read chunks
  large[123457] = 'y';
  EXPECT_EQ(*read_file(write("large", large)), large);
  EXPECT_EQ(*read_file(write("empty", "")), "");
}

TEST_F(FileReaderTest, MissingFileIsNotFoundNamingThePathAndTheReason) {
  const std::string path = (dir_ / "absent.pem").string();
  const auto r = read_file(path);
  ASSERT_FALSE(r.is_ok());
  EXPECT_EQ(r.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(r.status().message(), "cannot read " + path + " (No such file or directory)");
}

TEST_F(FileReaderTest, AFileOverTheBoundIsRefusedAndOneAtTheBoundIsRead) {
  const std::string path = write("ten", "0123456789");
  EXPECT_EQ(*read_file(path, 10), "0123456789");
  const auto r = read_file(path, 9);
  ASSERT_FALSE(r.is_ok());
  EXPECT_EQ(r.status().code(), StatusCode::kResourceExhausted);
  EXPECT_NE(r.status().message().find("larger than 9 bytes"), std::string::npos) << r.status().message();
}

TEST_F(FileReaderTest, FirstLineDropsTheLineEndAndTrailingSpaces) {
  EXPECT_EQ(*read_first_line(write("token", "sp_worker_abc \r\nsecond line\n")), "sp_worker_abc");
  EXPECT_EQ(*read_first_line(write("bare", "only")), "only");
  EXPECT_FALSE(read_first_line((dir_ / "none").string()).is_ok());
}

}  // namespace
}  // namespace seaprop
