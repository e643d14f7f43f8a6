// validate_case(): the one validation of a case, used by the CLI (before
// sending), the server (on create) and the worker (before running).
//
// It checks every rule written in the comments of proto/seaprop/v1/case.proto:
// required fields and oneofs, physical ranges, finiteness of every number
// (repeated ones included), known enum values, table shapes (sorted
// abscissae, equal lengths, minimum and maximum sizes) and the consistency of
// related fields (steepness below the breaking limit, phase times inside the
// run, the propeller inside the hull's aft body, the B-series' range of
// validity, a bounded number of time steps). It never stops at the first
// violation: an empty result means the case is valid.
//
//   for (const FieldError& e : validate_case(spec)) std::cerr << e.to_string() << "\n";
//   // propeller.diameter_m: must be > 0, got -0.14
#pragma once

#include <vector>

#include "engine/case/field_path.h"
#include "seaprop/v1/case.pb.h"

namespace seaprop {

// Size limits that keep a case's cost bounded (also in case.proto).
inline constexpr int kMaxTablePoints = 10'000;
inline constexpr int kMaxWaveComponents = 5'000;
inline constexpr double kMaxDurationS = 1e5;
inline constexpr double kMaxTimeSteps = 5e7;

// Every violation in `spec`, grouped by section; empty when the case is valid.
std::vector<FieldError> validate_case(const v1::CaseSpec& spec);

}  // namespace seaprop
