// An attempt's solver log: appended idempotently by byte offset, its last
// bytes kept, read from an offset.
#include "server/storage/log_store.h"

#include <gtest/gtest.h>

#include "tests/server/server_test_db.h"

namespace seaprop::server {
namespace {

Result<int64_t> append(testing::TempDatabase& t, int64_t run, int attempt, int64_t offset, const std::string& text,
                       int64_t keep = 1000) {
  Result<int64_t> total = Status::internal("not run");
  Status s = t.db().write([&](Connection& c) {
    total = append_log(c, run, attempt, offset, text, keep);
    return total.status();
  });
  if (!s.is_ok()) return s;
  return total;
}

LogText read(testing::TempDatabase& t, int64_t run, int attempt, int64_t from, int64_t max_bytes = 1000) {
  LogText out;
  EXPECT_TRUE(t.db().read([&](Connection& c) {
    ASSIGN_OR_RETURN(out, read_log(c, run, attempt, from, max_bytes));
    return Status::ok();
  }).is_ok());
  return out;
}

TEST(LogStore, AResentChunkIsStoredOnceAndAGapIsRefusedNamingTheOffset) {
  testing::TempDatabase t;
  const int64_t run = t.make_run(t.make_case());
  EXPECT_EQ(*append(t, run, 1, 0, "Time = 0.01\n"), 12);
  EXPECT_EQ(*append(t, run, 1, 0, "Time = 0.01\nTime = 0.02\n"), 24);  // resent from 0: the new half is kept
  EXPECT_EQ(*append(t, run, 1, 12, "Time = 0.02\n"), 24);               // all of it stored already
  auto gap = append(t, run, 1, 30, "Time = 0.04\n");
  ASSERT_FALSE(gap.is_ok());
  EXPECT_EQ(gap.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(gap.status().message().find("send from offset 24, got 30"), std::string::npos) << gap.status().message();
  const LogText log = read(t, run, 0, 0);
  EXPECT_EQ(log.attempt, 1);
  EXPECT_EQ(log.text, "Time = 0.01\nTime = 0.02\n");
  EXPECT_EQ(read(t, run, 1, 12).text, "Time = 0.02\n");
}

TEST(LogStore, KeepsTheLastBytesAndReadsFromTheFirstKeptOne) {
  testing::TempDatabase t;
  const int64_t run = t.make_run(t.make_case());
  ASSERT_TRUE(append(t, run, 1, 0, "0123456789", /*keep=*/6).is_ok());
  ASSERT_TRUE(append(t, run, 1, 10, "abcd", /*keep=*/6).is_ok());
  const LogText log = read(t, run, 1, 0);
  EXPECT_EQ(log.total_bytes, 14);
  EXPECT_EQ(log.offset, 8);  // bytes 0..7 dropped
  EXPECT_EQ(log.text, "89abcd");
  EXPECT_EQ(read(t, run, 1, 12, 1).text, "c");  // from an offset, at most max_bytes
  EXPECT_EQ(read(t, run, 1, 99).text, "");       // beyond the end: nothing, at the end
}

TEST(LogStore, AttemptsHaveTheirOwnLogsAndZeroMeansTheLatest) {
  testing::TempDatabase t;
  const int64_t run = t.make_run(t.make_case());
  EXPECT_EQ(read(t, run, 0, 0).attempt, 0);  // none yet
  ASSERT_TRUE(append(t, run, 1, 0, "first attempt\n").is_ok());
  ASSERT_TRUE(append(t, run, 2, 0, "second attempt\n").is_ok());
  EXPECT_EQ(read(t, run, 0, 0).text, "second attempt\n");
  EXPECT_EQ(read(t, run, 1, 0).text, "first attempt\n");
}

}  // namespace
}  // namespace seaprop::server
