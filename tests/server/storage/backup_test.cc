// backup_database while another connection ingests (as seaprop-server
// does): the copy is a consistent snapshot, every committed batch up to the
// backup point and nothing after it, and it passes quick_check.
#include "server/storage/backup.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <thread>

#include "server/storage/sample_store.h"
#include "tests/server/server_test_db.h"

namespace seaprop::server {
namespace {

using testing::rows_of;

class Backup : public ::testing::Test {
 protected:
  void SetUp() override { run_ = t_.make_run_with_two_channels(); }
  Status append(int64_t first, int64_t n) {
    return t_.db().write([&](Connection& c) { return append_samples(c, run_, rows_of(first, n)).status(); });
  }
  testing::TempDatabase t_;
  int64_t run_ = 0;
};

TEST_F(Backup, CopyDuringIngestionIsASnapshotOfCommittedBatches) {
  int64_t steps = 0;
  for (; steps < 200000; steps += 2000) ASSERT_TRUE(append(steps, 2000).is_ok());  // ~6 MB, ~100 pages

  std::atomic<bool> stop{false};
  std::atomic<int64_t> committed{steps};
  std::thread writer([&] {
    for (int64_t next = steps; !stop; next += 100) {
      if (!append(next, 100).is_ok()) return;
      committed = next + 100;
    }
  });
  const int64_t before = committed;
  BackupOptions small_steps;
  small_steps.pages_per_step = 4;
  small_steps.pause_ms = 2;
  const std::string out = t_.dir() + "/backup.db";
  auto report = backup_database(t_.path(), out, small_steps);
  const int64_t after = committed;
  stop = true;
  writer.join();
  ASSERT_TRUE(report.is_ok()) << report.status().message();
  EXPECT_GT(report->steps, 10);
  EXPECT_FALSE(std::filesystem::exists(out + ".partial"));

  DatabaseOptions options;
  options.path = out;
  auto copy = Database::open(options);
  ASSERT_TRUE(copy.is_ok()) << copy.status().message();
  EXPECT_TRUE((*copy)->quick_check().is_ok());
  SampleRows rows;
  int64_t stored_steps = -1;
  ASSERT_TRUE((*copy)->read([&](Connection& c) -> Status {
    ASSIGN_OR_RETURN(auto run, load_run(c, run_));
    stored_steps = run.stored_steps;
    ASSIGN_OR_RETURN(rows, read_samples(c, run_, 0, 10'000'000));
    return Status::ok();
  }).is_ok());
  EXPECT_GE(stored_steps, before);
  EXPECT_LE(stored_steps, after);
  const SampleRows expected = rows_of(0, stored_steps);
  EXPECT_EQ(rows.times_s, expected.times_s);
  EXPECT_EQ(rows.values, expected.values);
}

TEST_F(Backup, ExistingOutputIsNeverOverwritten) {
  const std::string out = t_.dir() + "/taken.db";
  std::filesystem::copy_file(t_.path(), out);
  const auto size = std::filesystem::file_size(out);
  auto report = backup_database(t_.path(), out);
  ASSERT_FALSE(report.is_ok());
  EXPECT_EQ(report.status().code(), StatusCode::kAlreadyExists);
  EXPECT_NE(report.status().message().find("--out: '" + out + "' exists"), std::string::npos);
  EXPECT_EQ(std::filesystem::file_size(out), size);
}

TEST_F(Backup, MissingSourceAndBadStepAreNamed) {
  auto missing = backup_database(t_.dir() + "/absent.db", t_.dir() + "/out.db");
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
  EXPECT_NE(missing.status().message().find("--db: no database file"), std::string::npos);
  BackupOptions bad;
  bad.pages_per_step = 0;
  auto refused = backup_database(t_.path(), t_.dir() + "/out.db", bad);
  EXPECT_EQ(refused.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(refused.status().message().find("pages_per_step: must be >= 1"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(t_.dir() + "/absent.db"));
}

}  // namespace
}  // namespace seaprop::server
