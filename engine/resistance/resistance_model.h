// Calm-water towed resistance R(V) of the bare hull (with appendages as the
// source includes them). Implementations: ResistanceTable (measured, PCHIP,
// ITTC-78 scaling), Ittc57Resistance, HoltropMennen.
#pragma once

#include <string>

#include "engine/common/status.h"

namespace seaprop {

class ResistanceModel {
 public:
  virtual ~ResistanceModel() = default;
  // Towed resistance at speed V > 0, N. Errors (e.g. above a table's range)
  // name the speed and the valid range.
  virtual Result<double> towed_resistance_n(double speed_mps) const = 0;
  // One line saying where the numbers come from, for the run summary.
  virtual std::string source() const = 0;
};

}  // namespace seaprop
