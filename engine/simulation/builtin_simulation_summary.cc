#include "engine/simulation/builtin_simulation.h"
#include "engine/summary/run_summary.h"

namespace seaprop {

Result<std::string> BuiltinSimulation::summary_json() const {
  if (!finished()) return Status::failed_precondition("summary: the run has not finished");
  SummaryInputs inputs{model_.get(), &series_, &events_, propeller_->name(), propeller_->notes()};
  return run_summary_json(inputs);
}

}  // namespace seaprop
