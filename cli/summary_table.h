// Human-readable rendering of a run summary (summary.json) for the terminal.
#pragma once

#include <string>

namespace seaprop::cli {

// Renders the summary JSON text as aligned tables: channel statistics (with
// first harmonics in regular waves), propulsive factors (calm and waves side
// by side when both exist), events, estimated inputs and notes.
std::string render_summary_table(const std::string& summary_json);

}  // namespace seaprop::cli
