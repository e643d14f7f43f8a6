// The parts of validate_case() (engine/case/case_validation.h) that live in
// more than one file: what later sections of a case need from earlier ones,
// and the motions section's checks (case_validation_motions.cc).
#pragma once

#include "engine/case/rule_checker.h"
#include "seaprop/v1/case.pb.h"

namespace seaprop::case_validation {

constexpr double kDefaultGravityMps2 = 9.80665;  // fluid.gravity_mps2 default (case.proto)
constexpr int kMaxOffsetsStations = 400;          // OffsetsHull.station_x_m (case.proto)
constexpr int kMaxOffsetsWaterlines = 100;        // OffsetsHull.waterline_z_m

// What later sections need from earlier ones; 0 when unknown or invalid.
struct CaseContext {
  double lpp_m = 0.0;
  double max_draught_m = 0.0;
  double hub_ratio = 0.0;
  double duration_s = 0.0;
  double gravity_mps2 = kDefaultGravityMps2;
  double rps = 0.0;  // fixed propeller speed when given
};

// Motions (case.proto "Motions"): geometry source (STL or offsets table),
// station count, and the method combinations the strip theory and added
// resistance support.
void check_motions(RuleChecker& c, const v1::CaseSpec& spec, const CaseContext& ctx);

}  // namespace seaprop::case_validation
