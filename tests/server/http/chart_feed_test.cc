// ChartFeed: the web monitor's decimation of a run's samples for a browser
// (server/http/chart_feed.h).
#include "server/http/chart_feed.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/server/server_test_db.h"

namespace seaprop::server {
namespace {

using testing::rows_of;
using Clock = ChartFeed::Clock;
using std::chrono::milliseconds;

TEST(ChartFeed, StoredHistoryIsSentBatchByBatchWithinItsPointBudgetKeepingEveryExtreme) {
  // 10 000 stored steps read 1000 at a time; history budget 200 points.
  ChartFeedOptions options;
  options.replay_points = 200;
  ChartFeed feed({1}, 10000, options);
  const auto now = Clock::now();
  int64_t next = 0, points = 0;
  for (int64_t first = 0; first < 10000; first += 1000) {
    feed.add(rows_of(first, 1000), now);
    auto u = feed.take(now);  // history: due at once
    ASSERT_TRUE(u.has_value());
    EXPECT_EQ(u->first_step, next);
    EXPECT_EQ(u->next_step, first + 1000);
    EXPECT_EQ(u->source_rows, 1000);
    ASSERT_EQ(u->values.size(), 1u);
    EXPECT_EQ(u->values[0].size(), u->times_s.size());
    // Channel 1 of rows_of is -step: the batch's extremes are its ends.
    EXPECT_EQ(*std::max_element(u->values[0].begin(), u->values[0].end()), -static_cast<double>(first));
    EXPECT_EQ(*std::min_element(u->values[0].begin(), u->values[0].end()), -static_cast<double>(first + 999));
    next = u->next_step;
    points += static_cast<int64_t>(u->times_s.size());
  }
  EXPECT_LE(points, 200);
  EXPECT_GE(points, 100);
}

TEST(ChartFeed, LiveRowsGoOutAtMostOncePerIntervalWithinTheLivePointBudget) {
  ChartFeedOptions options;
  options.live_points = 30;
  options.live_interval = milliseconds(100);
  ChartFeed feed({0, 1}, 0, options);  // nothing stored: all live
  auto t = Clock::now();
  feed.add(rows_of(0, 10), t);
  auto first = feed.take(t);  // the first rows after a quiet spell: at once
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->times_s.size(), 10u) << "under the budget: every row";
  EXPECT_EQ(first->values[0][9], 9.0);

  t += milliseconds(20);
  feed.add(rows_of(10, 500), t);
  EXPECT_FALSE(feed.take(t).has_value()) << "due only 100 ms after the previous update";
  EXPECT_EQ(feed.wait_hint(t, milliseconds(1000)), milliseconds(80));
  t += milliseconds(80);
  auto second = feed.take(t);
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(second->first_step, 10);
  EXPECT_EQ(second->next_step, 510);
  EXPECT_LE(second->times_s.size(), 30u);
  EXPECT_EQ(second->values[0].front(), 10.0);
  EXPECT_EQ(second->values[0].back(), 509.0);
  EXPECT_FALSE(feed.take(t).has_value());
  EXPECT_EQ(feed.wait_hint(t, milliseconds(1000)), milliseconds(1000)) << "nothing pending";
}

TEST(ChartFeed, ForcedTakeSendsPendingLiveRowsAndAFullBufferGoesOutEarly) {
  ChartFeedOptions options;
  options.max_pending_rows = 100;
  ChartFeed feed({0}, 0, options);
  auto t = Clock::now();
  feed.add(rows_of(0, 5), t);
  ASSERT_TRUE(feed.take(t).has_value());
  feed.add(rows_of(5, 5), t);
  EXPECT_FALSE(feed.take(t).has_value());
  auto forced = feed.take(t, true);  // before the final state
  ASSERT_TRUE(forced.has_value());
  EXPECT_EQ(forced->next_step, 10);
  feed.add(rows_of(10, 100), t);
  auto full = feed.take(t);
  ASSERT_TRUE(full.has_value()) << "max_pending_rows reached";
  EXPECT_EQ(full->next_step, 110);
}

}  // namespace
}  // namespace seaprop::server
