// Online backup and start-up quick_check of a database holding one run of
// total_samples samples (20 double channels, 1000-row batches as the worker
// sends them): the backup of an idle database, the backup while another
// connection keeps ingesting (as a running server does), and PRAGMA
// quick_check, which seaprop-server runs at every start.
//
//   build/bench/server_backup_bench [total_samples]
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "server/storage/backup.h"
#include "server/storage/case_store.h"
#include "server/storage/migrations.h"
#include "server/storage/run_store.h"
#include "server/storage/sample_store.h"

using namespace seaprop;
using namespace seaprop::server;

namespace {

constexpr int kChannels = 20;
constexpr int kBatchRows = 1000;
const std::string kDir = "/tmp/seaprop_backup_bench";

SampleRows batch(int64_t first) {
  SampleRows b;
  b.first_step = first;
  b.channel_count = kChannels;
  for (int i = 0; i < kBatchRows; ++i) {
    b.times_s.push_back(1e-3 * static_cast<double>(first + i));
    for (int c = 0; c < kChannels; ++c) b.values.push_back(std::sin(0.001 * static_cast<double>(first + i) * (c + 1)));
  }
  return b;
}

void check(const Status& s) {
  if (s.is_ok()) return;
  std::fprintf(stderr, "%s\n", s.message().c_str());
  std::exit(1);
}

std::unique_ptr<Database> filled_db(int64_t total, int64_t* run_id) {
  DatabaseOptions o;
  o.path = kDir + "/bench.db";
  o.synchronous = "NORMAL";
  auto db = std::move(Database::open(o)).value();
  check(apply_migrations(*db, builtin_migrations()).status());
  check(db->write([&](Connection& c) -> Status {
    ASSIGN_OR_RETURN(auto cs, create_case(c, "bench", "spec", "{}", 1));
    NewRun r;
    r.case_id = cs.id;
    r.case_revision = 1;
    r.model = "ad";
    r.resolved_spec = "spec";
    ASSIGN_OR_RETURN(*run_id, insert_run(c, r, 1));
    std::vector<ChannelInfo> ch;
    for (int i = 0; i < kChannels; ++i) ch.push_back({"ch" + std::to_string(i), "-", ""});
    return set_channels(c, *run_id, ch);
  }));
  for (int64_t s = 0; s < total; s += kBatchRows) {
    const SampleRows b = batch(s);
    check(db->write([&](Connection& c) { return append_samples(c, *run_id, b).status(); }));
  }
  check(db->checkpoint_now());
  return db;
}

void print_backup(const char* what, const Result<BackupReport>& r) {
  check(r.status());
  std::printf("%-34s %8.1f MiB, %6lld pages, %4d steps: copy %6.2f s, quick_check of the copy %5.2f s\n", what,
              static_cast<double>(r->bytes) / (1 << 20), static_cast<long long>(r->pages), r->steps, r->copy_s,
              r->check_s);
}

}  // namespace

int main(int argc, char** argv) {
  const int64_t total = argc > 1 ? std::atoll(argv[1]) : 1'000'000;
  std::printf("command: %s %lld\n", argv[0], static_cast<long long>(total));
  std::filesystem::remove_all(kDir);
  std::filesystem::create_directories(kDir);
  int64_t run = 0;
  auto db = filled_db(total, &run);

  print_backup("backup, idle:", backup_database(kDir + "/bench.db", kDir + "/idle.db"));
  std::atomic<bool> stop{false};
  std::atomic<int64_t> ingested{0};
  std::thread writer([&] {
    for (int64_t s = total; !stop; s += kBatchRows) {
      const SampleRows b = batch(s);
      check(db->write([&](Connection& c) { return append_samples(c, run, b).status(); }));
      ingested += kBatchRows;
    }
  });
  print_backup("backup, while ingesting:", backup_database(kDir + "/bench.db", kDir + "/busy.db"));
  stop = true;
  writer.join();
  std::printf("  ingested meanwhile: %lld samples\n", static_cast<long long>(ingested.load()));

  const auto t0 = std::chrono::steady_clock::now();
  check(db->quick_check());
  std::printf("PRAGMA quick_check (start-up):     %6.2f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  db.reset();
  std::filesystem::remove_all(kDir);
  return 0;
}
