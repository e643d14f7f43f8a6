// The run summary (docs/engine.md §7) as JSON: channel statistics over the
// analysis window, first harmonics at the encounter frequency (regular
// waves; the earth-fixed wave probe's at the wave's own frequency), propulsive factors by the thrust identity method for the calm
// phase and the wave window side by side, wave-record statistics against
// theory, the events, and the source of every estimated input.
#pragma once

#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/common/sample_sink.h"
#include "engine/summary/series.h"
#include "engine/summary/summary_case.h"

namespace seaprop {

struct SummaryInputs {
  const SummaryCase* model = nullptr;
  const Series* series = nullptr;
  const std::vector<RunEvent>* events = nullptr;
  std::string model_name;
  std::vector<std::string> model_notes;
  // Which engine computed the series. Another backend than "builtin" gives
  // its settings (a JSON object, merged into the summary's "engine" block)
  // and the limits of what it resolves, which replace the built-in engine's.
  std::string backend = "builtin";
  std::string backend_settings_json = "{}";
  std::string backend_limits;
};

Result<std::string> run_summary_json(const SummaryInputs& inputs);

}  // namespace seaprop
