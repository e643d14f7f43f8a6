// The study page in a real browser (label browser; skipped, saying so,
// where chromium is absent): a time-step study of the DTC in regular waves
// (thesis Table 10 case 1, 8 s; three runs at ratio 2) shows GetStudy's swept value vs metrics table, its
// verification block (mean thrust, torque, KT, KQ) and the metric vs swept
// value plot with a point per run. A screenshot is kept in
// build/test-artifacts/web_study_page.png.
#include <gtest/gtest.h>

#include "tests/integration/headless_browser.h"

namespace seaprop::testing {
namespace {

TEST(BrowserStudyPage, TimeStepStudyShowsGetStudysTableVerificationAndPlot) {
  if (HeadlessBrowser::find_chromium().empty()) GTEST_SKIP() << "browser test skipped: chromium not found";
  ServiceHarness service(ServerFlags{5000, 250, 100, {"--http-listen", "127.0.0.1:0"}});
  std::string why;
  auto browser = HeadlessBrowser::launch(service.dir(), 1400, 1000, &why);
  ASSERT_TRUE(browser) << why;
  const std::string base = "http://127.0.0.1:" + std::to_string(service.http_port());
  const std::int64_t case_id = service.create_case(source_path("examples/dtc_waves_case1.yaml"));
  service.start_worker("w");
  std::string out, err;
  ASSERT_EQ(service.run_cli({"study", std::to_string(case_id), "--sweep", "numerics.time_step_s=0.008,0.004,0.002",
                             "--set", "numerics.duration_s=8", "--set", "numerics.analysis_start_s=5.4"},
                            &out, &err),
            0)
      << err;
  v1::ListRunsRequest list;
  list.set_case_id(case_id);
  v1::ListRunsResponse runs;
  ASSERT_TRUE(service.client().list_runs(list, &runs).ok());
  ASSERT_EQ(runs.runs_size(), 3);
  for (const auto& run : runs.runs())
    ASSERT_EQ(service.wait_final(run.id(), std::chrono::seconds(60)).state(), v1::SUCCEEDED);
  const std::int64_t study_id = runs.runs(0).study_id();
  v1::GetStudyResponse study;
  ASSERT_TRUE(service.client().get_study(study_id, &study).ok());

  const std::string path = "/studies/" + std::to_string(study_id);
  ASSERT_TRUE(log_in(*browser, base, path, service.user_token()));
  ASSERT_TRUE(browser->wait_for("window.seaprop && window.seaprop.studyPlot", std::chrono::seconds(10)));
  EXPECT_EQ(browser->evaluate("seaprop.studyPlot.data.datasets[0].data.length"), 3);

  // Each table cell is GetStudy's value of its row and column (6 digits).
  const nlohmann::json table = browser->evaluate(
      "({head: [...document.querySelectorAll('#study-table thead th')].map(th => th.textContent),"
      " rows: [...document.querySelectorAll('#study-table tbody tr')].map(tr => [...tr.children].map(td => "
      "td.textContent))})");
  ASSERT_EQ(table["rows"].size(), 3u) << table;
  int checked = 0;
  for (int r = 0; r < study.table().rows_size(); ++r) {
    const v1::MetricRow& row = study.table().rows(r);
    EXPECT_EQ(table["rows"][r][0], row.label());
    for (size_t c = 3; c < table["head"].size(); ++c) {
      const std::string metric = table["head"][c];
      int column = -1;
      for (int i = 0; i < study.table().metric_names_size(); ++i)
        if (study.table().metric_names(i) == metric) column = i;
      ASSERT_GE(column, 0) << metric;
      const double want = row.values(column);
      EXPECT_NEAR(std::stod(table["rows"][r][c].get<std::string>()), want, 5e-6 * std::abs(want)) << metric;
      ++checked;
    }
  }
  EXPECT_GE(checked, 3 * 4) << "thrust, torque, KT and KQ at least: " << table;

  ASSERT_EQ(study.verification_size(), 4);
  const nlohmann::json verification = browser->evaluate(
      "[...document.querySelectorAll('#verification tbody tr')].map(tr => [tr.children[0].textContent, "
      "tr.children[2].textContent])");
  ASSERT_EQ(verification.size(), 4u) << verification;
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(verification[i][0], study.verification(i).metric());
    EXPECT_NEAR(std::stod(verification[i][1].get<std::string>()), study.verification(i).fine(),
                5e-6 * std::abs(study.verification(i).fine()));
  }
  EXPECT_TRUE(browser->screenshot(test_artifact("web_study_page.png")));
  // The runs list of the study, from its link.
  ASSERT_TRUE(browser->navigate(base + "/runs?study=" + std::to_string(study_id)));
  EXPECT_EQ(browser->evaluate("document.querySelectorAll('#runs tbody tr[data-run-id]').length"), 3);
  EXPECT_TRUE(browser->screenshot(test_artifact("web_runs_list.png")));
}

}  // namespace
}  // namespace seaprop::testing
