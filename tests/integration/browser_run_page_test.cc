// The web monitor in a real browser (label "browser"; skipped, saying so,
// where Debian's chromium is absent): headless chromium logs in through the
// login form, opens the run page of a live DTC wave run and follows it to
// the end. The thrust chart must hold every point the stream sent, the
// stream must have covered every step once, and the summary tables must show
// GetSummary's numbers. Screenshots of the live and the finished page are
// kept in build/test-artifacts/.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "tests/integration/headless_browser.h"

namespace seaprop::testing {
namespace {

// The number at a dotted path of the summary JSON (null when absent).
nlohmann::json at_path(const nlohmann::json& j, const std::string& path) {
  const nlohmann::json* v = &j;
  for (size_t start = 0; start <= path.size();) {
    size_t dot = path.find('.', start);
    if (dot == std::string::npos) dot = path.size();
    const std::string key = path.substr(start, dot - start);
    if (!v->is_object() || !v->contains(key)) return nullptr;
    v = &(*v)[key];
    start = dot + 1;
  }
  return *v;
}

// What the page received, for a failure message.
std::string page_state(HeadlessBrowser& browser) {
  return browser
      .evaluate(
          "JSON.stringify({next: seaprop.nextStep, updates: seaprop.updates, points: seaprop.points,"
          " errors: seaprop.errors, reconnects: seaprop.reconnects, final: Boolean(seaprop.final),"
          " summary: Boolean(seaprop.summary), summaryError: seaprop.summaryError})")
      .dump();
}

// True for a statistic of channels.NAME below 1e-9 of the channel's scale.
bool is_channel_noise(const nlohmann::json& summary, const std::string& metric, double value) {
  if (metric.rfind("channels.", 0) != 0) return false;
  const std::string name = metric.substr(9, metric.find('.', 9) - 9);
  const nlohmann::json& channel = summary["channels"][name];
  if (!channel["min"].is_number() || !channel["max"].is_number()) return false;
  const double scale = std::max(std::abs(channel["min"].get<double>()), std::abs(channel["max"].get<double>()));
  return std::abs(value) < 1e-9 * scale;
}

// Every number the run page's summary tables show is GetSummary's: the
// cell's data-value exactly, its text to 6 significant digits.
void expect_summary_is_get_summarys(HeadlessBrowser& browser, ServiceHarness& service, std::int64_t run_id) {
  v1::GetSummaryResponse summary;
  ASSERT_TRUE(service.client().get_summary(run_id, &summary).ok());
  const nlohmann::json expected = nlohmann::json::parse(summary.summary_json());
  const nlohmann::json cells = browser.evaluate(
      "[...document.querySelectorAll('#summary td[data-metric]')].map(td => [td.dataset.metric, td.dataset.value ?? "
      "null,"
      " td.textContent])");
  ASSERT_TRUE(cells.is_array());
  int checked = 0;
  int noise = 0;
  for (const auto& cell : cells) {
    const std::string metric = cell[0];
    const nlohmann::json want = at_path(expected, metric);
    if (!want.is_number()) {
      EXPECT_EQ(cell[2], "–") << metric;
      continue;
    }
    ASSERT_TRUE(cell[1].is_string()) << metric;
    EXPECT_EQ(std::stod(cell[1].get<std::string>()), want.get<double>()) << metric;
    // The text shows 6 significant digits of the same number, or 0 for a
    // channel statistic below 1e-9 of the channel's max(|min|, |max|)
    // (round-off, as the CLI prints it: cli/value_format.h).
    const double shown = std::stod(cell[2].get<std::string>());
    const double value = want.get<double>();
    if (is_channel_noise(expected, metric, value)) {
      EXPECT_EQ(cell[2], "0") << metric << " = " << value;
      ++noise;
    } else {
      EXPECT_NEAR(shown, value, 5e-6 * std::abs(value) + 1e-300) << metric;
    }
    ++checked;
  }
  // Channel statistics of every channel, both propulsive-factor columns, the
  // motions and both RAOs.
  EXPECT_GT(checked, 150) << cells;
  // The constant channels (shaft speed, towed resistance) have round-off statistics.
  EXPECT_GT(noise, 0) << cells;
  for (const char* metric : {"channels.thrust.mean", "propulsive_factors_calm.etaD", "propulsive_factors.etaD",
                             "motions.rao.heave_over_zeta.from_series.amplitude"}) {
    EXPECT_NE(cells.dump().find(std::string("\"") + metric + "\""), std::string::npos) << metric;
  }
}

TEST(BrowserRunPage, LiveDtcWaveRunIsChartedWholeAndItsSummaryShowsGetSummarysNumbers) {
  ServiceHarness service(ServerFlags{5000, 250, 100, {"--http-listen", "127.0.0.1:0"}});
  std::string why;
  if (HeadlessBrowser::find_chromium().empty()) GTEST_SKIP() << "browser test skipped: chromium not found";
  auto browser = HeadlessBrowser::launch(service.dir(), 1400, 1000, &why);
  ASSERT_TRUE(browser) << why;
  const int port = service.http_port();
  ASSERT_GT(port, 0) << service.server_log();
  const std::string base = "http://127.0.0.1:" + std::to_string(port);

  const std::int64_t case_id = service.create_case(source_path("examples/dtc_waves_case1.yaml"));
  // 3315 steps at 400 samples/s: about 8 s live, long enough to see it run.
  service.start_worker("w", {"--max-samples-per-s", "400", "--batch-max-ms", "100"});
  const std::int64_t run_id = service.submit(case_id);
  const std::string run_path = "/runs/" + std::to_string(run_id);

  // The login form, as a person would use it; then the run page.
  ASSERT_TRUE(browser->navigate(base + run_path));
  EXPECT_EQ(browser->evaluate("location.pathname"), "/login");
  browser->evaluate("document.querySelector('input[name=token]').value = '" + service.user_token() +
                    "'; document.querySelector('form.login').submit(); true");
  ASSERT_TRUE(browser->wait_for("location.pathname === '" + run_path + "' && document.readyState === 'complete'",
                                std::chrono::seconds(10)));
  EXPECT_EQ(browser->evaluate("document.cookie"), "") << "the session cookie must be HttpOnly";

  // Live: points arrive while the run is RUNNING (past step 1000, t ~ 9 s:
  // the waves have come in).
  ASSERT_TRUE(
      browser->wait_for("window.seaprop && (window.seaprop.points.thrust || 0) > 200 && seaprop.nextStep > 1000 && "
                        "!window.seaprop.final",
                        std::chrono::seconds(30)))
      << page_state(*browser);
  EXPECT_EQ(service.get_run(run_id).state(), v1::RUNNING);
  EXPECT_TRUE(browser->screenshot(test_artifact("web_run_page_live.png")));

  const v1::Run run = service.wait_final(run_id, std::chrono::seconds(60));
  ASSERT_EQ(run.state(), v1::SUCCEEDED) << run.error();
  ASSERT_TRUE(
      browser->wait_for("window.seaprop.final && window.seaprop.summary && "
                        "document.querySelector('#channel-stats') !== null",
                        std::chrono::seconds(20)))
      << page_state(*browser);
  const nlohmann::json page = browser->evaluate(
      "({next: seaprop.nextStep, dup: seaprop.duplicateSteps, gaps: seaprop.gaps, points: seaprop.points.thrust,"
      " drawn: seaprop.drawn.length, updates: seaprop.updates,"
      " chart: Chart.getChart(document.querySelector('canvas[data-chart=thrust]')).data.datasets[0].data.length})");
  EXPECT_EQ(page["next"], run.stored_steps()) << page;
  EXPECT_EQ(page["dup"], 0) << page;
  EXPECT_EQ(page["gaps"], 0) << page;
  EXPECT_EQ(page["chart"], page["points"]) << "the chart holds every point the stream sent: " << page;
  // Decimated (ChartFeed), yet enough to draw the run: 3315 steps.
  EXPECT_GT(page["points"].get<int>(), 300) << page;
  EXPECT_LE(page["points"].get<int>(), run.stored_steps()) << page;
  EXPECT_EQ(page["drawn"], page["updates"]) << "every update was drawn: " << page;

  expect_summary_is_get_summarys(*browser, service, run_id);
  EXPECT_EQ(browser->evaluate("document.querySelector('#events').textContent.includes('succeeded')"), true);
  EXPECT_TRUE(browser->screenshot(test_artifact("web_run_page.png")));
}

}  // namespace
}  // namespace seaprop::testing
