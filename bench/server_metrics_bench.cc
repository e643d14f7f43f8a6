// What one scrape of /metrics costs the server, less HTTP: ServerMetrics::text()
// (runs by state counted in SQLite, the fan-out's watchers walked, every
// family serialized) on a database of `runs` runs, with 100 watchers. And
// what the ingest path pays per committed batch: ServerMetrics::ingested_batch
// (the counters' atomic adds), alone and from two threads at once.
//
//   ./build/bench/server_metrics_bench [runs]   (default 10000)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "seaprop/v1/case_service.pb.h"
#include "seaprop/v1/run_service.pb.h"
#include "seaprop/v1/worker_service.pb.h"
#include "server/metrics/server_metrics.h"
#include "server/service/server_state.h"
#include "server/storage/case_store.h"
#include "server/storage/migrations.h"
#include "server/storage/run_store.h"

using namespace seaprop;
using namespace seaprop::server;

namespace {

void die(const Status& s) {
  if (s.is_ok()) return;
  std::fprintf(stderr, "server_metrics_bench: %s\n", s.message().c_str());
  std::exit(1);
}

// `runs` runs of one case, a fifth of them in each state.
std::unique_ptr<Database> database_with_runs(const std::string& dir, int runs) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  DatabaseOptions o;
  o.path = dir + "/bench.db";
  auto db = std::move(Database::open(o)).value();
  die(apply_migrations(*db, builtin_migrations()).status());
  die(db->write([&](Connection& c) {
    ASSIGN_OR_RETURN(auto cs, create_case(c, "bench", "spec", "{}", 1));
    NewRun r;
    r.case_id = cs.id;
    r.case_revision = 1;
    r.model = "ad";
    r.resolved_spec = "spec";
    for (int i = 0; i < runs; ++i) {
      ASSIGN_OR_RETURN(auto id, insert_run(c, r, 1));
      ASSIGN_OR_RETURN(auto st, c.prepare("UPDATE runs SET state = ? WHERE id = ?"));
      RETURN_IF_ERROR(st->bind(1, int64_t{1 + i % 5}).bind(2, id).run());
    }
    return Status::ok();
  }));
  return db;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 10000;
  auto db = database_with_runs("/tmp/seaprop_metrics_bench", runs);
  DatabaseSampleSource source(*db);
  SampleFanout fanout(source, FanoutOptions{});
  std::vector<std::unique_ptr<Watcher>> watchers;
  for (int i = 0; i < 100; ++i) watchers.push_back(std::move(fanout.subscribe(1 + i % 10, 0).value()));
  // The services' descriptors linked in, as in the server: RpcMetrics then
  // has all 24 methods' histograms to serialize.
  (void)v1::CreateCaseRequest::descriptor();
  (void)v1::GetRunRequest::descriptor();
  (void)v1::AcquireJobRequest::descriptor();
  ServerMetrics metrics(*db, fanout);
  std::vector<double> ms;
  std::size_t bytes = 0;
  for (int i = 0; i < 50; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    bytes = metrics.text().size();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  std::printf("metrics text: %d runs, 100 watchers: p50 %.2f ms, max %.2f ms per collection, %zu bytes\n", runs,
              ms[ms.size() / 2], ms.back(), bytes);
  for (int threads : {1, 2}) {
    constexpr int kCalls = 10'000'000;
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::thread> pushers;
    for (int t = 0; t < threads; ++t)
      pushers.emplace_back([&] {
        for (int i = 0; i < kCalls; ++i) metrics.ingested_batch(1000, i & 1);
      });
    for (auto& p : pushers) p.join();
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
    std::printf("ingested_batch (per committed batch): %d thread(s) x %d calls: %.1f ns per call\n", threads, kCalls,
                ns / kCalls);
  }
  return 0;
}
