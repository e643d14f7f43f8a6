#include "cli/value_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace seaprop::cli {

double channel_scale(double min, double max) {
  if (!std::isfinite(min) || !std::isfinite(max)) return 0;
  return std::max(std::abs(min), std::abs(max));
}

bool is_numerical_noise(double v, double scale) {
  return scale > 0 && std::isfinite(v) && std::abs(v) < kNoiseFraction * scale;
}

std::string format_value(double v, double scale) {
  if (std::isnan(v)) return "-";
  if (is_numerical_noise(v, scale)) return "0";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

}  // namespace seaprop::cli
