// The Holtrop particulars after validation, with the derived quantities both
// the resistance (holtrop_mennen.cc) and the propulsion factors
// (holtrop_propulsion.cc) use. Internal to engine/resistance.
#pragma once

#include "engine/resistance/holtrop_mennen.h"

namespace seaprop::holtrop_internal {

struct HoltropHull {
  double L, B, T, TA, TF, volume, lcb;
  double CP, CB, CM, CWP;
  double ABT, hB, AT, SAPP, k2_eq, Cstern;
  double S;   // given or estimated
  double LR;  // length of run
};

// Validates (validate_holtrop_particulars) and resolves CP/CB, T, S and LR.
Result<HoltropHull> resolve_hull(const HoltropParticulars& p, const HoltropOptions& options);

}  // namespace seaprop::holtrop_internal
