#include "engine/resistance/checks.h"

#include <cmath>
#include <sstream>

namespace seaprop::resistance_checks {

std::string format_value(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

Status require_positive(const std::string& context, const char* name, double v) {
  if (std::isfinite(v) && v > 0) return Status::ok();
  return Status::invalid_argument(context + ": " + name + " = " + format_value(v) + " must be finite and > 0");
}

Status require_non_negative(const std::string& context, const char* name, double v) {
  if (std::isfinite(v) && v >= 0) return Status::ok();
  return Status::invalid_argument(context + ": " + name + " = " + format_value(v) + " must be finite and >= 0");
}

Status require_in_range(const std::string& context, const char* name, double v, double lo, double hi) {
  if (std::isfinite(v) && v >= lo && v <= hi) return Status::ok();
  return Status::invalid_argument(context + ": " + name + " = " + format_value(v) + " must be within [" +
                                  format_value(lo) + ", " + format_value(hi) + "]");
}

}  // namespace seaprop::resistance_checks
