#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <thread>

#include "server/queue/job_queue.h"
#include "server_test_db.h"

namespace seaprop::server {
namespace {

struct FakeClock {
  std::atomic<int64_t> ms{1'000'000};
  JobQueue::Clock fn() {
    return [this] { return ms.load(); };
  }
};

TEST(JobQueue, TwoThreadsAcquireEveryRunExactlyOnce) {
  testing::TempDatabase t;
  const int64_t c = t.make_case();
  constexpr int kRuns = 60;
  for (int i = 0; i < kRuns; ++i) t.make_run(c);
  JobQueue q(t.db(), QueueOptions{});
  std::vector<int64_t> got[2];
  auto worker = [&](int w) {
    for (;;) {
      auto g = q.try_acquire("w" + std::to_string(w), {"ad"}, "test");
      ASSERT_TRUE(g.is_ok()) << g.status().message();
      if (!g->has_value()) return;
      got[w].push_back((*g)->run.id);
    }
  };
  std::thread a(worker, 0), b(worker, 1);
  a.join();
  b.join();
  std::multiset<int64_t> all(got[0].begin(), got[0].end());
  all.insert(got[1].begin(), got[1].end());
  EXPECT_EQ(all.size(), static_cast<size_t>(kRuns));
  EXPECT_EQ(std::set<int64_t>(all.begin(), all.end()).size(), static_cast<size_t>(kRuns));
}

TEST(JobQueue, AcquiresByPriorityThenFifoAndOnlySupportedModels) {
  testing::TempDatabase t;
  const int64_t c = t.make_case();
  const int64_t low = t.make_run(c, "ad", 0);
  const int64_t blade = t.make_run(c, "blade", 10);
  const int64_t high1 = t.make_run(c, "ad", 5);
  const int64_t high2 = t.make_run(c, "ad", 5);
  JobQueue q(t.db(), QueueOptions{});
  std::vector<int64_t> order;
  for (int i = 0; i < 4; ++i) {
    auto g = q.try_acquire("w", {"ad"}, "v");
    ASSERT_TRUE(g.is_ok());
    if (!g->has_value()) break;
    order.push_back((*g)->run.id);
  }
  EXPECT_EQ(order, (std::vector<int64_t>{high1, high2, low}));
  EXPECT_EQ(t.run(blade).state, RunState::kQueued);
}

TEST(JobQueue, ExpiredLeaseIsRequeuedWithNextAttemptUntilTheLimitThenFails) {
  testing::TempDatabase t;
  const int64_t run = t.make_run(t.make_case(), "ad", 0, /*max_attempts=*/2);
  FakeClock clock;
  JobQueue q(t.db(), QueueOptions{1000, 300}, clock.fn());

  auto g1 = q.try_acquire("w1", {"ad"}, "v");
  ASSERT_TRUE(g1.is_ok() && g1->has_value());
  EXPECT_EQ((*g1)->run.attempt, 1);
  clock.ms += 999;
  EXPECT_TRUE(q.reap_expired()->empty());  // not expired yet
  ASSERT_TRUE(q.heartbeat(run, (*g1)->run.lease_id).is_ok());
  clock.ms += 1001;  // past the renewed expiry
  EXPECT_EQ(*q.reap_expired(), std::vector<int64_t>{run});
  EXPECT_EQ(t.run(run).state, RunState::kQueued);
  // The old lease is gone: its holder gets ABORTED.
  EXPECT_EQ(q.heartbeat(run, (*g1)->run.lease_id).status().code(), StatusCode::kAborted);

  auto g2 = q.try_acquire("w2", {"ad"}, "v");
  ASSERT_TRUE(g2.is_ok() && g2->has_value());
  EXPECT_EQ((*g2)->run.attempt, 2);
  clock.ms += 1001;
  EXPECT_EQ(*q.reap_expired(), std::vector<int64_t>{run});
  const RunRecord r = t.run(run);
  EXPECT_EQ(r.state, RunState::kFailed);
  EXPECT_NE(r.error.find("expired"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("w2"), std::string::npos) << r.error;
}

TEST(JobQueue, CancelQueuedRunEndsAtOnceAndRunningRunOnHeartbeat) {
  testing::TempDatabase t;
  const int64_t c = t.make_case();
  const int64_t running = t.make_run(c, "ad", 1);
  const int64_t queued = t.make_run(c, "ad", 0);
  JobQueue q(t.db(), QueueOptions{});
  auto g = q.try_acquire("w", {"ad"}, "v");
  ASSERT_TRUE(g.is_ok() && g->has_value());
  ASSERT_EQ((*g)->run.id, running);

  EXPECT_EQ(q.cancel(queued)->state, RunState::kCancelled);
  EXPECT_EQ(q.cancel(queued).status().code(), StatusCode::kFailedPrecondition);

  EXPECT_EQ(q.cancel(running)->state, RunState::kRunning);
  auto hb = q.heartbeat(running, (*g)->run.lease_id);
  ASSERT_TRUE(hb.is_ok());
  EXPECT_TRUE(hb->cancel_requested);
  auto done = q.fail(running, (*g)->run.lease_id, "cancelled by user", true);
  ASSERT_TRUE(done.is_ok());
  EXPECT_EQ(done->state, RunState::kCancelled);
}

TEST(JobQueue, CompleteChecksTheFinalStepCount) {
  testing::TempDatabase t;
  const int64_t run = t.make_run(t.make_case());
  JobQueue q(t.db(), QueueOptions{});
  auto g = q.try_acquire("w", {"ad"}, "v");
  ASSERT_TRUE(g.is_ok() && g->has_value());
  EXPECT_EQ(q.complete(run, (*g)->run.lease_id, "{}", 10).status().code(), StatusCode::kFailedPrecondition);
  auto ok = q.complete(run, (*g)->run.lease_id, "{\"a\":1}", 0);
  ASSERT_TRUE(ok.is_ok()) << ok.status().message();
  EXPECT_EQ(ok->state, RunState::kSucceeded);
  EXPECT_TRUE(ok->has_summary);
}

}  // namespace
}  // namespace seaprop::server
