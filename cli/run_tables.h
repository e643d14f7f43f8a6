// Text tables of runs shared by `seaprop runs`, `show` and `compare`.
#pragma once

#if defined(SEAPROP_WITH_CLIENT)

#include "seaprop/v1/runs.pb.h"

namespace seaprop::cli {

// One line per run: id, state, case and revision, model, backend, attempt,
// progress, created, and for a QUEUED run no worker can take, what it waits for.
void print_run_line(const v1::Run& run);

// Metric table (study or comparison) as aligned text: one row per run.
void print_metric_table(const v1::MetricTable& table);

}  // namespace seaprop::cli

#endif  // SEAPROP_WITH_CLIENT
