// The validation report's section on the openfoam backend's disk below
// waves: the side-by-side table that a PROPELLER_BELOW_WAVES run's
// summary.json holds (OpenFOAM against the built-in engine on the same case),
// with the run's provenance. The CFD is not re-run by `seaprop report` (it
// takes ~11 min on 2 cores): `seaprop report --openfoam-run DIR` reads a run
// made with `seaprop run CASE --backend openfoam --out DIR`.
#pragma once

#include <string>

#include "engine/common/status.h"
#include "engine/report/report_model.h"

namespace seaprop::report {

// Errors: not JSON, or no below_waves.comparison block (not a
// PROPELLER_BELOW_WAVES run), each naming `run_dir`.
Result<ReportSection> openfoam_below_waves_section(const std::string& summary_json, const std::string& run_dir);

}  // namespace seaprop::report
