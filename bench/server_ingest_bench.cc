// Storage-level ingestion throughput of the server's sample layout (chunked
// blobs, one transaction per batch as PushSamples commits them), with
// synchronous=FULL and NORMAL, against a row-per-sample layout for the
// record. 20 double channels per sample.
//
//   ./build-server/bench/server_ingest_bench [total_samples] [batch_rows]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "server/storage/allocator_tuning.h"
#include "server/storage/migrations.h"
#include "server/storage/run_store.h"
#include "server/storage/sample_store.h"
#include "server/storage/case_store.h"

using namespace seaprop;
using namespace seaprop::server;

namespace {

constexpr int kChannels = 20;

std::unique_ptr<Database> fresh_db(const std::string& dir, const std::string& sync, int64_t* run_id) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  DatabaseOptions o;
  o.path = dir + "/bench.db";
  o.synchronous = sync;
  auto db = std::move(Database::open(o)).value();
  (void)apply_migrations(*db, builtin_migrations());
  (void)db->write([&](Connection& c) {
    auto cs = create_case(c, "bench", "spec", "{}", 1);
    NewRun r;
    r.case_id = cs->id;
    r.case_revision = 1;
    r.model = "ad";
    r.resolved_spec = "spec";
    *run_id = *insert_run(c, r, 1);
    std::vector<ChannelInfo> ch;
    for (int i = 0; i < kChannels; ++i) ch.push_back({"ch" + std::to_string(i), "-", ""});
    return set_channels(c, *run_id, ch);
  });
  return db;
}

SampleRows batch(int64_t first, int rows) {
  SampleRows b;
  b.first_step = first;
  b.channel_count = kChannels;
  for (int i = 0; i < rows; ++i) {
    b.times_s.push_back(1e-3 * static_cast<double>(first + i));
    for (int c = 0; c < kChannels; ++c) b.values.push_back(std::sin(0.001 * static_cast<double>(first + i) * (c + 1)));
  }
  return b;
}

double chunked(const std::string& sync, int64_t total, int rows) {
  int64_t run = 0;
  auto db = fresh_db("/tmp/seaprop_ingest_bench", sync, &run);
  const auto t0 = std::chrono::steady_clock::now();
  for (int64_t s = 0; s < total; s += rows) {
    SampleRows b = batch(s, rows);
    Status st = db->write([&](Connection& c) { return append_samples(c, run, b).status(); });
    if (!st.is_ok()) {
      std::fprintf(stderr, "%s\n", st.message().c_str());
      std::exit(1);
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return static_cast<double>(total) / secs;
}

double row_per_sample(const std::string& sync, int64_t total, int rows) {
  int64_t run = 0;
  auto db = fresh_db("/tmp/seaprop_ingest_bench", sync, &run);
  std::string cols = "run_id INTEGER, step INTEGER, t REAL", params = "?, ?, ?";
  for (int c = 0; c < kChannels; ++c) {
    cols += ", c" + std::to_string(c) + " REAL";
    params += ", ?";
  }
  (void)db->with_writer([&](Connection& c) {
    return c.exec("CREATE TABLE samples_rows(" + cols + ", PRIMARY KEY(run_id, step)) WITHOUT ROWID");
  });
  const std::string sql = "INSERT INTO samples_rows VALUES(" + params + ")";
  const auto t0 = std::chrono::steady_clock::now();
  for (int64_t s = 0; s < total; s += rows) {
    SampleRows b = batch(s, rows);
    (void)db->write([&](Connection& c) {
      auto st = c.prepare(sql);
      for (int i = 0; i < rows; ++i) {
        (*st)->reset();
        (*st)->bind(1, run).bind(2, s + i).bind(3, b.times_s[i]);
        for (int ch = 0; ch < kChannels; ++ch) (*st)->bind(4 + ch, b.values[i * kChannels + ch]);
        Status r = (*st)->run();
        if (!r.is_ok()) return r;
      }
      return Status::ok();
    });
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return static_cast<double>(total) / secs;
}

}  // namespace

int main(int argc, char** argv) {
  seaprop::server::tune_allocator_for_large_buffers();  // as seaprop-server
  const int64_t total = argc > 1 ? std::atoll(argv[1]) : 1'000'000;
  const int rows = argc > 2 ? std::atoi(argv[2]) : 1000;
  std::printf("command: %s %lld %d\n", argv[0], static_cast<long long>(total), rows);
  std::printf("chunked blobs, synchronous=FULL:   %10.0f samples/s (%d channels, %d rows/batch, 1 txn/batch)\n",
              chunked("FULL", total, rows), kChannels, rows);
  std::printf("chunked blobs, synchronous=NORMAL: %10.0f samples/s\n", chunked("NORMAL", total, rows));
  const int64_t small = std::min<int64_t>(total, 200'000);
  std::printf("row per sample, synchronous=FULL:  %10.0f samples/s (%lld samples)\n", row_per_sample("FULL", small, rows),
              static_cast<long long>(small));
  std::filesystem::remove_all("/tmp/seaprop_ingest_bench");
  return 0;
}
