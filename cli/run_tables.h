// Text tables of runs shared by `seaprop runs`, `show`, `study`, `watch` and
// `compare`.
#pragma once

#if defined(SEAPROP_WITH_CLIENT)

#include <cstddef>
#include <string>

#include "cli/metric_table_view.h"
#include "seaprop/v1/run_service.pb.h"

namespace seaprop::cli {

// The case a run executes, by name and revision: "dtc-waves-case3 r1"
// ("#4 r1" from a server that does not send Run.case_name).
std::string case_label(const v1::Run& run);

// One line per run: id, state, case and revision, model, backend, attempt,
// progress, created, and for a QUEUED run no worker can take, what it waits for.
void print_run_line(const v1::Run& run);

// The tables of `compare --study` and `compare RUN...` (cli/metric_table_view.h):
// a study's heading rows are the swept value, run and state; a comparison's
// run, case, model and state.
MetricTableText study_table_text(const v1::GetStudyResponse& study);
MetricTableText compare_table_text(const v1::CompareRunsResponse& compared);

// A study's verification block (thesis Eqs. 51-56): one column per key
// output, one row per quantity; notes below, wrapped to `width`. "" when the
// study has none.
std::string render_verification(const v1::GetStudyResponse& study, std::size_t width);

// Columns of the terminal on stdout, 120 when stdout is not a terminal.
std::size_t output_width();

}  // namespace seaprop::cli

#endif  // SEAPROP_WITH_CLIENT
