// Text pieces of OpenFOAM dictionaries shared by the domains' case writers.
#pragma once

#include <string>
#include <vector>

#include "engine/openfoam/number_text.h"
#include "engine/openfoam/openfoam_case_plan.h"

namespace seaprop::foam_text {

inline std::string header(const char* cls, const char* object) {
  return std::string("// Written by seaprop (openfoam backend, docs/openfoam_backend.md) for OpenFOAM v1912.\n") +
         "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       " + cls +
         ";\n    object      " + object + ";\n}\n\n";
}

// blockMesh's multi-grading of one edge: (fraction cells expansion) per segment.
inline std::string grading(const std::vector<GradedSegment>& segments, double total_m) {
  std::string text = "(";
  for (const auto& s : segments)
    text += " (" + number_text(s.length_m / total_m) + " " + std::to_string(s.cells) + " " + number_text(s.expansion) + ")";
  return text + " )";
}

inline double total_length(const std::vector<GradedSegment>& segments) {
  double total = 0;
  for (const auto& s : segments) total += s.length_m;
  return total;
}

inline int total_cells(const std::vector<GradedSegment>& segments) {
  int total = 0;
  for (const auto& s : segments) total += s.cells;
  return total;
}

inline std::string vertex(double x, double y, double z) {
  return "(" + number_text(x) + " " + number_text(y) + " " + number_text(z) + ")";
}

}  // namespace seaprop::foam_text
