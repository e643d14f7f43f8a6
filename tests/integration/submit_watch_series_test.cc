// Submit → watch live → the stored series and summary are the bytes a local
// `seaprop run` of the same case writes (the engine is deterministic,
// simulation.h; the CSV writer is shared, series_csv.h).
#include <gtest/gtest.h>

#include "tests/integration/service_harness.h"

namespace seaprop::testing {
namespace {

TEST(SubmitWatchSeries, WatchedRunSeriesAndSummaryEqualLocalRunBytes) {
  ServiceHarness service;
  const std::string case_path = source_path("examples/dtc_calm.yaml");
  const LocalRun local = run_locally(case_path, service.dir());
  ASSERT_FALSE(local.series_csv.empty());

  service.start_worker("w1");
  const std::int64_t case_id = service.create_case(case_path);
  std::string out, err;
  // The real CLI, as a user runs it: submit and watch to the end.
  ASSERT_EQ(service.run_cli({"submit", std::to_string(case_id), "--watch", "--plain"}, &out, &err), 0) << err;
  const std::int64_t run_id = std::stoll(out);
  EXPECT_NE(out.find("state=SUCCEEDED"), std::string::npos) << out;
  // The watch names the case by its name and revision (dtc_calm.yaml's name).
  EXPECT_NE(out.find("case=\"dtc-calm-fn0139 r1\""), std::string::npos) << out;

  std::string csv;
  ASSERT_EQ(service.run_cli({"series", std::to_string(run_id)}, &csv, &err), 0) << err;
  EXPECT_EQ(csv, local.series_csv);

  v1::GetSummaryResponse summary;
  ASSERT_TRUE(service.client().get_summary(run_id, &summary).ok());
  std::string local_summary = local.summary_json;
  while (!local_summary.empty() && local_summary.back() == '\n') local_summary.pop_back();
  EXPECT_EQ(summary.summary_json(), local_summary);

  const v1::Run run = service.get_run(run_id);
  EXPECT_EQ(run.state(), v1::SUCCEEDED);
  EXPECT_EQ(run.attempt(), 1);
}

}  // namespace
}  // namespace seaprop::testing
