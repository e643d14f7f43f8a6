// Physical and numerical constants shared by the engine.
#pragma once

namespace seaprop {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;
inline constexpr double kEulerGamma = 0.57721566490153286061;  // Euler–Mascheroni γ
inline constexpr double kStandardGravity_mps2 = 9.80665;
inline constexpr double kKnot_mps = 1852.0 / 3600.0;

}  // namespace seaprop
