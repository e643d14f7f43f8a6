#include "engine/waves/regular_wave.h"

#include <cmath>
#include <cstdio>

#include "engine/common/constants.h"
#include "engine/waves/dispersion.h"

namespace seaprop {
namespace {

bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }

std::string format_value(const char* name, double v, const char* rule) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "regular wave: %s = %.6g; %s", name, v, rule);
  return buf;
}

// Checks H, the given period or wavelength (named `given_name`), g and h.
Status check_inputs(double height_m, const char* given_name, double given_value, double gravity_mps2,
                    std::optional<double> depth_m) {
  if (!positive_finite(height_m))
    return Status::invalid_argument(format_value("height_m", height_m, "must be positive and finite"));
  if (!positive_finite(given_value))
    return Status::invalid_argument(format_value(given_name, given_value, "must be positive and finite"));
  if (!positive_finite(gravity_mps2))
    return Status::invalid_argument(format_value("gravity_mps2", gravity_mps2, "must be positive and finite"));
  if (depth_m && !positive_finite(*depth_m))
    return Status::invalid_argument(format_value("depth_m", *depth_m, "must be positive and finite (omit for deep water)"));
  return Status::ok();
}

}  // namespace

Result<RegularWave> RegularWave::from_height_and_period(double height_m, double period_s,
                                                        double gravity_mps2,
                                                        std::optional<double> depth_m) {
  RETURN_IF_ERROR(check_inputs(height_m, "period_s", period_s, gravity_mps2, depth_m));
  const double wavelength = wavelength_for_period_m(period_s, gravity_mps2, depth_m);
  return validated(RegularWave(height_m, period_s, wavelength, depth_m, GivenQuantity::kPeriod));
}

Result<RegularWave> RegularWave::from_height_and_wavelength(double height_m, double wavelength_m,
                                                            double gravity_mps2,
                                                            std::optional<double> depth_m) {
  if (Status s = check_inputs(height_m, "wavelength_m", wavelength_m, gravity_mps2, depth_m); !s.is_ok())
    return s;
  const double period = period_for_wavelength_s(wavelength_m, gravity_mps2, depth_m);
  return validated(RegularWave(height_m, period, wavelength_m, depth_m, GivenQuantity::kWavelength));
}

Result<RegularWave> RegularWave::validated(RegularWave wave) {
  if (wave.steepness() >= kMaxSteepness) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "regular wave: steepness H/λ = %.6g (H = %.6g m, λ = %.6g m) must be below 1/7 "
                  "(breaking limit)",
                  wave.steepness(), wave.height_m_, wave.wavelength_m_);
    return Status::invalid_argument(buf);
  }
  return wave;
}

double RegularWave::omega_radps() const { return kTwoPi / period_s_; }
double RegularWave::wavenumber_radpm() const { return kTwoPi / wavelength_m_; }

WaveComponent RegularWave::component() const {
  return WaveComponent{amplitude_m(), omega_radps(), wavenumber_radpm(), 0.0};
}

std::string RegularWave::description() const {
  const bool lambda_given = given_ == GivenQuantity::kWavelength;
  char depth[64] = "deep water";
  if (depth_m_) std::snprintf(depth, sizeof depth, "depth %.4g m", *depth_m_);
  char buf[240];
  std::snprintf(buf, sizeof buf, "regular wave H = %.4g m, λ = %.4g m (%s), T = %.4g s (%s), %s",
                height_m_, wavelength_m_, lambda_given ? "given" : "derived", period_s_,
                lambda_given ? "derived" : "given", depth);
  return buf;
}

}  // namespace seaprop
