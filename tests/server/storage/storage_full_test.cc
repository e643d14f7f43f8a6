// A database capped with max_page_count (as storage.max_page_count does, and
// as a full disk behaves: both are SQLITE_FULL): a write beyond the cap is
// RESOURCE_EXHAUSTED naming the cap, its whole transaction rolls back, what
// was stored stays intact and readable, and once the cap is raised the same
// write succeeds.
#include <gtest/gtest.h>

#include "server/storage/sample_store.h"
#include "tests/server/server_test_db.h"

namespace seaprop::server {
namespace {

using testing::rows_of;

class StorageFull : public ::testing::Test {
 protected:
  void SetUp() override { run_ = t_.make_run_with_two_channels(); }
  int64_t page_count() {
    int64_t pages = 0;
    EXPECT_TRUE(t_.db().read([&](Connection& c) {
      ASSIGN_OR_RETURN(auto st, c.prepare("PRAGMA page_count"));
      RETURN_IF_ERROR(st->step());
      pages = st->column_int(0);
      return Status::ok();
    }).is_ok());
    return pages;
  }
  // Appends the batches in one transaction.
  Status append_in_one_write(const std::vector<SampleRows>& batches) {
    return t_.db().write([&](Connection& c) -> Status {
      for (const auto& rows : batches) RETURN_IF_ERROR(append_samples(c, run_, rows).status());
      return Status::ok();
    });
  }
  SampleRows stored() {
    SampleRows out;
    EXPECT_TRUE(t_.db().read([&](Connection& c) {
      ASSIGN_OR_RETURN(out, read_samples(c, run_, 0, 10'000'000));
      return Status::ok();
    }).is_ok());
    return out;
  }
  // Appends 1000-row batches until the cap refuses one; returns that error.
  Status fill(int64_t* stored_steps) {
    for (int batch = 0; batch < 1000; ++batch) {
      Status s = append_in_one_write({rows_of(*stored_steps, 1000)});
      if (!s.is_ok()) return s;
      *stored_steps += 1000;
    }
    return Status::internal("the cap never refused a write");
  }
  void reopen_with_cap(int64_t max_page_count) {
    DatabaseOptions capped;
    capped.max_page_count = max_page_count;
    t_.reopen(capped);
  }
  testing::TempDatabase t_;
  int64_t run_ = 0;
};

TEST_F(StorageFull, WriteBeyondTheCapIsResourceExhaustedNamingTheCap) {
  const int64_t cap = page_count() + 4;
  reopen_with_cap(cap);
  int64_t steps = 0;
  const Status full = fill(&steps);
  ASSERT_EQ(full.code(), StatusCode::kResourceExhausted) << full.message();
  EXPECT_TRUE(is_storage_full(full));
  EXPECT_NE(full.message().find("storage.max_page_count=" + std::to_string(cap)), std::string::npos) << full.message();
  EXPECT_NE(full.message().find(t_.path()), std::string::npos) << full.message();
  EXPECT_NE(full.message().find("rolled back"), std::string::npos) << full.message();
  EXPECT_GT(steps, 0);
}

TEST_F(StorageFull, FailedTransactionRollsBackWholeAndStoredDataStaysIntact) {
  reopen_with_cap(page_count() + 4);
  int64_t steps = 0;
  ASSERT_TRUE(is_storage_full(fill(&steps)));
  // A small batch that fits, then one that does not, in one transaction:
  // neither is stored.
  const Status s = append_in_one_write({rows_of(steps, 10), rows_of(steps + 10, 20000)});
  ASSERT_TRUE(is_storage_full(s)) << s.message();
  EXPECT_EQ(t_.run(run_).stored_steps, steps);
  const SampleRows after = stored();
  const SampleRows expected = rows_of(0, steps);
  EXPECT_EQ(after.times_s, expected.times_s);
  EXPECT_EQ(after.values, expected.values);
  EXPECT_TRUE(t_.db().quick_check().is_ok());
}

TEST_F(StorageFull, RaisedCapAcceptsTheRefusedWriteOnce) {
  reopen_with_cap(page_count() + 4);
  int64_t steps = 0;
  ASSERT_TRUE(is_storage_full(fill(&steps)));
  // The worker re-sends from its last acknowledged step; rows before are duplicates.
  reopen_with_cap(0);
  ASSERT_TRUE(append_in_one_write({rows_of(steps - 500, 1500)}).is_ok());
  const SampleRows after = stored();
  const SampleRows expected = rows_of(0, steps + 1000);
  EXPECT_EQ(after.times_s, expected.times_s);
  EXPECT_EQ(after.values, expected.values);
}

TEST_F(StorageFull, OtherWritesAreRefusedTheSameWay) {
  reopen_with_cap(page_count() + 4);
  int64_t steps = 0;
  ASSERT_TRUE(is_storage_full(fill(&steps)));
  const std::string big_blob(1 << 20, 'x');  // larger than the free pages
  const Status checkpoint = t_.db().write([&](Connection& c) {
    return save_checkpoint(c, run_, 1, steps, big_blob, now_ms());
  });
  EXPECT_TRUE(is_storage_full(checkpoint)) << checkpoint.message();
}

TEST(StorageFullStatus, OnlyTheStorageMessageIsStorageFull) {
  EXPECT_FALSE(is_storage_full(Status::resource_exhausted("limits.batch_samples: the batch has 9 rows, limit 8")));
  EXPECT_FALSE(is_storage_full(Status::internal("storage full: not this code")));
}

}  // namespace
}  // namespace seaprop::server
