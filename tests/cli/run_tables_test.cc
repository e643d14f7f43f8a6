// The run listings and a study's tables as `seaprop runs`, `show`, `study`
// and `compare --study` print them (issue 16 item 6, issue 17 item 4).
#include <gtest/gtest.h>

#if defined(SEAPROP_WITH_CLIENT)
#include <sstream>

#include "cli/run_tables.h"
#include "cli/text_grid.h"

namespace seaprop::cli {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(RunTables, ARunIsListedByItsCaseNameAndRevision) {
  v1::Run run;
  run.set_case_id(4);
  run.set_case_revision(2);
  run.set_case_name("dtc-waves-case3");
  EXPECT_EQ(case_label(run), "dtc-waves-case3 r2");
  run.clear_case_name();  // a server from before Run.case_name
  EXPECT_EQ(case_label(run), "#4 r2");
}

v1::GetStudyResponse time_step_study() {
  v1::GetStudyResponse study;
  study.mutable_study()->set_field_path("numerics.time_step_s");
  const char* values[] = {"0.004", "0.002", "0.001"};
  study.mutable_table()->add_metric_names("channels.thrust.mean");
  for (int i = 0; i < 3; ++i) {
    v1::Run* run = study.add_runs();
    run->set_id(12 + i);
    run->set_case_name("dtc-waves-case3");
    run->set_case_revision(1);
    auto* channel = run->add_channels();
    channel->set_name("thrust");
    channel->set_unit("N");
    v1::MetricRow* row = study.mutable_table()->add_rows();
    row->set_run_id(12 + i);
    row->set_label(values[i]);
    row->set_state(v1::SUCCEEDED);
    row->add_values(18.6 + 0.01 * i);
  }
  for (const char* metric : {"channels.thrust.mean", "channels.torque.mean", "channels.KT.mean", "channels.KQ.mean"}) {
    v1::StudyVerification* v = study.add_verification();
    v->set_metric(metric);
    for (const char* value : {"0.001", "0.002", "0.004"}) v->add_values(value);
    v->set_fine(18.6123456);
    v->set_medium(18.6234567);
    v->set_coarse(18.6345678);
    v->set_refinement_ratio(2);
    v->set_convergence_ratio(-0.123456);
    v->set_convergence_type("oscillatory");
    v->set_range_uncertainty(0.0333333);
    v->set_note(
        "no observed order: the solutions oscillate, so the Richardson extrapolation and the GCI do not "
        "apply; the range uncertainty (Eq. 56) stands for them");
  }
  return study;
}

TEST(RunTables, AStudyTableHeadsEachRunWithItsValueRunAndState) {
  const MetricTableText table = study_table_text(time_step_study());
  ASSERT_EQ(table.heading_names, (std::vector<std::string>{"numerics.time_step_s", "run", "state"}));
  ASSERT_EQ(table.runs.size(), 3u);
  EXPECT_EQ(table.runs[1].heading, (std::vector<std::string>{"0.002", "13", "SUCCEEDED"}));
  EXPECT_EQ(table.channel_units.at("thrust"), "N");
}

TEST(RunTables, TheVerificationBlockOfFourOutputsFitsIn120Columns) {
  const std::string text = render_verification(time_step_study(), 120);
  ASSERT_NE(text.find("verification"), std::string::npos);
  for (const auto& line : lines_of(text)) EXPECT_LE(display_width(line), 120u) << line;
  std::size_t header = 0;
  for (const auto& line : lines_of(text))
    if (line.rfind("metric ", 0) == 0) ++header;
  EXPECT_EQ(header, 1u) << text;  // the four outputs side by side in one block
  EXPECT_NE(text.find("oscillatory"), std::string::npos) << text;
  // The same note of the four outputs once, naming them.
  EXPECT_NE(text.find("note: channels.thrust.mean, channels.torque.mean, channels.KT.mean, channels.KQ.mean: no "
                      "observed order"),
            std::string::npos)
      << text;
  EXPECT_EQ(render_verification(v1::GetStudyResponse(), 120), "");
}

}  // namespace
}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
