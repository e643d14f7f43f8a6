// The verification study of the validation report (thesis Table 2, Eqs.
// 51-56): GCI of the engine's own discretisation from three runs of one
// parameter, and the GCI helper on the thesis's Table 2 numbers.
#pragma once

#include "engine/report/report_internal.h"

namespace seaprop::report::internal {

// Three runs of one case differing only in a discretisation parameter,
// finest first, at a constant refinement ratio.
struct RefinementRuns {
  std::string parameter;           // e.g. "numerics.angle_increment_deg"
  std::string model;               // "AD" or "blade-resolved"
  double values[3] = {0, 0, 0};    // the parameter: fine, medium, coarse
  const CaseRunResult* runs[3] = {nullptr, nullptr, nullptr};
};

void add_verification_section(const std::vector<RefinementRuns>& studies, ValidationReport& report);

}  // namespace seaprop::report::internal
