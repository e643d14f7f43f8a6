#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <future>
#include <set>
#include <thread>

#include "server/queue/job_queue.h"
#include "server/storage/sample_store.h"
#include "tests/server/server_test_db.h"

namespace seaprop::server {
namespace {

// A worker offering the "ad" model at physics version `physics`.
WorkerOffer offer(const std::string& worker_id, int physics = 1) {
  return WorkerOffer{worker_id, {"ad"}, "test-build physics " + std::to_string(physics), physics, {}};
}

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
      auto g = q.try_acquire(offer("w" + std::to_string(w)));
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
    auto g = q.try_acquire(offer("w"));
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

  auto g1 = q.try_acquire(offer("w1"));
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

  auto g2 = q.try_acquire(offer("w2"));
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
  auto g = q.try_acquire(offer("w"));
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
  auto g = q.try_acquire(offer("w"));
  ASSERT_TRUE(g.is_ok() && g->has_value());
  EXPECT_EQ(q.complete(run, (*g)->run.lease_id, "{}", 10).status().code(), StatusCode::kFailedPrecondition);
  auto ok = q.complete(run, (*g)->run.lease_id, "{\"a\":1}", 0);
  ASSERT_TRUE(ok.is_ok()) << ok.status().message();
  EXPECT_EQ(ok->state, RunState::kSucceeded);
  EXPECT_TRUE(ok->has_summary);
}

// The queue's statements select by state with literals from RunState; the
// partial indexes of migrations/0001 are written with numbers. SQLite uses
// such an index only when the literal implies its WHERE clause, so the plan
// shows whether the two still agree.
std::string query_plan(testing::TempDatabase& t, const std::string& sql) {
  std::string plan;
  EXPECT_TRUE(t.db().read([&](Connection& c) {
    auto st = c.prepare("EXPLAIN QUERY PLAN " + sql);
    if (!st.is_ok()) return st.status();
    for (;;) {
      auto row = (*st)->step();
      if (!row.is_ok()) return row.status();
      if (!*row) return Status::ok();
      plan += (*st)->column_text(3) + "\n";
    }
  }).is_ok());
  return plan;
}

TEST(JobQueue, StateLiteralsMatchThePartialIndexesOfTheMigrations) {
  testing::TempDatabase t;
  const std::string queued = query_plan(t, "SELECT id FROM runs WHERE state = " + state_sql(RunState::kQueued) +
                                               " AND model IN ('ad') ORDER BY priority DESC, id LIMIT 1");
  EXPECT_NE(queued.find("runs_queue"), std::string::npos) << queued;
  const std::string leased =
      query_plan(t, "SELECT id FROM runs WHERE state = " + state_sql(RunState::kRunning) + " AND lease_expires_ms < 5");
  EXPECT_NE(leased.find("runs_lease"), std::string::npos) << leased;
  // And the check can fail: another state's literal cannot use the index.
  const std::string other = query_plan(t, "SELECT id FROM runs WHERE state = " + state_sql(RunState::kFailed) +
                                              " AND model IN ('ad') ORDER BY priority DESC, id LIMIT 1");
  EXPECT_EQ(other.find("runs_queue"), std::string::npos) << other;
}

// What the first attempt leaves behind: 40 samples of one channel and a
// checkpoint at step 30, then a lost lease (the run is QUEUED again).
void run_first_attempt_and_lose_it(testing::TempDatabase& t, JobQueue& q, FakeClock& clock, int64_t run) {
  auto g = q.try_acquire(offer("w1", 1));
  ASSERT_TRUE(g.is_ok() && g->has_value());
  ASSERT_TRUE(t.db().write([&](Connection& c) {
    Status s = set_channels(c, run, {{"thrust", "N", ""}});
    if (!s.is_ok()) return s;
    SampleRows rows;
    rows.channel_count = 1;
    for (int i = 0; i < 40; ++i) {
      rows.times_s.push_back(0.01 * i);
      rows.values.push_back(10.0 + i);
    }
    auto appended = append_samples(c, run, rows);
    if (!appended.is_ok()) return appended.status();
    return save_checkpoint(c, run, 1, 30, "state at 30", clock.ms);
  }).is_ok());
  clock.ms += 20'000;  // past the lease
  ASSERT_EQ(*q.reap_expired(), std::vector<int64_t>{run});
}

std::vector<EventRecord> events_of(testing::TempDatabase& t, int64_t run) {
  std::vector<EventRecord> out;
  EXPECT_TRUE(t.db().read([&](Connection& c) {
    auto e = list_events(c, run);
    if (!e.is_ok()) return e.status();
    out = *e;
    return Status::ok();
  }).is_ok());
  return out;
}

TEST(JobQueue, WorkerOfTheSamePhysicsVersionResumesFromTheCheckpoint) {
  testing::TempDatabase t;
  const int64_t run = t.make_run(t.make_case());
  FakeClock clock;
  JobQueue q(t.db(), QueueOptions{}, clock.fn());
  run_first_attempt_and_lose_it(t, q, clock, run);

  auto g = q.try_acquire(offer("w2", 1));
  ASSERT_TRUE(g.is_ok() && g->has_value());
  ASSERT_TRUE((*g)->checkpoint.has_value());
  EXPECT_EQ((*g)->checkpoint->step, 30);
  EXPECT_EQ((*g)->checkpoint->physics_version, 1);
  EXPECT_EQ((*g)->checkpoint->engine_version, "test-build physics 1");
  EXPECT_EQ((*g)->run.stored_steps, 40);
  EXPECT_EQ((*g)->run.physics_version, 1);
  for (const auto& e : events_of(t, run)) EXPECT_NE(e.kind, "restarted") << e.message;
}

TEST(JobQueue, CheckpointOfAnotherPhysicsVersionIsRefusedAndTheRunRestartsFromZero) {
  testing::TempDatabase t;
  const int64_t run = t.make_run(t.make_case());
  FakeClock clock;
  JobQueue q(t.db(), QueueOptions{}, clock.fn());
  std::vector<std::string> emitted;
  q.set_event_sink([&](const EventRecord& e, RunState) { emitted.push_back(e.kind); });
  run_first_attempt_and_lose_it(t, q, clock, run);

  auto g = q.try_acquire(offer("w2", 2));
  ASSERT_TRUE(g.is_ok() && g->has_value());
  EXPECT_FALSE((*g)->checkpoint.has_value());
  EXPECT_EQ((*g)->run.stored_steps, 0);
  EXPECT_TRUE((*g)->run.channels.empty());
  EXPECT_EQ((*g)->run.attempt, 2);
  EXPECT_EQ((*g)->run.physics_version, 2);
  EXPECT_EQ((*g)->run.engine_version, "test-build physics 2");
  ASSERT_TRUE(t.db().read([&](Connection& c) {
    auto rows = read_samples(c, run, 0, 1000);
    if (!rows.is_ok()) return rows.status();
    EXPECT_EQ(rows->rows(), 0);
    return Status::ok();
  }).is_ok());

  const std::vector<EventRecord> events = events_of(t, run);
  const auto restarted = std::find_if(events.begin(), events.end(), [](const auto& e) { return e.kind == "restarted"; });
  ASSERT_NE(restarted, events.end());
  EXPECT_EQ(restarted->attempt, 2);
  for (const char* says : {"step 0", "physics version 2", "40 stored samples", "checkpoint at step 30",
                           "physics version 1 (test-build physics 1)", "dropped"})
    EXPECT_NE(restarted->message.find(says), std::string::npos) << says << " not in: " << restarted->message;
  // Watchers hear it before the lease.
  const auto at = std::find(emitted.begin(), emitted.end(), "restarted");
  ASSERT_NE(at, emitted.end());
  EXPECT_EQ(*(at + 1), "leased");

  // The new attempt's own samples are accepted from step 0.
  ASSERT_TRUE(t.db().write([&](Connection& c) {
    Status s = set_channels(c, run, {{"thrust", "N", ""}, {"torque", "N m", ""}});
    if (!s.is_ok()) return s;
    SampleRows rows;
    rows.channel_count = 2;
    rows.times_s = {0.0};
    rows.values = {1.0, 2.0};
    auto appended = append_samples(c, run, rows);
    if (!appended.is_ok()) return appended.status();
    EXPECT_EQ(appended->accepted_rows, 1);
    return Status::ok();
  }).is_ok());
}

// A worker offering builtin "ad" and openfoam "ad" on up to `ranks` ranks.
WorkerOffer cfd_offer(const std::string& worker_id, int ranks) {
  WorkerOffer o = offer(worker_id);
  o.backends = {{"builtin", {"ad", "blade"}, 1}, {"openfoam", {"ad"}, ranks}};
  return o;
}

TEST(JobQueue, ARunGoesOnlyToAWorkerOfferingItsBackendModelAndRanks) {
  testing::TempDatabase t;
  const int64_t c = t.make_case();
  const int64_t cfd4 = t.make_run(c, "ad", 10, 3, {"openfoam", "coarse", 4});
  const int64_t cfd1 = t.make_run(c, "ad", 5, 3, {"openfoam", "medium", 1});
  const int64_t builtin = t.make_run(c, "ad", 0);
  JobQueue q(t.db(), QueueOptions{});

  // A worker from before backends (models only) is a builtin worker on one rank.
  auto legacy = q.try_acquire(offer("old"));
  ASSERT_TRUE(legacy.is_ok() && legacy->has_value());
  EXPECT_EQ((*legacy)->run.id, builtin);

  // Two ranks: the 1-rank CFD run (lower priority than the 4-rank one, which waits).
  auto two = q.try_acquire(cfd_offer("cfd2", 2));
  ASSERT_TRUE(two.is_ok() && two->has_value());
  EXPECT_EQ((*two)->run.id, cfd1);
  EXPECT_EQ((*two)->run.backend, (RunBackend{"openfoam", "medium", 1}));
  auto none = q.try_acquire(cfd_offer("cfd2", 2));
  ASSERT_TRUE(none.is_ok());
  EXPECT_FALSE(none->has_value());
  EXPECT_EQ(t.run(cfd4).state, RunState::kQueued);

  // Ranks compare as numbers: 16 >= 4 (as text "16" < "4").
  auto sixteen = q.try_acquire(cfd_offer("cfd16", 16));
  ASSERT_TRUE(sixteen.is_ok() && sixteen->has_value());
  EXPECT_EQ((*sixteen)->run.id, cfd4);
}

TEST(JobQueue, AnOfferDecidesWhatItCanRunByBackendModelAndRanks) {
  const WorkerOffer w = cfd_offer("w", 2);
  EXPECT_TRUE(w.can_run({"openfoam", "coarse", 2}, "ad"));
  EXPECT_FALSE(w.can_run({"openfoam", "coarse", 3}, "ad"));
  EXPECT_FALSE(w.can_run({"openfoam", "coarse", 1}, "blade"));  // openfoam offered for ad only
  EXPECT_TRUE(w.can_run({"builtin", "", 1}, "blade"));
  EXPECT_FALSE(offer("old").can_run({"openfoam", "coarse", 1}, "ad"));
  EXPECT_TRUE(offer("old").can_run({"builtin", "", 1}, "ad"));
}

// At server shutdown an idle worker's long-poll returns at once, without a
// run, rather than holding the exit for its whole wait.
TEST(JobQueue, StopWaitingReturnsWaitingAndLaterAcquiresWithoutARun) {
  testing::TempDatabase t;
  JobQueue q(t.db(), QueueOptions{});
  constexpr int kOneMinute = 60'000;
  auto waiting = std::async(std::launch::async, [&] { return q.acquire(offer("idle"), kOneMinute); });
  // The call is waiting (an empty queue) until stop_waiting(); a deadline far
  // below its minute tells a return from a wait that ran out.
  EXPECT_EQ(waiting.wait_for(std::chrono::milliseconds(100)), std::future_status::timeout);
  q.stop_waiting();
  ASSERT_EQ(waiting.wait_for(std::chrono::seconds(20)), std::future_status::ready);
  auto first = waiting.get();
  ASSERT_TRUE(first.is_ok()) << first.status().message();
  EXPECT_FALSE(first->has_value());
  auto later = std::async(std::launch::async, [&] { return q.acquire(offer("late"), kOneMinute); });
  ASSERT_EQ(later.wait_for(std::chrono::seconds(20)), std::future_status::ready);
  EXPECT_FALSE(later.get()->has_value());
}

}  // namespace
}  // namespace seaprop::server
