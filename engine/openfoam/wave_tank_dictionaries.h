// The OpenFOAM v1912 case of a WAVE_TANK plan (engine/openfoam/wave_tank_plan.h):
// interFoam, laminar, the wave-making inlet (waveVelocity + waveAlpha with
// the plan's Stokes model and active absorption), a wall at the far end with
// an acousticDampingSource sponge before it, the waveGauges function object
// of seaprop's plugin library, and an Allrun (blockMesh, setFields,
// decomposePar, interFoam). Pure: nothing here runs OpenFOAM.
#pragma once

#include <vector>

#include "engine/openfoam/openfoam_dictionaries.h"

namespace seaprop {

std::vector<CaseFile> wave_tank_case_files(const OpenFoamCasePlan& plan);

}  // namespace seaprop
