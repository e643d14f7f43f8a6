// Ittc57Resistance: the form-factor method with constant coefficients,
//   CT = (1+k)·CF(Re) + CW (+ CA),   R = ½ ρ V² S CT,
// CF from the ITTC-57 line at Re = V L/ν (ittc.h). A quick model when only k,
// a wave-resistance coefficient and the wetted surface are known; CW held
// constant is a fair approximation only over a narrow Froude range.
//
// Usage:
//   Ittc57ResistanceSpec spec{.length_m = 5.976, .wetted_surface_m2 = 6.243,
//                             .form_factor_k = 0.094, .wave_coefficient_cw = 1.9e-4};
//   Result<Ittc57Resistance> model = Ittc57Resistance::create(spec, fluid);
#pragma once

#include <string>
#include <utility>

#include "engine/common/fluid.h"
#include "engine/resistance/resistance_model.h"

namespace seaprop {

struct Ittc57ResistanceSpec {
  double length_m = 0.0;  // Re length (LWL or Lpp)
  double wetted_surface_m2 = 0.0;
  double form_factor_k = 0.0;        // k >= 0
  double wave_coefficient_cw = 0.0;  // CW >= 0, on S
  double correlation_ca = 0.0;       // CA (any sign, |CA| < 0.01), 0 at model scale
  std::string source;                // where k and CW come from
};

class Ittc57Resistance final : public ResistanceModel {
 public:
  // Validates the spec and the fluid (density, viscosity > 0), naming the field.
  static Result<Ittc57Resistance> create(Ittc57ResistanceSpec spec, const FluidProperties& fluid);

  Result<double> towed_resistance_n(double speed_mps) const override;
  std::string source() const override;

  // CT at the speed (no validation beyond the friction line's).
  Result<double> total_coefficient(double speed_mps) const;

 private:
  Ittc57Resistance(Ittc57ResistanceSpec spec, const FluidProperties& fluid) : spec_(std::move(spec)), fluid_(fluid) {}
  Ittc57ResistanceSpec spec_;
  FluidProperties fluid_;
};

}  // namespace seaprop
