// seaprop-server --metrics-listen: /metrics scraped over HTTP while a watcher
// follows a run that a real worker executes; its figures are checked against
// what the run stored and the calls this test made. Start-up refuses a taken
// or exposed metrics address, as it does for the gRPC one.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>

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
  ServiceHarness service(ServerFlags{1500, 250, 100, {"--metrics-listen", "127.0.0.1:0"}});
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
  EXPECT_EQ(prom_value(scrape(port), "seaprop_rpc_duration_seconds_count", method("RunService/GetRun")),
            get_runs + 5);
  EXPECT_EQ(http_get(port, "/nothing-here").status, 404);
}

TEST(MetricsEndpoint, OffUnlessConfigured) {
  ServiceHarness service;
  EXPECT_EQ(service.metrics_port(), 0);
  EXPECT_EQ(service.server_log().find("metrics"), std::string::npos) << service.server_log();
}

class MetricsStartup : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/seaprop_metrics_startup_XXXXXX";
    dir_ = mkdtemp(tmpl);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  int start(const std::vector<std::string>& flags, std::string* log) {
    std::vector<std::string> argv = {binary_path("server/seaprop-server"), "--listen", "127.0.0.1:0", "--db",
                                     dir_ + "/seaprop.db"};
    argv.insert(argv.end(), flags.begin(), flags.end());
    const std::string log_path = dir_ + "/server-" + std::to_string(starts_++) + ".log";
    Process server(argv, log_path);
    // A server that started anyway would wait for a signal.
    if (!wait_until([&] { return !server.running(); }, std::chrono::seconds(20))) server.signal(SIGTERM);
    const int status = server.wait();
    *log = read_file(log_path);
    return status;
  }
  std::string dir_;
  int starts_ = 0;
};

TEST_F(MetricsStartup, ATakenMetricsPortIsExitCode3NamingTheAddress) {
  const int taken = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  ASSERT_EQ(bind(taken, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  ASSERT_EQ(listen(taken, 1), 0);
  ASSERT_EQ(getsockname(taken, reinterpret_cast<sockaddr*>(&addr), &len), 0);
  const std::string address = "127.0.0.1:" + std::to_string(ntohs(addr.sin_port));
  std::string log;
  EXPECT_EQ(start({"--metrics-listen", address}, &log), 3);
  close(taken);
  EXPECT_NE(log.find("event=listen_failed metrics.listen=" + address), std::string::npos) << log;
  EXPECT_NE(log.find("cannot listen on " + address), std::string::npos) << log;
  EXPECT_EQ(log.find("event=listening"), std::string::npos) << log;
}

TEST_F(MetricsStartup, ANonLoopbackOrMalformedAddressIsRefusedWithExitCode1) {
  std::string log;
  EXPECT_EQ(start({"--metrics-listen", "0.0.0.0:9464"}, &log), 1);
  EXPECT_NE(log.find("metrics.listen: '0.0.0.0:9464' is not a loopback address"), std::string::npos) << log;
  EXPECT_NE(log.find("--allow-insecure"), std::string::npos) << log;
  // civetweb would take a list, and bind the second address to every interface.
  EXPECT_EQ(start({"--metrics-listen", "127.0.0.1:9464,0.0.0.0:9465"}, &log), 1);
  EXPECT_NE(log.find("metrics.listen: must be host:port"), std::string::npos) << log;
  EXPECT_EQ(start({"--metrics-listen", "9464"}, &log), 1);
  EXPECT_NE(log.find("metrics.listen: must be host:port"), std::string::npos) << log;
  EXPECT_EQ(start({"--metrics-listen", "127.0.0.1:70000"}, &log), 1);
  EXPECT_NE(log.find("port 0..65535"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/seaprop.db"));
}

}  // namespace
}  // namespace seaprop::testing
