// A study sweeping the DTC wave cases' λ/Lpp (0.187, 0.303, 0.451: thesis
// cases 1-3, THESIS_CASES.md) gives three runs and a study table with one
// row per swept value.
#include <gtest/gtest.h>

#include "tests/integration/service_harness.h"

namespace seaprop::testing {
namespace {

TEST(Study, WaveSweepGivesThreeRunsAndATableRowPerValue) {
  ServiceHarness service;
  const std::int64_t case_id = service.create_case(source_path("examples/dtc_waves_case1.yaml"));
  service.start_worker("w");
  std::string out, err;
  ASSERT_EQ(service.run_cli({"study", std::to_string(case_id), "--sweep",
                             "environment.regular.wavelength_over_lpp=0.187,0.303,0.451", "--set",
                             "numerics.duration_s=8", "--json"},
                            &out, &err),
            0)
      << err;
  v1::ListRunsRequest list;
  list.set_case_id(case_id);
  v1::ListRunsResponse runs;
  ASSERT_TRUE(service.client().list_runs(list, &runs).ok());
  ASSERT_EQ(runs.runs_size(), 3);
  const std::int64_t study_id = runs.runs(0).study_id();
  ASSERT_GT(study_id, 0);
  for (const auto& run : runs.runs()) {
    EXPECT_EQ(run.study_id(), study_id);
    EXPECT_EQ(service.wait_final(run.id(), std::chrono::seconds(60)).state(), v1::SUCCEEDED);
  }
  v1::GetStudyResponse study;
  ASSERT_TRUE(service.client().get_study(study_id, &study).ok());
  ASSERT_EQ(study.table().rows_size(), 3);
  EXPECT_EQ(study.table().rows(0).label(), "0.187");
  EXPECT_EQ(study.table().rows(1).label(), "0.303");
  EXPECT_EQ(study.table().rows(2).label(), "0.451");
  EXPECT_GT(study.table().metric_names_size(), 0);

  // The CLI prints the table and plots a metric against the swept value.
  ASSERT_EQ(service.run_cli({"compare", "--study", std::to_string(study_id)}, &out, &err), 0) << err;
  EXPECT_NE(out.find("0.303"), std::string::npos);
  const std::string svg = service.dir() + "/study.svg";
  ASSERT_EQ(service.run_cli({"plot", "--study", std::to_string(study_id), "--metric",
                             study.table().metric_names(0), "-o", svg}, &out, &err), 0) << err;
  EXPECT_EQ(read_file(svg).rfind("<?xml", 0), 0u);
}

}  // namespace
}  // namespace seaprop::testing
