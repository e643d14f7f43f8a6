// Input checks shared by the resistance models: each returns OK or an
// invalid-argument Status whose message names the parameter, its value and
// the rule ("holtrop: B_m = -3 must be finite and > 0").
#pragma once

#include <string>

#include "engine/common/status.h"

namespace seaprop::resistance_checks {

// Shortest round-trippable-ish text for a double (%g with 6 digits).
std::string format_value(double v);

Status require_positive(const std::string& context, const char* name, double v);
Status require_non_negative(const std::string& context, const char* name, double v);
// lo <= v <= hi, finite.
Status require_in_range(const std::string& context, const char* name, double v, double lo, double hi);

}  // namespace seaprop::resistance_checks

// Returns the Status from the enclosing function when it is not OK.
#ifndef SEAPROP_RETURN_IF_ERROR
#define SEAPROP_RETURN_IF_ERROR(expr)                     \
  do {                                                    \
    ::seaprop::Status seaprop_status_ = (expr);           \
    if (!seaprop_status_.is_ok()) return seaprop_status_; \
  } while (false)
#endif
