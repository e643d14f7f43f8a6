// A study sweeping the DTC wave cases' λ/Lpp (0.187, 0.303, 0.451: thesis
// cases 1-3, docs/validation/cases.md) gives three runs and a study table with one
// row per swept value.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/analysis/verification.h"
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
  // Issue 17 item 4: by default the table of a 3-run study fits in 120
  // columns (it printed ~400 columns per row), names the case and holds the
  // key outputs.
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    EXPECT_LE(line.size(), 120u) << line;
    EXPECT_EQ(line.find('\t'), std::string::npos) << line;
  }
  EXPECT_NE(out.find("dtc-waves-case1 r1"), std::string::npos) << out;
  EXPECT_NE(out.find("channels.thrust.first_harmonic.amplitude"), std::string::npos) << out;
  EXPECT_NE(out.find("propulsive_factors.etaD"), std::string::npos) << out;
  EXPECT_EQ(out.find("channels.heave_rate.first_harmonic.window_start_s"), std::string::npos) << out;
  ASSERT_EQ(service.run_cli({"compare", "--study", std::to_string(study_id), "--all"}, &out, &err), 0) << err;
  EXPECT_NE(out.find("channels.heave_rate.first_harmonic.window_start_s"), std::string::npos) << out;
  // Issue 16 item 6: the run listing names the case, not "case 1 r1".
  ASSERT_EQ(service.run_cli({"runs", "--study", std::to_string(study_id)}, &out, &err), 0) << err;
  EXPECT_NE(out.find("\tdtc-waves-case1 r1\t"), std::string::npos) << out;
  const std::string svg = service.dir() + "/study.svg";
  ASSERT_EQ(service.run_cli({"plot", "--study", std::to_string(study_id), "--metric",
                             study.table().metric_names(0), "-o", svg}, &out, &err), 0) << err;
  EXPECT_EQ(read_file(svg).rfind("<?xml", 0), 0u);
}

// A study over a discretisation parameter (issue 5 item 3): three blade
// angle increments (4°, 2°, 1°, refinement ratio 2) give the verification
// quantities of the key outputs, equal to engine/analysis/verification.h
// applied to the three runs' summaries.
TEST(Study, AngleIncrementStudyReportsTheVerificationOfItsKeyOutputs) {
  ServiceHarness service;
  const std::int64_t case_id = service.create_case(source_path("examples/dtc_calm.yaml"));
  service.start_worker("w");
  std::string out, err;
  ASSERT_EQ(service.run_cli({"study", std::to_string(case_id), "--model", "blade", "--sweep",
                             "numerics.angle_increment_deg=4,2,1", "--set", "numerics.duration_s=3", "--set",
                             "numerics.analysis_start_s=1"},
                            &out, &err),
            0)
      << err;
  v1::ListRunsRequest list;
  list.set_case_id(case_id);
  v1::ListRunsResponse runs;
  ASSERT_TRUE(service.client().list_runs(list, &runs).ok());
  ASSERT_EQ(runs.runs_size(), 3);
  const std::int64_t study_id = runs.runs(0).study_id();
  for (const auto& run : runs.runs())
    ASSERT_EQ(service.wait_final(run.id(), std::chrono::seconds(120)).state(), v1::SUCCEEDED);

  v1::GetStudyResponse study;
  ASSERT_TRUE(service.client().get_study(study_id, &study).ok());
  ASSERT_EQ(study.verification_size(), 4);  // mean thrust, torque, KT, KQ
  // The summaries of the runs at 1° (fine), 2° (medium) and 4° (coarse).
  std::map<std::string, nlohmann::json> by_value;
  for (int i = 0; i < study.study().values_size(); ++i) {
    v1::GetSummaryResponse summary;
    ASSERT_TRUE(service.client().get_summary(study.study().run_ids(i), &summary).ok());
    by_value[study.study().values(i)] = nlohmann::json::parse(summary.summary_json());
  }
  for (const auto& v : study.verification()) {
    SCOPED_TRACE(v.metric());
    const std::string channel = v.metric().substr(9, v.metric().size() - 9 - 5);  // channels.<name>.mean
    const double s1 = by_value["1"]["channels"][channel]["mean"], s2 = by_value["2"]["channels"][channel]["mean"],
                 s3 = by_value["4"]["channels"][channel]["mean"];
    ASSERT_EQ(v.values_size(), 3);
    EXPECT_EQ(v.values(0), "1");
    EXPECT_EQ(v.values(2), "4");
    EXPECT_EQ(v.fine(), s1);
    EXPECT_EQ(v.medium(), s2);
    EXPECT_EQ(v.coarse(), s3);
    EXPECT_DOUBLE_EQ(v.refinement_ratio(), 2.0);
    auto expected = grid_convergence({s1, s2, s3, 2.0});
    ASSERT_TRUE(expected.is_ok()) << expected.status().message();
    EXPECT_EQ(v.convergence_type(), convergence_type_name(expected->type));
    EXPECT_DOUBLE_EQ(v.range_uncertainty(), range_uncertainty({s1, s2, s3}));
    EXPECT_EQ(v.has_observed_order(), expected->richardson.has_value());
    if (expected->richardson) {
      EXPECT_DOUBLE_EQ(v.observed_order(), expected->richardson->observed_order);
      EXPECT_DOUBLE_EQ(v.extrapolated(), expected->richardson->extrapolated);
      EXPECT_DOUBLE_EQ(v.gci_fine(), expected->richardson->gci21);
    }
  }
  // The CLI's study view prints the block.
  ASSERT_EQ(service.run_cli({"compare", "--study", std::to_string(study_id)}, &out, &err), 0) << err;
  EXPECT_NE(out.find("verification"), std::string::npos) << out;
  EXPECT_NE(out.find("channels.KT.mean"), std::string::npos) << out;
}

// A study over a physical parameter (λ/Lpp) has no verification block.
TEST(Study, NonDiscretisationSweepHasNoVerification) {
  ServiceHarness service;
  const std::int64_t case_id = service.create_case(source_path("examples/dtc_calm.yaml"));
  service.start_worker("w");
  std::string out, err;
  ASSERT_EQ(service.run_cli({"study", std::to_string(case_id), "--sweep", "operation.froude_number=0.13,0.139,0.15",
                             "--set", "numerics.duration_s=3", "--set", "numerics.analysis_start_s=1"},
                            &out, &err),
            0)
      << err;
  v1::ListRunsRequest list;
  list.set_case_id(case_id);
  v1::ListRunsResponse runs;
  ASSERT_TRUE(service.client().list_runs(list, &runs).ok());
  ASSERT_EQ(runs.runs_size(), 3);
  for (const auto& run : runs.runs())
    ASSERT_EQ(service.wait_final(run.id(), std::chrono::seconds(120)).state(), v1::SUCCEEDED);
  v1::GetStudyResponse study;
  ASSERT_TRUE(service.client().get_study(runs.runs(0).study_id(), &study).ok());
  EXPECT_EQ(study.verification_size(), 0);
}

}  // namespace
}  // namespace seaprop::testing
