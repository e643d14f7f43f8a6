#include <gtest/gtest.h>

#include <mutex>
#include <thread>

#include "server/fanout/sample_fanout.h"

namespace seaprop::server {
namespace {

// An in-memory "database" of one run: commit() stores, then the test
// publishes (the server's order: commit, acknowledge, fan out).
class FakeSource : public SampleSource {
 public:
  Result<SampleRows> read(int64_t, int64_t from_step, int64_t max_rows) override {
    std::lock_guard lock(mu_);
    SampleRows out;
    out.first_step = from_step;
    out.channel_count = 1;
    for (int64_t s = from_step; s < static_cast<int64_t>(values_.size()) && out.rows() < max_rows; ++s) {
      out.times_s.push_back(static_cast<double>(s));
      out.values.push_back(values_[s]);
    }
    ++reads_;
    max_rows_asked_.push_back(max_rows);
    return out;
  }
  Result<bool> is_final(int64_t) override {
    std::lock_guard lock(mu_);
    return final_;
  }
  std::shared_ptr<const SampleRows> commit(int64_t n) {
    std::lock_guard lock(mu_);
    auto rows = std::make_shared<SampleRows>();
    rows->first_step = static_cast<int64_t>(values_.size());
    rows->channel_count = 1;
    for (int64_t i = 0; i < n; ++i) {
      const auto s = static_cast<int64_t>(values_.size());
      values_.push_back(static_cast<double>(s) * 10.0);
      rows->times_s.push_back(static_cast<double>(s));
      rows->values.push_back(static_cast<double>(s) * 10.0);
    }
    return rows;
  }
  void finish() {
    std::lock_guard lock(mu_);
    final_ = true;
  }
  int reads() {
    std::lock_guard lock(mu_);
    return reads_;
  }
  // max_rows of each read() so far, in order.
  std::vector<int64_t> max_rows_asked() {
    std::lock_guard lock(mu_);
    return max_rows_asked_;
  }

 private:
  std::mutex mu_;
  std::vector<double> values_;
  bool final_ = false;
  int reads_ = 0;
  std::vector<int64_t> max_rows_asked_;
};

constexpr int64_t kRun = 7;

// Reads the watcher to its final item; returns every step seen, in order.
std::vector<int64_t> drain(Watcher& w) {
  std::vector<int64_t> steps;
  for (;;) {
    auto item = w.next(std::chrono::seconds(10));
    EXPECT_TRUE(item.is_ok());
    if (!item.is_ok() || item->kind == WatchItem::Kind::kTimeout) {
      ADD_FAILURE() << "watcher timed out";
      return steps;
    }
    if (item->kind == WatchItem::Kind::kFinal) return steps;
    if (item->kind != WatchItem::Kind::kSamples) continue;
    for (int64_t i = 0; i < item->rows->rows(); ++i) {
      const int64_t step = item->rows->first_step + i;
      EXPECT_EQ(item->rows->values[i], static_cast<double>(step) * 10.0);
      steps.push_back(step);
    }
  }
}

void expect_each_step_once(const std::vector<int64_t>& steps, int64_t from, int64_t end) {
  ASSERT_EQ(static_cast<int64_t>(steps.size()), end - from);
  for (size_t i = 0; i < steps.size(); ++i) ASSERT_EQ(steps[i], from + static_cast<int64_t>(i));
}

TEST(SampleFanout, ReplayThenLiveHasNoGapAndNoDuplicate) {
  FakeSource src;
  SampleFanout fanout(src, FanoutOptions{1000, 64, 8});
  fanout.publish(kRun, src.commit(250));  // before anyone watches
  auto w = fanout.subscribe(kRun, 30);
  ASSERT_TRUE(w.is_ok());
  // Ingestion continues while the watcher replays: commits land both in the
  // source and in the live buffer; the watcher must merge them exactly.
  std::thread producer([&] {
    for (int i = 0; i < 100; ++i) fanout.publish(kRun, src.commit(7));
    src.finish();
    fanout.publish_final(kRun);
  });
  const std::vector<int64_t> steps = drain(**w);
  producer.join();
  expect_each_step_once(steps, 30, 250 + 700);
}

TEST(SampleFanout, SlowWatcherFallsBackToStorageAndCatchesUpWithoutBlockingIngestion) {
  FakeSource src;
  // A live buffer of 50 rows: a watcher that does not read overflows it.
  SampleFanout fanout(src, FanoutOptions{50, 16, 8});
  auto w = fanout.subscribe(kRun, 0);
  ASSERT_TRUE(w.is_ok());
  // Publishing never waits for the watcher, even though it reads nothing.
  for (int i = 0; i < 200; ++i) fanout.publish(kRun, src.commit(10));
  EXPECT_GE((*w)->lag_count(), 1);
  std::thread producer([&] {
    for (int i = 0; i < 50; ++i) fanout.publish(kRun, src.commit(3));
    src.finish();
    fanout.publish_final(kRun);
  });
  const std::vector<int64_t> steps = drain(**w);
  producer.join();
  expect_each_step_once(steps, 0, 2000 + 150);
  EXPECT_GT(src.reads(), 1);
}

TEST(SampleFanout, WatcherOfAFinishedRunGetsStoredSamplesThenFinal) {
  FakeSource src;
  SampleFanout fanout(src, FanoutOptions{});
  src.commit(40);
  src.finish();
  auto w = fanout.subscribe(kRun, 25);  // a resumed watcher: from its last step + 1
  ASSERT_TRUE(w.is_ok());
  expect_each_step_once(drain(**w), 25, 40);
}

TEST(SampleFanout, WatchersPerRunAreBounded) {
  FakeSource src;
  SampleFanout fanout(src, FanoutOptions{100, 64, 2});
  auto a = fanout.subscribe(kRun, 0), b = fanout.subscribe(kRun, 0);
  ASSERT_TRUE(a.is_ok() && b.is_ok());
  auto c = fanout.subscribe(kRun, 0);
  EXPECT_EQ(c.status().code(), StatusCode::kResourceExhausted);
  a.value().reset();
  EXPECT_TRUE(fanout.subscribe(kRun, 0).is_ok());
}

// SIGTERM: a watcher blocked waiting for live samples, and one in the middle
// of a long catch-up from storage, both return kShutdown at once (the wait is
// 60 s, so only the shutdown can end it in time); new watchers are refused.
TEST(SampleFanout, ShutdownEndsBlockedAndCatchingUpWatchersAndRefusesNewOnes) {
  FakeSource src;
  SampleFanout fanout(src, FanoutOptions{1000, 10, 8, /*replay_burst_rows=*/0});
  src.commit(500);
  auto live = fanout.subscribe(kRun, 500);       // nothing beyond: waits live
  auto replaying = fanout.subscribe(kRun, 0);    // 50 reads of 10 rows to go
  ASSERT_TRUE(live.is_ok() && replaying.is_ok());
  auto first = (*replaying)->next(std::chrono::seconds(60));
  ASSERT_TRUE(first.is_ok());
  ASSERT_EQ(first->kind, WatchItem::Kind::kSamples);
  WatchItem::Kind live_kind = WatchItem::Kind::kSamples;
  std::thread blocked([&] {
    auto item = (*live)->next(std::chrono::seconds(60));
    if (item.is_ok()) live_kind = item->kind;
  });
  // Let the thread block in next() (if it has not yet, the flag is seen on entry).
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  fanout.shutdown();
  blocked.join();
  EXPECT_EQ(live_kind, WatchItem::Kind::kShutdown);
  auto next = (*replaying)->next(std::chrono::seconds(60));
  ASSERT_TRUE(next.is_ok());
  EXPECT_EQ(next->kind, WatchItem::Kind::kShutdown);
  EXPECT_EQ(fanout.subscribe(kRun, 0).status().code(), StatusCode::kUnavailable);
}

// The fake's rows are 1 channel: 2 doubles, 16 bytes a row.
constexpr int64_t kRowBytes = 16;

// Takes the watcher's next item, which must be samples.
std::shared_ptr<const SampleRows> next_rows(Watcher& w) {
  auto item = w.next(std::chrono::seconds(10));
  EXPECT_TRUE(item.is_ok());
  if (!item.is_ok() || item->kind != WatchItem::Kind::kSamples) {
    ADD_FAILURE() << "expected samples";
    return nullptr;
  }
  return item->rows;
}

TEST(SampleFanout, LateWatcherReplaysInBurstReadsWhoseBytesComeBackWhenTheRowsAreDropped) {
  FakeSource src;
  SampleFanout fanout(src, FanoutOptions{1000, 10, 8, 100, 100 * kRowBytes});
  src.commit(1000);
  src.finish();
  auto w = fanout.subscribe(kRun, 0);
  ASSERT_TRUE(w.is_ok());
  // The first read is small (it tells the row size), the next ones bursts.
  auto first = next_rows(**w);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->rows(), 10);
  EXPECT_EQ(fanout.replay_budget_in_use_bytes(), 0);
  auto burst = next_rows(**w);
  ASSERT_TRUE(burst);
  EXPECT_EQ(burst->first_step, 10);
  EXPECT_EQ(burst->rows(), 100);
  EXPECT_EQ(fanout.replay_budget_in_use_bytes(), 100 * kRowBytes);
  burst.reset();  // the caller has written every message of it
  EXPECT_EQ(fanout.replay_budget_in_use_bytes(), 0);
  std::vector<int64_t> steps;
  for (int64_t s = 0; s < 110; ++s) steps.push_back(s);
  for (int64_t s : drain(**w)) steps.push_back(s);
  expect_each_step_once(steps, 0, 1000);
  EXPECT_EQ(fanout.replay_budget_in_use_bytes(), 0);
  const std::vector<int64_t> asked = src.max_rows_asked();
  ASSERT_GE(asked.size(), 3u);
  EXPECT_EQ(asked[0], 10);
  for (size_t i = 1; i < asked.size(); ++i) EXPECT_EQ(asked[i], 100) << "read " << i;
}

TEST(SampleFanout, WatcherFindingTheReplayBudgetTakenReadsSmallRowsAndMissesNoStep) {
  FakeSource src;
  // Room for one burst read: the second watcher must fall back to 10 rows.
  SampleFanout fanout(src, FanoutOptions{1000, 10, 8, 100, 100 * kRowBytes});
  src.commit(300);
  src.finish();
  auto a = fanout.subscribe(kRun, 0), b = fanout.subscribe(kRun, 0);
  ASSERT_TRUE(a.is_ok() && b.is_ok());
  ASSERT_TRUE(next_rows(**a));
  ASSERT_TRUE(next_rows(**b));
  auto held = next_rows(**a);  // a stalled client holding its burst read
  ASSERT_TRUE(held);
  EXPECT_EQ(held->rows(), 100);
  auto small = next_rows(**b);
  ASSERT_TRUE(small);
  EXPECT_EQ(small->first_step, 10);
  EXPECT_EQ(small->rows(), 10);
  EXPECT_EQ(fanout.replay_budget_in_use_bytes(), 100 * kRowBytes);
  small.reset();
  std::vector<int64_t> steps_b;
  for (int64_t s = 0; s < 20; ++s) steps_b.push_back(s);
  for (int64_t s : drain(**b)) steps_b.push_back(s);
  expect_each_step_once(steps_b, 0, 300);
  held.reset();
  EXPECT_EQ(fanout.replay_budget_in_use_bytes(), 0);
}

TEST(SampleFanout, ShortBurstReadKeepsOnlyTheBytesOfItsRows) {
  FakeSource src;
  SampleFanout fanout(src, FanoutOptions{1000, 10, 8, 100, 100 * kRowBytes});
  src.commit(30);
  auto w = fanout.subscribe(kRun, 0);
  ASSERT_TRUE(w.is_ok());
  ASSERT_TRUE(next_rows(**w));
  auto rest = next_rows(**w);  // a burst read that found 20 rows
  ASSERT_TRUE(rest);
  EXPECT_EQ(rest->rows(), 20);
  EXPECT_EQ(fanout.replay_budget_in_use_bytes(), 20 * kRowBytes);
}

TEST(ReplayBudget, ReservesWithinItsCapacityOnly) {
  ReplayBudget budget(1000);
  EXPECT_TRUE(budget.try_reserve(600));
  EXPECT_FALSE(budget.try_reserve(401));
  EXPECT_EQ(budget.in_use_bytes(), 600);
  EXPECT_TRUE(budget.try_reserve(400));
  EXPECT_FALSE(budget.try_reserve(1));
  budget.release(600);
  EXPECT_TRUE(budget.try_reserve(600));
  EXPECT_FALSE(budget.try_reserve(-1));
  EXPECT_EQ(budget.in_use_bytes(), 1000);
}

}  // namespace
}  // namespace seaprop::server
