// The validation report of issue 5: fresh in-process runs of every case in
// docs/validation/cases.md with both propeller models (actuator disk and
// blade-resolved), compared with the thesis's measured and computed values.
//
// Usage:
//   report::ReportOptions options;
//   options.examples_dir = "examples";
//   auto r = report::build_validation_report(options);     // runs ~30 cases
//   if (r.is_ok()) {
//     std::string md = report::render_markdown(*r);        // docs/validation/README.md
//     for (const auto& check : r->tolerance_checks()) ...  // the rows with a stated tolerance
//   }
//
// Every tolerance is one stated by docs/validation/cases.md or issue 5 (DTC calm
// water: 6 % on thrust and torque; the GCI helper on Table 2: ±0.005); all
// other rows are reported without pass/fail. Trend statements are decided
// from the runs by the criterion printed with them.
#pragma once

#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/report/report_model.h"

namespace seaprop::report {

struct ReportOptions {
  std::string examples_dir = "examples";  // the case files (examples/*.yaml)
  int threads = 0;                        // <= 0: hardware concurrency
  std::string command;                    // written into the header
  std::string commit;                     // written into the header
  // openfoam PROPELLER_BELOW_WAVES run directories (summary.json): a section
  // with their side-by-side tables (engine/report/openfoam_section.h).
  std::vector<std::string> openfoam_runs;
};

// Runs the cases and assembles the report. Errors: a case file that does not
// load or a run that fails (the message names the case).
Result<ValidationReport> build_validation_report(const ReportOptions& options);

// docs/validation/README.md: header (command, commit, run time), one section
// per case with its tables, notes and figure links, the trend statements,
// and the list of toleranced rows with their verdicts.
std::string render_markdown(const ValidationReport& report);

}  // namespace seaprop::report
