// ServerMetrics without a port: runs by state from a test database (as
// ListRuns pages them), the fan-out's watchers and their lag, lease expiries
// counted by the reaper and the queue wait of a requeued run.
#include "server/metrics/server_metrics.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "server/queue/job_queue.h"
#include "server/queue/lease_reaper.h"
#include "tests/server/server_test_db.h"
#include "tests/support/prometheus_text.h"

namespace seaprop::server {
namespace {

using seaprop::testing::prom_value;

// Storage that holds nothing: the fan-out tests below feed watchers live.
class EmptySource : public SampleSource {
 public:
  Result<SampleRows> read(int64_t, int64_t from_step, int64_t) override {
    SampleRows r;
    r.first_step = from_step;
    r.channel_count = 2;
    return r;
  }
  Result<bool> is_final(int64_t) override { return false; }
};

WorkerOffer ad_worker(const std::string& id) { return WorkerOffer{id, {"ad"}, "test physics 1", 1, {}}; }

// The runs ListRuns would page through with a state filter.
std::vector<RunRecord> runs_in(testing::TempDatabase& t, RunState state) {
  RunFilter f;
  f.state = state;
  f.limit = 1000;
  std::vector<RunRecord> out;
  Status s = t.db().read([&](Connection& conn) {
    ASSIGN_OR_RETURN(out, list_runs(conn, f));
    return Status::ok();
  });
  EXPECT_TRUE(s.is_ok()) << s.message();
  return out;
}

bool wait_for(const std::function<bool()>& condition) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

TEST(ServerMetrics, RunsByStateAgreeWithListRunsPerState) {
  testing::TempDatabase t;
  EmptySource source;
  SampleFanout fanout(source, FanoutOptions{});
  ServerMetrics metrics(t.db(), fanout);
  JobQueue queue(t.db(), QueueOptions{});
  const int64_t c = t.make_case();
  for (int i = 0; i < 5; ++i) t.make_run(c);
  // 5 runs: lease two, complete one of them, cancel a queued one.
  auto first = queue.try_acquire(ad_worker("w1"));
  auto second = queue.try_acquire(ad_worker("w2"));
  ASSERT_TRUE(first.is_ok() && first->has_value() && second.is_ok() && second->has_value());
  ASSERT_TRUE(queue.complete((*first)->run.id, (*first)->run.lease_id, "{}", std::nullopt).is_ok());
  ASSERT_TRUE(queue.cancel(runs_in(t, RunState::kQueued).front().id).is_ok());

  const std::string text = metrics.text();
  const std::map<RunState, int> expected = {{RunState::kQueued, 2},
                                            {RunState::kRunning, 1},
                                            {RunState::kSucceeded, 1},
                                            {RunState::kFailed, 0},
                                            {RunState::kCancelled, 1}};
  for (const auto& [state, count] : expected) {
    const size_t listed = runs_in(t, state).size();
    const auto shown = prom_value(text, "seaprop_runs", {{"state", run_state_name(state)}});
    ASSERT_TRUE(shown) << run_state_name(state) << "\n" << text;
    EXPECT_EQ(*shown, count) << run_state_name(state);
    EXPECT_EQ(*shown, static_cast<double>(listed)) << run_state_name(state);
  }
}

TEST(ServerMetrics, WatchersAndTheSlowestWatchersLagInSteps) {
  testing::TempDatabase t;
  EmptySource source;
  FanoutOptions options;
  options.buffer_rows = 150;
  SampleFanout fanout(source, options);
  ServerMetrics metrics(t.db(), fanout);
  EXPECT_EQ(prom_value(metrics.text(), "seaprop_watchers"), 0);

  // A watcher of a run with 40 stored steps starts 40 behind.
  auto reader = fanout.subscribe(7, 0, 40);
  auto idle = fanout.subscribe(7, 0, 40);
  ASSERT_TRUE(reader.is_ok() && idle.is_ok());
  std::string text = metrics.text();
  EXPECT_EQ(prom_value(text, "seaprop_watchers"), 2);
  EXPECT_EQ(prom_value(text, "seaprop_watcher_max_lag_steps"), 40);

  // 100 new steps: the reader takes them, the idle one falls 100 behind.
  fanout.publish(7, std::make_shared<const SampleRows>(testing::rows_of(0, 100)));
  auto item = (*reader)->next(std::chrono::milliseconds(1000));
  ASSERT_TRUE(item.is_ok());
  ASSERT_EQ(item->kind, WatchItem::Kind::kSamples);
  EXPECT_EQ((*reader)->next_step(), 100);
  text = metrics.text();
  EXPECT_EQ(prom_value(text, "seaprop_watcher_max_lag_steps"), 100);
  EXPECT_EQ(prom_value(text, "seaprop_watcher_buffer_overflows_total"), 0);

  // 100 more overflow the idle watcher's 150-row buffer.
  fanout.publish(7, std::make_shared<const SampleRows>(testing::rows_of(100, 100)));
  text = metrics.text();
  EXPECT_EQ(prom_value(text, "seaprop_watcher_max_lag_steps"), 200);
  EXPECT_EQ(prom_value(text, "seaprop_watcher_buffer_overflows_total"), 1);

  idle->reset();
  text = metrics.text();
  EXPECT_EQ(prom_value(text, "seaprop_watchers"), 1);
  EXPECT_EQ(prom_value(text, "seaprop_watcher_max_lag_steps"), 100);  // the reader has not taken 100..199
  reader->reset();
  EXPECT_EQ(prom_value(metrics.text(), "seaprop_watchers"), 0);
}

TEST(ServerMetrics, ReaperCountsExpiredLeasesAndTheRequeuedRunWaitsFromItsRequeue) {
  testing::TempDatabase t;
  EmptySource source;
  SampleFanout fanout(source, FanoutOptions{});
  ServerMetrics metrics(t.db(), fanout);
  std::atomic<int64_t> clock_ms{1'000'000};
  JobQueue queue(t.db(), QueueOptions{1000, 300}, [&] { return clock_ms.load(); });
  const int64_t c = t.make_case();
  t.make_run(c);
  t.make_run(c);
  ASSERT_TRUE(queue.try_acquire(ad_worker("w1"))->has_value());
  ASSERT_TRUE(queue.try_acquire(ad_worker("w2"))->has_value());
  EXPECT_EQ(prom_value(metrics.text(), "seaprop_lease_expiries_total"), 0);

  clock_ms += 1001;  // both leases past their expiry
  const int64_t requeued_at = clock_ms;
  {
    LeaseReaper reaper(queue, 10, &metrics);
    EXPECT_TRUE(wait_for([&] { return prom_value(metrics.text(), "seaprop_lease_expiries_total") == 2; }))
        << metrics.text();
  }
  clock_ms += 2500;
  auto again = queue.try_acquire(ad_worker("w3"));
  ASSERT_TRUE(again.is_ok() && again->has_value());
  EXPECT_EQ((*again)->run.attempt, 2);
  EXPECT_EQ((*again)->queued_since_ms, requeued_at);
  EXPECT_EQ((*again)->leased_ms - (*again)->queued_since_ms, 2500);
}

TEST(ServerMetrics, IngestCountersAndQueueWaitHistogram) {
  testing::TempDatabase t;
  EmptySource source;
  SampleFanout fanout(source, FanoutOptions{});
  ServerMetrics metrics(t.db(), fanout);
  metrics.ingested_batch(100, 0);
  metrics.ingested_batch(30, 20);
  metrics.leased(0.2);
  metrics.leased(7.0);
  const std::string text = metrics.text();
  EXPECT_EQ(prom_value(text, "seaprop_ingested_samples_total"), 130);
  EXPECT_EQ(prom_value(text, "seaprop_ingested_duplicate_samples_total"), 20);
  EXPECT_EQ(prom_value(text, "seaprop_ingested_batches_total"), 2);
  EXPECT_EQ(prom_value(text, "seaprop_queue_wait_seconds_count"), 2);
  EXPECT_DOUBLE_EQ(*prom_value(text, "seaprop_queue_wait_seconds_sum"), 7.2);
  EXPECT_EQ(prom_value(text, "seaprop_queue_wait_seconds_bucket", {{"le", "0.5"}}), 1);
  EXPECT_EQ(prom_value(text, "seaprop_queue_wait_seconds_bucket", {{"le", "10"}}), 2);
  EXPECT_NE(text.find("# HELP seaprop_ingested_samples_total "), std::string::npos);
}

}  // namespace
}  // namespace seaprop::server
