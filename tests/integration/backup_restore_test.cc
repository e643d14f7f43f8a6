// `seaprop-server backup` while the server ingests a run, then a restore:
// a server started on the copy has the run as it was at the backup point
// (RUNNING, its series a prefix of the local run's), the lease reaper queues
// it again once its lease expires, and a new worker resumes it from its
// checkpoint to a series equal to the local run's.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>

#include "tests/integration/service_harness.h"

namespace seaprop::testing {
namespace {

namespace fs = std::filesystem;

TEST(BackupRestore, CopyTakenDuringIngestionRestoresAndTheRunResumes) {
  ServiceHarness service(ServerFlags{1500, 250, 100, {}});
  const std::string case_path = source_path("examples/dtc_calm.yaml");
  const std::vector<std::string> longer = {"numerics.duration_s=100"};  // ~1850 steps
  const LocalRun local = run_locally(case_path, service.dir(), longer);
  const std::int64_t case_id = service.create_case(case_path);
  service.start_worker("w", {"--max-samples-per-s", "400", "--checkpoint-samples", "200"});
  const std::int64_t run_id = service.submit(case_id, longer);
  ASSERT_TRUE(wait_until([&] { return service.get_run(run_id).stored_steps() >= 400; }, std::chrono::seconds(20)));

  const std::int64_t before = service.get_run(run_id).stored_steps();
  const std::string db = service.dir() + "/seaprop.db", copy = service.dir() + "/backup.db";
  Process backup({binary_path("server/seaprop-server"), "backup", "--db", db, "--out", copy, "--pages-per-step", "2"},
                 service.dir() + "/backup.log");
  ASSERT_EQ(backup.wait(), 0) << read_file(service.dir() + "/backup.log");
  const std::int64_t after = service.get_run(run_id).stored_steps();
  EXPECT_NE(read_file(service.dir() + "/backup.log").find("backup: " + db + " -> " + copy), std::string::npos);

  // Restore: everything stops, the copy replaces the database.
  service.worker(0).signal(SIGKILL);
  service.worker(0).wait();
  service.kill_server(SIGKILL);
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db + suffix);
  fs::rename(copy, db);
  service.start_server();

  const v1::Run restored = service.get_run(run_id);
  EXPECT_GE(restored.stored_steps(), before);
  EXPECT_LE(restored.stored_steps(), after);
  std::string csv, err;
  ASSERT_EQ(service.run_cli({"series", std::to_string(run_id)}, &csv, &err), 0) << err;
  EXPECT_EQ(local.series_csv.compare(0, csv.size(), csv), 0) << "restored rows differ from the local run";

  service.start_worker("w2", {"--max-samples-per-s", "2000"});
  const v1::Run run = service.wait_final(run_id, std::chrono::seconds(60));
  EXPECT_EQ(run.state(), v1::SUCCEEDED) << run.error();
  EXPECT_EQ(run.attempt(), restored.attempt() + 1);  // requeued by the lease reaper
  EXPECT_NE(service.worker_log("w2").find("event=resumed run=" + std::to_string(run_id)), std::string::npos)
      << service.worker_log("w2");
  ASSERT_EQ(service.run_cli({"series", std::to_string(run_id)}, &csv, &err), 0) << err;
  EXPECT_EQ(csv, local.series_csv);
}

}  // namespace
}  // namespace seaprop::testing
