// Input checks shared by the analysis functions on sampled series: each
// returns kInvalidArgument with a message that starts with `what` (the
// function's name in words) and names the parameter, its value and the rule.
#pragma once

#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/common/status.h"

namespace seaprop {

inline Status check_sample_interval(const char* what, double dt_s) {
  if (std::isfinite(dt_s) && dt_s > 0.0) return Status::ok();
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s: dt_s = %.6g; must be positive and finite", what, dt_s);
  return Status::invalid_argument(buf);
}

inline Status check_min_samples(const char* what, std::size_t samples, std::size_t minimum) {
  if (samples >= minimum) return Status::ok();
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s: %zu samples; need at least %zu", what, samples, minimum);
  return Status::invalid_argument(buf);
}

inline Status check_finite_samples(const char* what, const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::isfinite(values[i])) continue;
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: sample %zu = %.6g; must be finite", what, i, values[i]);
    return Status::invalid_argument(buf);
  }
  return Status::ok();
}

}  // namespace seaprop
