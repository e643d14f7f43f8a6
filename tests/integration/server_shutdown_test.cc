// SIGTERM of the server mid-run with a watcher open and a worker streaming:
// the watch is ended at once by the server with UNAVAILABLE "server shutting
// down" (not left to gRPC's deadline, which would cancel it), the server exits
// 0, and after a restart the worker completes the run and the watcher, having
// resumed from its last step, has seen every step once. The exit time is
// measured by bench/worker_shutdown_bench (tests do not time).
#include <gtest/gtest.h>

#include <csignal>

#include "tests/integration/service_harness.h"

namespace seaprop::testing {
namespace {

TEST(ServerShutdown, SigtermEndsWatchesWithAClearStatusExitsZeroAndNothingIsLost) {
  ServiceHarness service(ServerFlags{5000, 250, 100, {}});
  const std::string case_path = source_path("examples/dtc_calm.yaml");
  const LocalRun local = run_locally(case_path, service.dir());
  const std::int64_t case_id = service.create_case(case_path);
  service.start_worker("w", {"--max-samples-per-s", "40"});
  const std::int64_t run_id = service.submit(case_id);
  RunWatcher watcher(service, run_id);
  ASSERT_TRUE(wait_until([&] { return watcher.steps_seen() >= 40; }, std::chrono::seconds(20)));

  EXPECT_EQ(service.kill_server(SIGTERM), 0);
  const std::string server_log = read_file(service.dir() + "/server-0.log");
  EXPECT_NE(server_log.find("event=shutdown_complete"), std::string::npos) << server_log;
  service.start_server();

  const v1::Run run = service.wait_final(run_id, std::chrono::seconds(40));
  const grpc::Status watched = watcher.join();
  ASSERT_TRUE(watched.ok()) << watched.error_code() << " " << watched.error_message();
  EXPECT_EQ(run.state(), v1::SUCCEEDED) << run.error();
  EXPECT_NE(watcher.first_interruption().find("server shutting down"), std::string::npos)
      << watcher.first_interruption();
  EXPECT_TRUE(watcher.saw_each_step_once(run.stored_steps()));
  std::string csv, err;
  ASSERT_EQ(service.run_cli({"series", std::to_string(run_id)}, &csv, &err), 0) << err;
  EXPECT_EQ(csv, local.series_csv);
}

}  // namespace
}  // namespace seaprop::testing
