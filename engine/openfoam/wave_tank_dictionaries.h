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

// What the VOF domains share (WAVE_TANK, PROPELLER_BELOW_WAVES): the wave
// tank study's schemes and solver settings, the two phases' properties, and
// a field file whose boundaryField ends with the empty/symmetry `sides`.
std::string vof_fv_schemes();
std::string vof_fv_solution();
std::string vof_transport_properties(const OpenFoamCasePlan& plan);
std::string vof_field_file(const char* cls, const char* name, const char* dimensions, const std::string& internal,
                           const std::string& boundary, const char* sides_type = "empty");

}  // namespace seaprop
