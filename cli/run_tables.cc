#if defined(SEAPROP_WITH_CLIENT)
#include "cli/run_tables.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli/remote_common.h"
#include "cli/run_request_options.h"

namespace seaprop::cli {

void print_run_line(const v1::Run& run) {
  char progress[64];
  std::snprintf(progress, sizeof progress, "%lld steps, t=%.3g s", static_cast<long long>(run.stored_steps()),
                run.last_time_s());
  std::cout << run.id() << "\t" << state_name(run.state()) << "\tcase " << run.case_id() << " r" << run.case_revision()
            << "\t" << run.model() << "\t" << backend_text(run.backend()) << "\tattempt " << run.attempt() << "\t"
            << progress << "\t" << format_time(run.created_at());
  if (!run.waiting_for().empty()) std::cout << "\twaiting for " << run.waiting_for();
  std::cout << "\n";
}

void print_metric_table(const v1::MetricTable& table) {
  std::cout << "run\tlabel\tstate";
  for (const auto& name : table.metric_names()) std::cout << "\t" << name;
  std::cout << "\n";
  for (const auto& row : table.rows()) {
    std::cout << row.run_id() << "\t" << row.label() << "\t" << state_name(row.state());
    for (double v : row.values()) {
      char cell[32];
      std::snprintf(cell, sizeof cell, "%.6g", v);
      std::cout << "\t" << (std::isnan(v) ? "-" : cell);
    }
    std::cout << "\n";
  }
}

}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
