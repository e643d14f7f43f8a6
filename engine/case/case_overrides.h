// Overrides: "field.path=value" assignments applied to a CaseSpec, for the
// CLI's `--set` and for study sweeps (one override per generated run).
//
// The path uses the same field names as case files (proto names or their
// lowerCamelCase JSON names) joined by '.'; intermediate messages are created
// as needed. The value is spelt as in a case file (see field_value.h: numbers,
// integers without silent truncation, true/false, enum names or aliases such
// as model.kind=blade):
//
//   operation.froude_number=0.139           a scalar (selecting a oneof member
//                                           clears the other members)
//   propeller.open_water.table.kt=0.5,0.4   a repeated field: the whole list,
//                                           comma-separated ("" empties it)
//   environment.calm={}                     a message: selects it, no fields
//   hull.lwl_m=                             empty: clears the field (default)
//
// Overrides check the shape only; run validate_case() on the result.
#pragma once

#include <string_view>

#include "engine/common/status.h"
#include "seaprop/v1/case.pb.h"

namespace seaprop {

// Applies `assignment` to `*spec`. On error returns kInvalidArgument with a
// message naming the path ("environment.regular.wavelenght_over_lpp: unknown
// field; did you mean wavelength_over_lpp?") and leaves `*spec` unchanged.
Status apply_override(v1::CaseSpec* spec, std::string_view assignment);

}  // namespace seaprop
