// GetSeries at storage level: a 1 000 000-sample run with 20 channels
// decimated to 2 000 points (min/max per bucket) for one and all channels,
// from the chunks' per-block extremes and, as the in-run reference, row by
// row (as chunks stored without extremes are read).
//
//   ./build-server/bench/server_series_bench [samples] [max_points]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "server/series/series_query.h"
#include "server/storage/case_store.h"
#include "server/storage/migrations.h"
#include "server/storage/run_store.h"
#include "server/storage/sample_store.h"

using namespace seaprop;
using namespace seaprop::server;

namespace {

constexpr int kChannels = 20, kBatch = 1000;

// A run of `total` samples of kChannels sines, stored in kBatch-row chunks.
int64_t load_run(Database& database, int64_t total) {
  Database* db = &database;
  int64_t run = 0;
  (void)db->write([&](Connection& c) {
    auto cs = create_case(c, "bench", "spec", "{}", 1);
    NewRun r;
    r.case_id = cs->id;
    r.case_revision = 1;
    r.model = "ad";
    r.resolved_spec = "spec";
    run = *insert_run(c, r, 1);
    std::vector<ChannelInfo> ch;
    for (int i = 0; i < kChannels; ++i) ch.push_back({"ch" + std::to_string(i), "-", ""});
    return set_channels(c, run, ch);
  });
  for (int64_t s = 0; s < total; s += kBatch) {
    SampleRows b;
    b.first_step = s;
    b.channel_count = kChannels;
    for (int i = 0; i < kBatch; ++i) {
      b.times_s.push_back(1e-3 * static_cast<double>(s + i));
      for (int c = 0; c < kChannels; ++c) b.values.push_back(std::sin(1e-3 * static_cast<double>(s + i) * (c + 1)));
    }
    (void)db->write([&](Connection& c) { return append_samples(c, run, b).status(); });
  }
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  const int64_t total = argc > 1 ? std::atoll(argv[1]) : 1'000'000;
  const int points = argc > 2 ? std::atoi(argv[2]) : 2000;
  const std::string dir = "/tmp/seaprop_series_bench";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  DatabaseOptions o;
  o.path = dir + "/bench.db";
  o.synchronous = "NORMAL";  // loading speed only; the query is what is timed
  if (argc > 3) o.page_size = std::atoi(argv[3]);
  if (argc > 4) o.reader_mmap_bytes = std::atoll(argv[4]);
  auto db = std::move(Database::open(o)).value();
  (void)apply_migrations(*db, builtin_migrations());
  const int64_t run = load_run(*db, total);
  // A stored run as a user queries it after the fact: the WAL copied into the
  // file (the server's background checkpointer does this within moments of
  // the last commit; timing the query while it still copies 1 GB measures
  // the disk, not GetSeries).
  if (Status s = db->checkpoint_now(); !s.is_ok()) std::fprintf(stderr, "checkpoint: %s\n", s.message().c_str());
  std::printf("command: %s %lld %d %d %lld  (samples, max_points, page_size, reader mmap bytes)\n", argv[0],
              static_cast<long long>(total), points, o.page_size, static_cast<long long>(o.reader_mmap_bytes));
  // Each query twice: from the chunks' per-block extremes, then (after they
  // are deleted) row by row as chunks stored before migrations/0006 are: the
  // in-run reference, on the same file and cache.
  auto time_query = [&](const SeriesQuery& q, SeriesResult* res) {
    double best_ms = 1e300;
    for (int rep = 0; rep < 5; ++rep) {
      const auto t0 = std::chrono::steady_clock::now();
      (void)db->read([&](Connection& c) {
        auto r = query_series(c, q, kChannels);
        if (!r.is_ok()) return r.status();
        *res = std::move(r).value();
        return Status::ok();
      });
      best_ms = std::min(best_ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    return best_ms;
  };
  std::vector<SeriesQuery> queries(2);
  std::vector<SeriesResult> fast(2), raw(2);
  std::vector<double> fast_ms(2), raw_ms(2);
  for (int all = 0; all < 2; ++all) {
    queries[all].run_id = run;
    if (!all) queries[all].channels = {0};
    queries[all].max_points = points;
    fast_ms[all] = time_query(queries[all], &fast[all]);
  }
  (void)db->write([](Connection& c) { return c.exec("DELETE FROM sample_chunk_extremes"); });
  if (Status s = db->checkpoint_now(); !s.is_ok()) std::fprintf(stderr, "checkpoint: %s\n", s.message().c_str());
  for (int all = 0; all < 2; ++all) raw_ms[all] = time_query(queries[all], &raw[all]);
  for (int all = 0; all < 2; ++all) {
    const bool same = fast[all].times_s == raw[all].times_s && fast[all].values == raw[all].values;
    std::printf("GetSeries %lld samples -> %zu points, %s: %.1f ms from block extremes, %.1f ms row by row "
                "(reference), ratio %.2f, results %s (best of 5)\n",
                static_cast<long long>(total), fast[all].times_s.size(), all ? "all 20 channels" : "1 channel",
                fast_ms[all], raw_ms[all], fast_ms[all] / raw_ms[all], same ? "equal" : "DIFFER");
  }
  db.reset();
  std::filesystem::remove_all(dir);
  return 0;
}
