// An input the case left out and the engine estimated, with the rule it used;
// the run summary lists them all (docs/engine.md §7).
#pragma once

#include <string>

namespace seaprop {

struct EstimatedInput {
  std::string field;  // CaseSpec path of the input
  double value = 0;
  std::string rule;   // how it was obtained
};

}  // namespace seaprop
