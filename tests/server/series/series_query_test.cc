// query_series (server/series/series_query.h) decimating from the chunks'
// per-block extremes (server/storage/chunk_extremes.h) gives the same bytes
// as decimating every row, which is what it does for chunks stored without
// extremes (before migrations/0007): ties, NaN (also as a block's first
// value), time ranges and bucket edges that cut blocks, channel subsets,
// and chunks of odd sizes.
#include "server/series/series_query.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "server/storage/sample_store.h"
#include "tests/server/server_test_db.h"

namespace seaprop::server {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class DecimatedSeries : public ::testing::Test {
 protected:
  void SetUp() override {
    run_ = t_.make_run_with_two_channels();
    // Batches of 1000, 37 and 333 rows (blocks cut short at a chunk's end);
    // channel a a wave with plateaus (equal extremes), b with NaN runs.
    int64_t step = 0;
    for (int batch : {1000, 37, 333, 1000, 64, 999}) {
      SampleRows r;
      r.first_step = step;
      r.channel_count = 2;
      for (int i = 0; i < batch; ++i, ++step) {
        r.times_s.push_back(0.01 * static_cast<double>(step));
        r.values.push_back(std::round(4 * std::sin(0.05 * static_cast<double>(step))));
        const bool nan = step % 97 == 0 || (step / 32) % 23 == 5 || step % 32 == 0;
        r.values.push_back(nan ? kNaN : std::cos(0.013 * static_cast<double>(step)) * (step % 7));
      }
      ASSERT_TRUE(t_.db().write([&](Connection& c) { return append_samples(c, run_, r).status(); }).is_ok());
    }
  }

  SeriesResult query(const SeriesQuery& q) {
    SeriesResult out;
    Status s = t_.db().read([&](Connection& c) {
      auto r = query_series(c, q, 2);
      if (!r.is_ok()) return r.status();
      out = std::move(r).value();
      return Status::ok();
    });
    EXPECT_TRUE(s.is_ok()) << s.message();
    return out;
  }

  int64_t extremes_rows() {
    int64_t n = -1;
    EXPECT_TRUE(t_.db()
                    .read([&](Connection& c) {
                      auto st = c.prepare("SELECT COUNT(*) FROM sample_chunk_extremes");
                      if (!st.is_ok()) return st.status();
                      RETURN_IF_ERROR((*st)->step());
                      n = (*st)->column_int(0);
                      (*st)->reset();
                      return Status::ok();
                    })
                    .is_ok());
    return n;
  }

  void drop_extremes() {
    ASSERT_TRUE(t_.db().write([](Connection& c) { return c.exec("DELETE FROM sample_chunk_extremes"); }).is_ok());
  }

  testing::TempDatabase t_;
  int64_t run_ = 0;
};

bool same_bytes(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), 8 * a.size()) == 0);
}

TEST_F(DecimatedSeries, FromBlockExtremesEqualsEveryRowToTheBit) {
  std::vector<SeriesQuery> queries;
  for (int points : {2, 10, 64, 200, 1000}) {
    for (const std::vector<int>& channels : {std::vector<int>{}, {0}, {1}, {1, 0}}) {
      SeriesQuery q;
      q.run_id = run_;
      q.channels = channels;
      q.max_points = points;
      queries.push_back(q);
      q.t_start_s = 3.333;  // cuts blocks and chunks
      q.t_end_s = 21.017;
      queries.push_back(q);
    }
  }
  EXPECT_EQ(extremes_rows(), 6);
  std::vector<SeriesResult> from_extremes;
  for (const auto& q : queries) from_extremes.push_back(query(q));
  drop_extremes();
  ASSERT_EQ(extremes_rows(), 0);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const SeriesResult raw = query(queries[i]);
    const SeriesResult& fast = from_extremes[i];
    ASSERT_TRUE(raw.decimated) << i;
    EXPECT_TRUE(fast.decimated) << i;
    EXPECT_EQ(fast.source_rows, raw.source_rows) << i;
    EXPECT_GT(raw.times_s.size(), 0u) << i;
    EXPECT_TRUE(same_bytes(fast.times_s, raw.times_s)) << "query " << i << " max_points " << queries[i].max_points;
    EXPECT_TRUE(same_bytes(fast.values, raw.values)) << "query " << i << " max_points " << queries[i].max_points;
  }
}

// A run stored before migrations/0007 (no extremes) is read as before.
TEST_F(DecimatedSeries, ChunksWithoutExtremesAreReadRowByRow) {
  drop_extremes();
  SeriesQuery q;
  q.run_id = run_;
  q.channels = {0};
  q.max_points = 100;
  const SeriesResult r = query(q);
  ASSERT_TRUE(r.decimated);
  EXPECT_EQ(r.source_rows, 3433);
  // Channel a is round(4 sin): its extremes over the run are exactly ±4.
  double lo = 1e9, hi = -1e9;
  for (double v : r.values) lo = std::min(lo, v), hi = std::max(hi, v);
  EXPECT_EQ(lo, -4.0);
  EXPECT_EQ(hi, 4.0);
}

}  // namespace
}  // namespace seaprop::server
