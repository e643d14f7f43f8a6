// A run streaming into a database capped by --max-page-count: ingestion is
// refused RESOURCE_EXHAUSTED naming the cap, the worker keeps its batches
// and retries with backoff (the run stays RUNNING, what is stored stays
// readable and a watcher has it), and after a restart with the cap lifted
// the run succeeds with every step stored exactly once, its series equal to
// a local run's, and the watcher, following through, sees each step once.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "tests/integration/service_harness.h"

namespace seaprop::testing {
namespace {

constexpr std::int64_t kPageBytes = 65536;  // the server's page size (server/storage/database.h)

std::size_t occurrences(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

TEST(CappedStorageRun, RetriesAndSucceedsOnceTheCapIsRaised) {
  // A lease that outlives the server restart: the run goes on in its attempt.
  ServiceHarness service(ServerFlags{20000, 250, 100, {}});
  const std::string case_path = source_path("examples/dtc_calm.yaml");
  // 100 s of simulated time: ~1850 steps, several 64 KiB pages of samples.
  const std::vector<std::string> longer = {"numerics.duration_s=100"};
  const LocalRun local = run_locally(case_path, service.dir(), longer);
  const std::int64_t case_id = service.create_case(case_path);

  // A clean stop folds the WAL into the file; the cap then leaves two pages
  // (128 KiB) for the run, about a third of its series.
  service.kill_server(SIGTERM);
  const auto pages = static_cast<std::int64_t>(std::filesystem::file_size(service.dir() + "/seaprop.db")) / kPageBytes;
  const std::int64_t cap = pages + 2;
  service.server_flags().extra = {"--max-page-count", std::to_string(cap)};
  service.start_server();
  // Throttled so that batches are small (50 ms each) and some fit below the cap.
  service.start_worker("w", {"--backoff-initial-ms", "50", "--max-samples-per-s", "500"});
  const std::int64_t run_id = service.submit(case_id, longer);

  RunWatcher watcher(service, run_id);

  ASSERT_TRUE(wait_until([&] {
    return service.worker_log("w").find("event=push_storage_full") != std::string::npos ||
           service.get_run(run_id).state() == v1::SUCCEEDED;
  }, std::chrono::seconds(30)));
  ASSERT_NE(service.worker_log("w").find("event=push_storage_full"), std::string::npos) << service.worker_log("w");
  const std::string worker_log = service.worker_log("w");
  EXPECT_NE(worker_log.find("RESOURCE_EXHAUSTED"), std::string::npos) << worker_log;
  EXPECT_NE(worker_log.find("storage.max_page_count=" + std::to_string(cap)), std::string::npos) << worker_log;
  // The worker retries rather than failing the run; reads go on.
  ASSERT_TRUE(wait_until([&] { return occurrences(service.worker_log("w"), "event=push_storage_full") >= 3; },
                         std::chrono::seconds(10)));
  const v1::Run stalled = service.get_run(run_id);
  EXPECT_EQ(stalled.state(), v1::RUNNING);
  EXPECT_GT(stalled.stored_steps(), 0);
  EXPECT_TRUE(wait_until([&] { return watcher.steps_seen() >= stalled.stored_steps(); }, std::chrono::seconds(10)));
  std::string partial_csv, err;
  ASSERT_EQ(service.run_cli({"series", std::to_string(run_id)}, &partial_csv, &err), 0) << err;
  EXPECT_EQ(local.series_csv.compare(0, partial_csv.size(), partial_csv), 0) << "stored rows differ from the local run";

  // Raise the cap: a restart without it (kill -9 is as good as a clean stop
  // for acknowledged batches, and quicker).
  service.kill_server(SIGKILL);
  service.server_flags().extra = {};
  service.start_server();
  const v1::Run run = service.wait_final(run_id, std::chrono::seconds(60));
  EXPECT_EQ(run.state(), v1::SUCCEEDED) << run.error();
  EXPECT_EQ(run.attempt(), stalled.attempt());  // retried within the attempt, not re-run
  std::string csv;
  ASSERT_EQ(service.run_cli({"series", std::to_string(run_id)}, &csv, &err), 0) << err;
  EXPECT_EQ(csv, local.series_csv);

  const grpc::Status watched = watcher.join();
  ASSERT_TRUE(watched.ok()) << watched.error_message();
  EXPECT_EQ(watcher.final_run().state(), v1::SUCCEEDED);
  EXPECT_TRUE(watcher.saw_each_step_once(run.stored_steps()));
}

// The other side of the retry: a RESOURCE_EXHAUSTED that is a broken limit
// (limits.batch_samples, not storage) is never retried; the run fails
// naming the limit.
TEST(CappedStorageRun, BrokenLimitIsNotRetriedAndFailsTheRun) {
  char tmpl[] = "/tmp/seaprop_limit_config_XXXXXX";
  const std::string config_dir = mkdtemp(tmpl);
  const std::string config = config_dir + "/server.yaml";
  std::ofstream(config) << "limits:\n  batch_samples: 10\n";
  ServiceHarness service(ServerFlags{5000, 250, 100, {"--config", config}});
  const std::int64_t case_id = service.create_case(source_path("examples/dtc_calm.yaml"));
  service.start_worker("w", {"--batch-samples", "50"});
  const std::int64_t run_id = service.submit(case_id);
  const v1::Run run = service.wait_final(run_id, std::chrono::seconds(30));
  std::filesystem::remove_all(config_dir);
  EXPECT_EQ(run.state(), v1::FAILED);
  EXPECT_NE(run.error().find("limits.batch_samples"), std::string::npos) << run.error();
  EXPECT_EQ(service.worker_log("w").find("event=push_storage_full"), std::string::npos);
}

}  // namespace
}  // namespace seaprop::testing
