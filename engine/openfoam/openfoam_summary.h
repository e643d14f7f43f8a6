// The run summary of an openfoam-backend run: the same summary.json as the
// built-in engine's (engine/summary/run_summary.h) over the plugin's series,
// with the backend's settings (domain, mesh preset, cells, ranks, solver,
// time step, wall time) in its "engine" block and the limits of what the
// domain resolves in its notes.
#pragma once

#include <string>

#include "engine/common/status.h"
#include "engine/openfoam/openfoam_case_plan.h"
#include "engine/openfoam/openfoam_runner.h"
#include "engine/simulation/case_model.h"

namespace seaprop {

Result<std::string> openfoam_summary_json(const CaseModel& model, const OpenFoamCasePlan& plan,
                                          const OpenFoamRunResult& run);

// The WAVE_TANK domain's (engine/openfoam/wave_tank_summary.cc): its
// "wave_tank" block holds the input wave, the first harmonic and period at
// mid-tank in the incident-only window (and later, with the reflection
// present), every gauge's first harmonic, and the reflection coefficient.
Result<std::string> wave_tank_summary_json(const CaseModel& model, const OpenFoamCasePlan& plan,
                                           const OpenFoamRunResult& run);

// The PROPELLER_BELOW_WAVES domain's (engine/openfoam/below_waves_summary.cc):
// `disk_summary` (the disk's, as for open water) with a "below_waves" block:
// the wave measured beside the disk and the disk's KT, KQ, J, thrust and
// torque (mean, first harmonic at the encounter frequency) beside the
// built-in engine's on the same case.
Result<std::string> below_waves_summary_json(const CaseModel& model, const OpenFoamCasePlan& plan,
                                             const OpenFoamRunResult& run, const std::string& disk_summary);

}  // namespace seaprop
