#include <gtest/gtest.h>

#include "server/storage/sample_store.h"
#include "tests/server/server_test_db.h"

namespace seaprop::server {
namespace {

using testing::rows_of;

class Ingestion : public ::testing::Test {
 protected:
  void SetUp() override { run_ = t_.make_run_with_two_channels(); }
  Result<AppendResult> append(const SampleRows& rows) {
    AppendResult out;
    Status s = t_.db().write([&](Connection& c) {
      auto r = append_samples(c, run_, rows);
      if (!r.is_ok()) return r.status();
      out = std::move(r).value();
      return Status::ok();
    });
    if (!s.is_ok()) return s;
    return out;
  }
  SampleRows all() {
    SampleRows out;
    EXPECT_TRUE(t_.db().read([&](Connection& c) {
      auto r = read_samples(c, run_, 0, 1'000'000);
      if (!r.is_ok()) return r.status();
      out = std::move(r).value();
      return Status::ok();
    }).is_ok());
    return out;
  }
  testing::TempDatabase t_;
  int64_t run_ = 0;
};

TEST_F(Ingestion, DuplicateBatchIsDroppedWhole) {
  ASSERT_TRUE(append(rows_of(0, 100)).is_ok());
  auto again = append(rows_of(0, 100));
  ASSERT_TRUE(again.is_ok());
  EXPECT_EQ(again->accepted_rows, 0);
  EXPECT_EQ(again->duplicate_rows, 100);
  EXPECT_EQ(again->stored_steps, 100);
  EXPECT_EQ(all().rows(), 100);
}

TEST_F(Ingestion, OverlappingResumeStoresEachStepOnce) {
  ASSERT_TRUE(append(rows_of(0, 100)).is_ok());
  // A resumed attempt re-sends from its checkpoint at step 60.
  auto resumed = append(rows_of(60, 80));
  ASSERT_TRUE(resumed.is_ok());
  EXPECT_EQ(resumed->duplicate_rows, 40);
  EXPECT_EQ(resumed->accepted_rows, 40);
  EXPECT_EQ(resumed->new_rows.first_step, 100);
  const SampleRows got = all();
  ASSERT_EQ(got.rows(), 140);
  for (int64_t s = 0; s < 140; ++s) {
    EXPECT_EQ(got.values[2 * s], static_cast<double>(s));
    EXPECT_EQ(got.values[2 * s + 1], -static_cast<double>(s));
  }
  EXPECT_EQ(t_.run(run_).stored_steps, 140);
}

TEST_F(Ingestion, GapIsRefusedNamingTheExpectedStepAndStoresNothing) {
  ASSERT_TRUE(append(rows_of(0, 10)).is_ok());
  auto gap = append(rows_of(11, 5));
  ASSERT_FALSE(gap.is_ok());
  EXPECT_EQ(gap.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(gap.status().message().find("expected step 10"), std::string::npos) << gap.status().message();
  EXPECT_EQ(all().rows(), 10);
}

TEST_F(Ingestion, WrongChannelCountIsRefused) {
  SampleRows r = rows_of(0, 3);
  r.channel_count = 3;
  EXPECT_EQ(append(r).status().code(), StatusCode::kInvalidArgument);
}

TEST_F(Ingestion, ReadFromAStepInsideAChunk) {
  ASSERT_TRUE(append(rows_of(0, 50)).is_ok());
  ASSERT_TRUE(append(rows_of(50, 50)).is_ok());
  SampleRows part;
  ASSERT_TRUE(t_.db().read([&](Connection& c) {
    auto r = read_samples(c, run_, 45, 10);
    if (!r.is_ok()) return r.status();
    part = std::move(r).value();
    return Status::ok();
  }).is_ok());
  ASSERT_EQ(part.rows(), 10);
  EXPECT_EQ(part.first_step, 45);
  EXPECT_EQ(part.values[0], 45.0);
  EXPECT_EQ(part.values[2 * 9], 54.0);
}

// The ingest transaction of PushSamples (server/storage/sample_store.h):
// lease, channel list and rows in one write, all or nothing.
class IngestBatch : public ::testing::Test {
 protected:
  void SetUp() override {
    run_ = t_.make_run(t_.make_case());
    exec("UPDATE runs SET state = " + state_sql(RunState::kRunning) + ", lease_id = 'lease-1' WHERE id = " +
         std::to_string(run_));
  }
  void exec(const std::string& sql) {
    ASSERT_TRUE(t_.db().write([&](Connection& c) { return c.exec(sql); }).is_ok()) << sql;
  }
  Result<IngestResult> ingest(const std::string& lease, const std::vector<ChannelInfo>& channels,
                              const SampleRows& rows) {
    IngestResult out;
    RETURN_IF_ERROR(t_.db().write([&](Connection& c) -> Status {
      ASSIGN_OR_RETURN(out, ingest_batch(c, run_, lease, channels, rows));
      return Status::ok();
    }));
    return out;
  }
  RunRecord run() {
    RunRecord out;
    EXPECT_TRUE(t_.db().read([&](Connection& c) -> Status {
      ASSIGN_OR_RETURN(out, load_run(c, run_));
      return Status::ok();
    }).is_ok());
    return out;
  }
  const std::vector<ChannelInfo> channels_{{"a", "N", ""}, {"b", "N", ""}};
  testing::TempDatabase t_;
  int64_t run_ = 0;
};

TEST_F(IngestBatch, FirstBatchSetsTheChannelsAndLaterOnesAppendAndReportTheCancelFlag) {
  auto first = ingest("lease-1", channels_, rows_of(0, 10));
  ASSERT_TRUE(first.is_ok()) << first.status().message();
  EXPECT_EQ(first->appended.accepted_rows, 10);
  EXPECT_EQ(first->appended.stored_steps, 10);
  EXPECT_FALSE(first->cancel_requested);
  EXPECT_EQ(run().channels.size(), 2u);

  exec("UPDATE runs SET cancel_requested = 1 WHERE id = " + std::to_string(run_));
  auto second = ingest("lease-1", {}, rows_of(10, 5));
  ASSERT_TRUE(second.is_ok()) << second.status().message();
  EXPECT_EQ(second->appended.stored_steps, 15);
  EXPECT_TRUE(second->cancel_requested);
}

TEST_F(IngestBatch, AnotherLeaseIsAbortedAndStoresNothing) {
  auto stale = ingest("lease-0", channels_, rows_of(0, 10));
  ASSERT_FALSE(stale.is_ok());
  EXPECT_EQ(stale.status().code(), StatusCode::kAborted);
  EXPECT_NE(stale.status().message().find("lease_id"), std::string::npos) << stale.status().message();
  const RunRecord r = run();
  EXPECT_EQ(r.stored_steps, 0);
  EXPECT_TRUE(r.channels.empty());  // the channel list was not set either
}

TEST_F(IngestBatch, AChannelListThatDiffersFromTheStoredOneStoresNoneOfTheBatch) {
  ASSERT_TRUE(ingest("lease-1", channels_, rows_of(0, 10)).is_ok());
  auto renamed = ingest("lease-1", {{"a", "N", ""}, {"c", "N", ""}}, rows_of(10, 10));
  ASSERT_FALSE(renamed.is_ok());
  EXPECT_EQ(renamed.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ(run().stored_steps, 10);
  EXPECT_EQ(run().channels[1].name, "b");
}

}  // namespace
}  // namespace seaprop::server
