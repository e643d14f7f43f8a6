// The openfoam backend's PROPELLER_BELOW_WAVES domain: the thesis's actuator
// disk at the case's shaft depth below its regular head wave, with no hull,
// in the propeller's frame (interFoam, laminar). The stream U_c = V past the
// disk and the wave at the encounter frequency come from the plugin
// library's waveCurrentInlet conditions; a sponge before the outlet damps
// the wave back to the stream. The wave-tank study's settings (Crank–
// Nicolson 0.9, MULES without sub-cycles, maxCo 0.5) are kept; the coarse
// preset is λ/42 along the stream and D/8 at the disk, so that a run fits a
// CI budget: the summary measures the wave the disk actually meets.
#pragma once

#include "engine/common/status.h"
#include "engine/openfoam/openfoam_case_plan.h"
#include "engine/simulation/case_model.h"

namespace seaprop {

// Called by plan_openfoam_case() for openfoam.domain PROPELLER_BELOW_WAVES;
// refuses by field path what the domain cannot honour (no hull: a wake
// fraction, free surge, motions; a sea that is not a regular head wave; the
// disk's tip above the wave's trough).
Result<OpenFoamCasePlan> plan_below_waves(const CaseModel& model, const OpenFoamRunOptions& options);

}  // namespace seaprop
