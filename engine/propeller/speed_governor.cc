#include "engine/propeller/speed_governor.h"

#include <cmath>
#include <functional>
#include <string>

#include "engine/common/constants.h"

namespace seaprop {
namespace {

// Root of a function that decreases in J over [lo, hi]; bisection to machine
// precision (deterministic, and cheap next to the rest of a step).
Result<double> solve_decreasing(const std::function<Result<double>(double)>& f, double lo, double hi,
                                const char* what) {
  ASSIGN_OR_RETURN(auto f_hi, f(hi));
  if (f_hi > 0)
    return Status::out_of_range(std::string(what) + ": the set value needs an advance ratio above the open-water curve's " +
                                std::to_string(hi));
  for (int i = 0; i < 200 && hi - lo > 1e-15 * std::max(1.0, hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    ASSIGN_OR_RETURN(auto f_mid, f(mid));
    (f_mid > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

Result<OperatingPoint> SpeedGovernor::operating_point(double va_mps, const OpenWaterCurve& curve, double rho,
                                                      double diameter_m) const {
  if (mode_ == Mode::kFixedRps) return OperatingPoint{va_mps / (set_value_ * diameter_m), set_value_};
  if (!(va_mps > 0))
    return Status::out_of_range("propeller inflow: advance velocity must be > 0 for torque, power or thrust control, got " +
                                std::to_string(va_mps) + " m/s");
  const double d = diameter_m;
  const double lo = std::max(curve.min_advance_ratio(), 1e-6);
  const double hi = curve.max_advance_ratio();
  std::function<Result<double>(double)> residual;
  switch (mode_) {
    case Mode::kThrustTarget:
      residual = [&](double j) -> Result<double> {
        ASSIGN_OR_RETURN(auto p, curve.at(j));
        return p.kt / (j * j) - set_value_ / (rho * d * d * va_mps * va_mps);
      };
      break;
    case Mode::kConstantTorque:
      residual = [&](double j) -> Result<double> {
        ASSIGN_OR_RETURN(auto p, curve.at(j));
        return p.kq / (j * j) - set_value_ / (rho * d * d * d * va_mps * va_mps);
      };
      break;
    case Mode::kConstantPower:
      residual = [&](double j) -> Result<double> {
        ASSIGN_OR_RETURN(auto p, curve.at(j));
        return p.kq / (j * j * j) - set_value_ / (kTwoPi * rho * d * d * va_mps * va_mps * va_mps);
      };
      break;
    case Mode::kFixedRps:
      break;
  }
  ASSIGN_OR_RETURN(auto j, solve_decreasing(residual, lo, hi, "propeller speed governor"));
  return OperatingPoint{j, va_mps / (j * d)};
}

}  // namespace seaprop
