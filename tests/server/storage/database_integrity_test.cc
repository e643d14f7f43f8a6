// PRAGMA quick_check at start-up: a database file with a damaged page, or
// one that is not a database at all, is refused with DATA_LOSS naming the
// file (seaprop-server then exits 2 rather than serve it).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "server/storage/sample_store.h"
#include "tests/server/server_test_db.h"

namespace seaprop::server {
namespace {

using testing::rows_of;

// Overwrites `bytes` bytes at `offset` of the file with 0xA5.
void overwrite(const std::string& path, int64_t offset, int bytes) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  ASSERT_TRUE(f.good()) << path;
  f.seekp(offset);
  const std::string garbage(static_cast<size_t>(bytes), static_cast<char>(0xA5));
  f.write(garbage.data(), bytes);
}

class Integrity : public ::testing::Test {
 protected:
  // A database with a run of 20 000 samples, closed (everything in the
  // main file); returns the root page of sample_chunks.
  int64_t make_closed_database() {
    const int64_t run = t_.make_run(t_.make_case());
    int64_t root = 0;
    EXPECT_TRUE(t_.db().write([&](Connection& c) -> Status {
      RETURN_IF_ERROR(set_channels(c, run, {{"a", "N", ""}, {"b", "N", ""}}));
      for (int64_t first = 0; first < 20000; first += 1000) {
        RETURN_IF_ERROR(append_samples(c, run, rows_of(first, 1000)).status());
      }
      ASSIGN_OR_RETURN(auto st, c.prepare("SELECT rootpage FROM sqlite_schema WHERE name = 'sample_chunks'"));
      RETURN_IF_ERROR(st->step());
      root = st->column_int(0);
      return Status::ok();
    }).is_ok());
    t_.close();
    return root;
  }
  Result<std::unique_ptr<Database>> open_copy(const std::string& copy) {
    DatabaseOptions options;
    options.path = copy;
    return Database::open(options);
  }
  testing::TempDatabase t_;
};

TEST_F(Integrity, SoundDatabasePassesQuickCheck) {
  make_closed_database();
  auto db = open_copy(t_.path());
  ASSERT_TRUE(db.is_ok()) << db.status().message();
  EXPECT_TRUE((*db)->quick_check().is_ok());
}

TEST_F(Integrity, DamagedPageIsRefusedNamingTheFile) {
  const int64_t root = make_closed_database();
  ASSERT_GT(root, 1);
  const std::string copy = t_.dir() + "/damaged.db";
  std::filesystem::copy_file(t_.path(), copy);
  const int64_t page_size = DatabaseOptions{}.page_size;
  overwrite(copy, (root - 1) * page_size, 64);  // the b-tree page header of sample_chunks
  auto db = open_copy(copy);
  ASSERT_TRUE(db.is_ok()) << db.status().message();  // page 1 is sound: the damage shows on reading
  const Status s = (*db)->quick_check();
  ASSERT_EQ(s.code(), StatusCode::kDataLoss) << s.message();
  EXPECT_NE(s.message().find("database corrupt: '" + copy + "' fails PRAGMA quick_check"), std::string::npos)
      << s.message();
  EXPECT_NE(s.message().find("Page " + std::to_string(root)), std::string::npos) << s.message();
}

TEST_F(Integrity, FileThatIsNotADatabaseIsDataLoss) {
  make_closed_database();
  const std::string copy = t_.dir() + "/garbage.db";
  std::filesystem::copy_file(t_.path(), copy);
  overwrite(copy, 0, 100);  // the database header
  auto db = open_copy(copy);
  ASSERT_FALSE(db.is_ok());
  EXPECT_EQ(db.status().code(), StatusCode::kDataLoss) << db.status().message();
  EXPECT_NE(db.status().message().find("database corrupt"), std::string::npos) << db.status().message();
}

}  // namespace
}  // namespace seaprop::server
