// kill -9 of the server mid-run and a restart on the same port and database:
// no acknowledged sample is lost, the worker reconnects and completes the
// run, and a watcher following through the outage sees every step exactly
// once (client resume from its last step).
#include <gtest/gtest.h>

#include <csignal>

#include "tests/integration/service_harness.h"

namespace seaprop::testing {
namespace {

TEST(ServerKill, AcknowledgedSamplesSurviveAndWorkerAndWatcherResume) {
  ServiceHarness service(ServerFlags{5000, 250, 100, {}});
  const std::string case_path = source_path("examples/dtc_calm.yaml");
  const LocalRun local = run_locally(case_path, service.dir());
  const std::int64_t case_id = service.create_case(case_path);
  service.start_worker("w", {"--max-samples-per-s", "40"});
  const std::int64_t run_id = service.submit(case_id);

  RunWatcher watcher(service, run_id);

  ASSERT_TRUE(wait_until([&] { return service.get_run(run_id).stored_steps() >= 60; }, std::chrono::seconds(20)));
  const std::int64_t acknowledged = service.get_run(run_id).stored_steps();
  service.kill_server(SIGKILL);
  service.start_server();
  EXPECT_GE(service.get_run(run_id).stored_steps(), acknowledged);

  const v1::Run run = service.wait_final(run_id, std::chrono::seconds(40));
  const grpc::Status watched = watcher.join();
  EXPECT_EQ(run.state(), v1::SUCCEEDED) << run.error();
  std::string csv, err;
  ASSERT_EQ(service.run_cli({"series", std::to_string(run_id)}, &csv, &err), 0) << err;
  EXPECT_EQ(csv, local.series_csv);

  ASSERT_TRUE(watched.ok()) << watched.error_message();
  EXPECT_EQ(watcher.final_run().state(), v1::SUCCEEDED);
  EXPECT_GE(watcher.reconnects(), 1);
  EXPECT_TRUE(watcher.saw_each_step_once(run.stored_steps()));
}

}  // namespace
}  // namespace seaprop::testing
