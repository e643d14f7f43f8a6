// The OpenFOAM v1912 case of a PROPELLER_BELOW_WAVES plan
// (engine/openfoam/below_waves_plan.h): interFoam, laminar, the disk as the
// plugin's fvOption below the still water, the stream and the wave from the
// plugin's waveCurrentInlet conditions, outletPhaseMeanVelocity and
// variableHeightFlowRate at the outlet behind an acousticDampingSource
// sponge that relaxes U to the stream, wave gauges beside the disk, and an
// Allrun (blockMesh, setFields, decomposePar, interFoam). Pure.
#pragma once

#include <vector>

#include "engine/openfoam/openfoam_dictionaries.h"

namespace seaprop {

std::vector<CaseFile> below_waves_case_files(const OpenFoamCasePlan& plan);

}  // namespace seaprop
