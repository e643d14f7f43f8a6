// Internal: the pieces of build_case_model(), one per part of the case.
#pragma once

#include "engine/resistance/holtrop_mennen.h"
#include "engine/simulation/case_model.h"

namespace seaprop::case_model_internal {

HoltropParticulars holtrop_particulars(const v1::CaseSpec& spec, const CaseModel& model);
Status build_mass(const v1::CaseSpec& spec, CaseModel& model);
Status build_resistance(const v1::CaseSpec& spec, CaseModel& model);
Status build_interaction(const v1::CaseSpec& spec, CaseModel& model);  // needs speed_mps
void build_air(const v1::CaseSpec& spec, CaseModel& model);
// propeller.wake.hull_boundary_layer with the ship under way (at rest there
// is no boundary layer): the case model then loads the hull surface.
bool hull_wake_applies(const v1::CaseSpec& spec, const CaseModel& model);
Status build_propeller(const v1::CaseSpec& spec, const SimulationOptions& options,
                       CaseModel& model);                              // needs speed and wake
Status build_environment(const v1::CaseSpec& spec, CaseModel& model);  // needs speed
Status build_numerics(const v1::CaseSpec& spec, CaseModel& model);     // needs environment
Status build_motions(const v1::CaseSpec& spec, const SimulationOptions& options,
                     CaseModel& model);                                // needs environment

}  // namespace seaprop::case_model_internal
