// GroupCommit (server/storage/group_commit.h): batches that queue while a
// transaction commits share the next one, and a failing batch fails alone.
// The queueing is made certain, not timed: a write held open on the
// database keeps the first group's leader waiting until every batch of the
// test has queued behind it.
#include <gtest/gtest.h>

#include <thread>

#include "server/storage/group_commit.h"
#include "tests/server/held_write.h"
#include "tests/server/server_test_db.h"

namespace seaprop::server {
namespace {

using testing::HeldWrite;
using testing::rows_of;
using testing::wait_until;

class GroupCommitTest : public ::testing::Test {
 protected:
  // Counts the writer connection's commits (SQLite's commit hook), the
  // held write's included.
  void SetUp() override {
    ASSERT_TRUE(t_.db().with_writer([&](Connection& c) {
      sqlite3_commit_hook(c.raw(), [](void* n) { ++*static_cast<int*>(n); return 0; }, &commits_);
      return Status::ok();
    }).is_ok());
  }
  // A RUNNING run leased as `lease`, without channels (its first batch sets them).
  int64_t leased_run(const std::string& lease) {
    const int64_t id = t_.make_run(t_.make_case("c" + lease));
    EXPECT_TRUE(t_.db().write([&](Connection& c) {
      return c.exec("UPDATE runs SET state = " + state_sql(RunState::kRunning) + ", lease_id = '" + lease +
                    "' WHERE id = " + std::to_string(id));
    }).is_ok());
    return id;
  }
  static BatchToIngest batch_of(int64_t run, const std::string& lease) {
    return BatchToIngest{run, lease, {{"a", "N", ""}, {"b", "N", ""}}, rows_of(0, 10)};
  }
  // Ingests `batches` through group_: the first leads a group alone while
  // a held write keeps it from committing; the rest queue behind it.
  std::vector<Result<IngestResult>> ingest_behind_a_held_write(const std::vector<BatchToIngest>& batches) {
    HeldWrite held(t_.db());
    std::vector<Result<IngestResult>> results(batches.size(), Status::internal("not run"));
    std::vector<std::thread> pushers;
    for (std::size_t i = 0; i < batches.size(); ++i) {
      pushers.emplace_back([&, i] { results[i] = group_.ingest(t_.db(), batches[i]); });
      wait_until([&] { return group_.queued() == i + 1; });  // in this order
    }
    held.release();
    for (auto& p : pushers) p.join();
    return results;
  }
  testing::TempDatabase t_;
  GroupCommit group_;
  int commits_ = 0;
};

TEST_F(GroupCommitTest, BatchesQueuedDuringACommitShareTheNextTransaction) {
  std::vector<BatchToIngest> batches;
  for (const char* lease : {"l1", "l2", "l3", "l4"}) batches.push_back(batch_of(leased_run(lease), lease));
  commits_ = 0;
  const auto results = ingest_behind_a_held_write(batches);
  for (std::size_t i = 0; i < results.size(); ++i) {
    ASSERT_TRUE(results[i].is_ok()) << i << ": " << results[i].status().message();
    EXPECT_EQ(results[i]->appended.accepted_rows, 10);
    EXPECT_EQ(results[i]->appended.stored_steps, 10);
    EXPECT_EQ(t_.run(batches[i].run_id).stored_steps, 10);
  }
  // The leader alone (it took its group before the others came), then the
  // three that queued behind it in one transaction.
  EXPECT_EQ(group_.counts().groups, 2);
  EXPECT_EQ(group_.counts().batches, 4);
  EXPECT_EQ(commits_, 3);  // the held write, the leader's, the three's
}

TEST_F(GroupCommitTest, ABatchWithALostLeaseFailsAloneAndTheRestOfItsGroupIsStored) {
  const int64_t lost = leased_run("l2");
  std::vector<BatchToIngest> batches = {batch_of(leased_run("l1"), "l1"), batch_of(lost, "stale"),
                                        batch_of(leased_run("l3"), "l3")};
  commits_ = 0;
  const auto results = ingest_behind_a_held_write(batches);
  ASSERT_TRUE(results[0].is_ok()) << results[0].status().message();
  ASSERT_FALSE(results[1].is_ok());
  EXPECT_EQ(results[1].status().code(), StatusCode::kAborted) << results[1].status().message();
  ASSERT_TRUE(results[2].is_ok()) << results[2].status().message();
  EXPECT_EQ(t_.run(batches[0].run_id).stored_steps, 10);
  EXPECT_EQ(t_.run(lost).stored_steps, 0);
  EXPECT_TRUE(t_.run(lost).channels.empty());  // its channel list went with its batch
  EXPECT_EQ(t_.run(batches[2].run_id).stored_steps, 10);
  EXPECT_EQ(group_.counts().groups, 2);
  // The held write, the leader's, then l3's alone: the shared transaction of
  // the stale and l3 batches rolled back, and the stale one's alone too.
  EXPECT_EQ(commits_, 3);
}

TEST_F(GroupCommitTest, ConsecutiveBatchesOfOneStreamShareOneTransactionAndKeepTheirOrder) {
  const int64_t run = leased_run("l1");
  std::vector<BatchToIngest> batches;
  for (int k = 0; k < 3; ++k) {
    batches.push_back(batch_of(run, "l1"));
    batches.back().rows = testing::rows_of(10 * k, 10);
    if (k > 0) batches.back().channels.clear();  // only a stream's first batch names them
  }
  commits_ = 0;
  const auto results = group_.ingest_all(t_.db(), {&batches[0], &batches[1], &batches[2]});
  ASSERT_EQ(results.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(results[k].is_ok()) << k << ": " << results[k].status().message();
    EXPECT_EQ(results[k]->appended.stored_steps, 10 * (k + 1));
  }
  EXPECT_EQ(t_.run(run).stored_steps, 30);
  EXPECT_EQ(commits_, 1);
  EXPECT_EQ(group_.counts().groups, 1);
  EXPECT_EQ(group_.counts().batches, 3);
}

}  // namespace
}  // namespace seaprop::server
