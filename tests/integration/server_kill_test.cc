// kill -9 of the server mid-run and a restart on the same port and database:
// no acknowledged sample is lost, the worker reconnects and completes the
// run, and a watcher following through the outage sees every step exactly
// once (client resume from its last step).
#include <gtest/gtest.h>

#include <csignal>
#include <thread>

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

  std::vector<std::int64_t> watched_steps;
  int reconnects = 0;
  v1::Run watched_final;
  grpc::Status watch_status;
  std::thread watcher([&] {
    client::RetryPolicy retry;
    retry.max_backoff = std::chrono::milliseconds(200);
    client::SeapropClient watcher_client(service.client_config(service.user_token()), retry);
    client::WatchHandler handler;
    handler.on_samples = [&](const v1::SampleBatch& b) {
      for (int i = 0; i < b.times_s_size(); ++i) watched_steps.push_back(b.first_step() + i);
      return true;
    };
    handler.on_reconnect = [&](std::int64_t, const grpc::Status&) { ++reconnects; };
    watch_status = watcher_client.watch_run(run_id, 0, handler, &watched_final);
  });

  ASSERT_TRUE(wait_until([&] { return service.get_run(run_id).stored_steps() >= 60; }, std::chrono::seconds(20)));
  const std::int64_t acknowledged = service.get_run(run_id).stored_steps();
  service.kill_server(SIGKILL);
  service.start_server();
  EXPECT_GE(service.get_run(run_id).stored_steps(), acknowledged);

  const v1::Run run = service.wait_final(run_id, std::chrono::seconds(40));
  watcher.join();
  EXPECT_EQ(run.state(), v1::SUCCEEDED) << run.error();
  std::string csv, err;
  ASSERT_EQ(service.run_cli({"series", std::to_string(run_id)}, &csv, &err), 0) << err;
  EXPECT_EQ(csv, local.series_csv);

  ASSERT_TRUE(watch_status.ok()) << watch_status.error_message();
  EXPECT_EQ(watched_final.state(), v1::SUCCEEDED);
  EXPECT_GE(reconnects, 1);
  ASSERT_EQ(static_cast<std::int64_t>(watched_steps.size()), run.stored_steps());
  for (std::size_t i = 0; i < watched_steps.size(); ++i) ASSERT_EQ(watched_steps[i], static_cast<std::int64_t>(i));
}

}  // namespace
}  // namespace seaprop::testing
