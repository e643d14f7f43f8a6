// The openfoam backend's WAVE_TANK domain: a 2-D numerical wave tank for the
// case's regular wave (interFoam; OpenFOAM v1912's StokesI/II/V wave-making
// inlet, a sponge layer before the far wall, wave gauges every λ/8).
//
// The settings are those of the study in docs/openfoam_backend.md ("The
// wave tank"): λ/84 along the tank, H/16 over a band of ±H about the still
// water level, Crank–Nicolson 0.9, maxCo 0.5, a damping layer over the last
// 1.5 λ; there the first harmonic at mid-tank came within 3.1 % of H/2 and
// the period within 0.25 % while only the incident wave is present.
#pragma once

#include "engine/common/status.h"
#include "engine/openfoam/openfoam_case_plan.h"
#include "engine/simulation/case_model.h"

namespace seaprop {

// Called by plan_openfoam_case() for openfoam.domain WAVE_TANK; refuses by
// field path what the tank cannot honour (an irregular or calm sea, a fixed
// time step, a calm run-in, the disk's settings).
Result<OpenFoamCasePlan> plan_wave_tank(const CaseModel& model, const OpenFoamRunOptions& options);

}  // namespace seaprop
