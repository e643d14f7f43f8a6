// Water and air properties used throughout the engine (SI).
#pragma once

#include <optional>

#include "engine/common/constants.h"

namespace seaprop {

struct FluidProperties {
  double water_density_kgpm3 = 1026.0;
  double kinematic_viscosity_m2ps = 1.1892e-6;
  double gravity_mps2 = kStandardGravity_mps2;
  double air_density_kgpm3 = 1.225;
  std::optional<double> water_depth_m;  // empty = deep water
};

}  // namespace seaprop
