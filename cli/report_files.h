// Writes a validation report (engine/report/validation_report.h) to a
// directory: README.md and one SVG per figure (cli/plot_svg.h). Shared by
// `seaprop report` and tests/validation/validation_report_test.cc.
#pragma once

#include <string>

#include "engine/common/status.h"
#include "engine/report/report_model.h"

namespace seaprop::cli {

// Creates `dir` if needed; errors name the file that could not be written.
Status write_report_files(const report::ValidationReport& report, const std::string& dir);

}  // namespace seaprop::cli
