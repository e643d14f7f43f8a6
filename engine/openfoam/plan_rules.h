// Rules shared by the openfoam backend's domain planners
// (openfoam_case_plan.cc, wave_tank_plan.cc): refusals by field path, mesh
// refinement by preset, readable time steps.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/openfoam/openfoam_case_plan.h"

namespace seaprop::openfoam_plan {

// Every field the backend cannot honour, one line each.
struct Refusals {
  std::vector<std::string> lines;
  void add(const std::string& field, const std::string& reason) {
    lines.push_back(field + ": not supported by the openfoam backend (" + reason + ")");
  }
};

// A coarse block's cell count on `preset`: × kMeshRefinementRatio per level.
inline int refined(int cells, MeshPreset preset) {
  const double factor = std::pow(kMeshRefinementRatio, static_cast<int>(preset));
  return std::max(1, static_cast<int>(std::lround(cells * factor)));
}

// Rounded down to two significant digits: the written times stay readable.
inline double round_down_2_digits(double value) {
  const double scale = std::pow(10.0, std::floor(std::log10(value)) - 1.0);
  return std::floor(value / scale) * scale;
}

}  // namespace seaprop::openfoam_plan

namespace seaprop {

// The disk's part of a plan, shared by the domains with a propeller: fluid,
// the stream V(1 − w), the disk's geometry, rpm, Eq. 44 and sampling
// settings, and the open-water table (openfoam_case_plan.cc).
Status plan_disk(const CaseModel& model, const OpenFoamRunOptions& options, OpenFoamCasePlan& plan);

}  // namespace seaprop
