// seaprop-server --metrics-listen: /metrics scraped over HTTP while a watcher
// follows a run that a real worker executes; its figures are checked against
// what the run stored and the calls this test made. (Start-up with a taken
// or exposed metrics address: server_startup_test.)
#include <gtest/gtest.h>

#include "tests/integration/service_harness.h"
#include "tests/support/prometheus_text.h"

namespace seaprop::testing {
namespace {

std::map<std::string, std::string> method(const std::string& m) { return {{"method", m}}; }
std::map<std::string, std::string> ok(const std::string& m) { return {{"method", m}, {"code", "OK"}}; }

std::string scrape(int port) {
  const HttpResponse r = http_get(port, "/metrics");
  EXPECT_EQ(r.status, 200) << r.body;
  return r.body;
}

TEST(MetricsEndpoint, ScrapeShowsTheRunItsSamplesWatcherQueueWaitAndCalls) {
  const auto test_start = std::chrono::steady_clock::now();
  // A 5 s lease: a loaded machine's late heartbeat must not add a second
  // lease (and queue wait) to the counts checked below.
  ServiceHarness service(ServerFlags{5000, 250, 100, {"--metrics-listen", "127.0.0.1:0"}});
  const int port = service.metrics_port();
  ASSERT_GT(port, 0) << service.server_log();
  std::string text = scrape(port);
  EXPECT_EQ(prom_value(text, "seaprop_watchers"), 0);
  EXPECT_EQ(prom_value(text, "seaprop_runs", {{"state", "QUEUED"}}), 0);

  const std::int64_t case_id = service.create_case(source_path("examples/dtc_calm.yaml"));
  const std::int64_t run_id = service.submit(case_id);
  // Watching before any worker is there: the run is QUEUED, the stream open.
  RunWatcher watcher(service, run_id);
  EXPECT_TRUE(wait_until([&] { return prom_value(scrape(port), "seaprop_watchers") == 1; }, std::chrono::seconds(10)));
  EXPECT_EQ(prom_value(scrape(port), "seaprop_runs", {{"state", "QUEUED"}}), 1);
  service.start_worker("w1");
  ASSERT_TRUE(watcher.join().ok());
  const v1::Run run = service.wait_final(run_id, std::chrono::seconds(120));
  ASSERT_EQ(run.state(), v1::SUCCEEDED) << run.error();
  EXPECT_TRUE(wait_until([&] { return prom_value(scrape(port), "seaprop_watchers") == 0; }, std::chrono::seconds(10)));

  text = scrape(port);
  // Every family of docs/architecture.md's table, with its help text
  // (seaprop_rpc_handled_total appears with the first call that ended).
  for (const char* name :
       {"seaprop_runs", "seaprop_watchers", "seaprop_watcher_max_lag_steps", "seaprop_watcher_buffer_overflows_total",
        "seaprop_ingested_samples_total", "seaprop_ingested_duplicate_samples_total", "seaprop_ingested_batches_total",
        "seaprop_queue_wait_seconds", "seaprop_lease_expiries_total", "seaprop_rpc_duration_seconds",
        "seaprop_rpc_handled_total"})
    EXPECT_NE(text.find(std::string("# HELP ") + name + " "), std::string::npos) << name;
  v1::GetSeriesRequest request;
  request.set_run_id(run_id);
  v1::GetSeriesResponse series;
  ASSERT_TRUE(service.client().get_series_all(request, &series).ok());
  ASSERT_GT(run.stored_steps(), 0);
  EXPECT_EQ(series.times_s_size(), run.stored_steps());
  EXPECT_EQ(prom_value(text, "seaprop_ingested_samples_total"), static_cast<double>(run.stored_steps()));
  EXPECT_TRUE(watcher.saw_each_step_once(run.stored_steps()));
  EXPECT_EQ(prom_value(text, "seaprop_runs", {{"state", "SUCCEEDED"}}), 1);
  for (const char* state : {"QUEUED", "RUNNING", "FAILED", "CANCELLED"})
    EXPECT_EQ(prom_value(text, "seaprop_runs", {{"state", state}}), 0) << state;
  EXPECT_EQ(prom_value(text, "seaprop_watcher_max_lag_steps"), 0);
  EXPECT_EQ(prom_value(text, "seaprop_lease_expiries_total"), 0);

  // One lease; it waited for the worker to start, within this test's time.
  EXPECT_EQ(prom_value(text, "seaprop_queue_wait_seconds_count"), 1);
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - test_start).count();
  const auto waited_s = prom_value(text, "seaprop_queue_wait_seconds_sum");
  ASSERT_TRUE(waited_s);
  EXPECT_GT(*waited_s, 0);
  EXPECT_LT(*waited_s, elapsed_s);

  // The calls of this test, the CLI and the worker.
  EXPECT_EQ(prom_value(text, "seaprop_rpc_handled_total", ok("CaseService/CreateCase")), 1);
  EXPECT_EQ(prom_value(text, "seaprop_rpc_handled_total", ok("RunService/SubmitRun")), 1);
  EXPECT_EQ(prom_value(text, "seaprop_rpc_handled_total", ok("WorkerService/CompleteJob")), 1);
  EXPECT_EQ(prom_value(text, "seaprop_rpc_duration_seconds_count", method("RunService/WatchRun")),
            1 + watcher.reconnects());
  for (const char* m : {"WorkerService/AcquireJob", "WorkerService/PushSamples", "WorkerService/CompleteJob"}) {
    const auto count = prom_value(text, "seaprop_rpc_duration_seconds_count", method(m));
    ASSERT_TRUE(count) << m;
    EXPECT_GE(*count, 1) << m;
    const auto sum = prom_value(text, "seaprop_rpc_duration_seconds_sum", method(m));
    ASSERT_TRUE(sum) << m;
    EXPECT_LT(*sum, elapsed_s) << m;
  }
  // Exactly the GetRun calls made between two scrapes.
  const double get_runs = *prom_value(text, "seaprop_rpc_duration_seconds_count", method("RunService/GetRun"));
  for (int i = 0; i < 5; ++i) service.get_run(run_id);
  EXPECT_EQ(prom_value(scrape(port), "seaprop_rpc_duration_seconds_count", method("RunService/GetRun")), get_runs + 5);
  EXPECT_EQ(http_get(port, "/nothing-here").status, 404);
}

TEST(MetricsEndpoint, OffUnlessConfigured) {
  ServiceHarness service;
  EXPECT_EQ(service.metrics_port(), 0);
  EXPECT_EQ(service.server_log().find("metrics"), std::string::npos) << service.server_log();
}

}  // namespace
}  // namespace seaprop::testing
