// The run page across a server restart (label browser; skipped, saying so,
// where chromium is absent): SIGTERM ends the page's stream at once
// (SampleFanout::shutdown), the server exits 0, and when it is back on the
// same ports the page's EventSource reconnects with its session cookie
// (sessions are stored) and Last-Event-ID, and follows the run to its end
// with every step once: no step twice, none missing.
#include <gtest/gtest.h>

#include <csignal>
#include <regex>

#include "tests/integration/headless_browser.h"

namespace seaprop::testing {
namespace {

TEST(BrowserRestart, RunPageKeepsUpdatingAcrossAServerRestartWithNoStepTwice) {
  if (HeadlessBrowser::find_chromium().empty()) GTEST_SKIP() << "browser test skipped: chromium not found";
  ServiceHarness service(ServerFlags{5000, 250, 100, {"--http-listen", "127.0.0.1:0"}});
  std::string why;
  auto browser = HeadlessBrowser::launch(service.dir(), 1400, 1000, &why);
  ASSERT_TRUE(browser) << why;
  const int port = service.http_port();
  ASSERT_GT(port, 0) << service.server_log();
  const std::string base = "http://127.0.0.1:" + std::to_string(port);

  const std::int64_t case_id = service.create_case(source_path("examples/dtc_waves_case1.yaml"));
  // 12 s of simulated time, ~1330 steps at 150 samples/s: ~9 s live.
  service.start_worker("w", {"--max-samples-per-s", "150", "--batch-max-ms", "100"});
  const std::int64_t run_id = service.submit(case_id, {"numerics.duration_s=12"});
  const std::string path = "/runs/" + std::to_string(run_id);
  ASSERT_TRUE(log_in(*browser, base, path, service.user_token()));
  ASSERT_TRUE(browser->wait_for("(window.seaprop.points.thrust || 0) > 100", std::chrono::seconds(30)));
  const int before = browser->evaluate("seaprop.nextStep").get<int>();

  ASSERT_EQ(service.kill_server(SIGTERM), 0);
  std::smatch m;
  const std::string log = read_file(service.dir() + "/server-0.log");
  ASSERT_TRUE(std::regex_search(log, m, std::regex("event=shutdown_complete ms=([0-9]+)"))) << log;
  std::printf("server shutdown with the page's stream open: %s ms\n", m[1].str().c_str());
  service.server_flags().extra = {"--http-listen", "127.0.0.1:" + std::to_string(port)};
  service.start_server();

  const v1::Run run = service.wait_final(run_id, std::chrono::seconds(60));
  ASSERT_EQ(run.state(), v1::SUCCEEDED) << run.error();
  ASSERT_TRUE(browser->wait_for("window.seaprop.final !== null", std::chrono::seconds(20)))
      << browser->evaluate("JSON.stringify({next: seaprop.nextStep, errors: seaprop.errors})").dump();
  const nlohmann::json page = browser->evaluate(
      "({next: seaprop.nextStep, dup: seaprop.duplicateSteps, gaps: seaprop.gaps, errors: seaprop.errors,"
      " points: seaprop.points.thrust,"
      " chart: Chart.getChart(document.querySelector('canvas[data-chart=thrust]')).data.datasets[0].data.length})");
  EXPECT_GT(run.stored_steps(), before) << "the restart came mid-run";
  EXPECT_EQ(page["next"], run.stored_steps()) << page;
  EXPECT_EQ(page["dup"], 0) << page;
  EXPECT_EQ(page["gaps"], 0) << page;
  EXPECT_GE(page["errors"].get<int>(), 1) << "the stream was cut by the shutdown: " << page;
  EXPECT_EQ(page["chart"], page["points"]) << page;
  EXPECT_TRUE(browser->wait_for("document.querySelector('#channel-stats') !== null", std::chrono::seconds(10)));
  EXPECT_TRUE(browser->screenshot(test_artifact("web_run_page_after_restart.png")));
}

}  // namespace
}  // namespace seaprop::testing
