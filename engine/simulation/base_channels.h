// The channels every built-in run records, in column order: the enum is the
// column index, so a row is filled by name (row[base_channel::kThrust] = ...)
// and the table below cannot drift from it (checked at compile time). The propeller model's
// own channels follow them (PropellerModel::extra_channels).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "engine/common/sample_sink.h"

namespace seaprop::base_channel {

enum Index : std::size_t {
  kThrust,
  kTorque,
  kRps,
  kAdvanceRatio,
  kThrustCoefficient,
  kTorqueCoefficient,
  kAdvanceVelocity,
  kDiskInflow,
  kPower,
  kSpeed,
  kSurge,
  kResistanceTowed,
  kResistanceAir,
  kResistanceWithPropeller,
  kResistanceTotal,
  kWaveAtCg,
  kWaveAtFp,
  kWaveProbe,
  kHeave,
  kPitch,
  kHeaveRate,
  kPitchRate,
  kResistanceAdded,
  kCount,
};

struct Spec {
  Index channel;
  const char* name;
  const char* unit;         // "-" for dimensionless
  const char* description;  // meaning and sign convention
};

inline constexpr std::array<Spec, kCount> kSpecs = {{
    {kThrust, "thrust", "N", "propeller thrust, + forward"},
    {kTorque, "torque", "Nm", "propeller shaft torque, + absorbing"},
    {kRps, "n", "rps", "propeller revolution rate"},
    {kAdvanceRatio, "J", "-", "advance ratio VA/(nD), thesis Eq. 40"},
    {kThrustCoefficient, "KT", "-", "thrust coefficient, thesis Eq. 38"},
    {kTorqueCoefficient, "KQ", "-", "torque coefficient, thesis Eq. 39"},
    {kAdvanceVelocity, "VA", "mps", "advance velocity after the model's correction (AD: thesis Eq. 44)"},
    {kDiskInflow, "VAD", "mps", "sampled inflow, volume-weighted mean over the disk (AD: V_AD of Eq. 44)"},
    {kPower, "power", "W", "delivered power PD = 2 pi n Q, thesis Eq. 55"},
    {kSpeed, "speed", "mps", "ship speed through the water, + forward"},
    {kSurge, "surge", "m", "surge displacement from the frame advancing at the case speed, + forward"},
    {kResistanceTowed, "resistance_towed", "N", "calm-water towed resistance R(V)"},
    {kResistanceAir, "resistance_air", "N", "superstructure air resistance"},
    {kResistanceWithPropeller, "resistance_with_propeller", "N",
     "hull resistance with running propeller R_towed + t T (R_T,AP of Eq. 48)"},
    {kResistanceTotal, "resistance_total", "N",
     "total resistance in the surge balance: R_towed + t T + R_air + R_aw"},
    {kWaveAtCg, "wave_cg", "m", "wave elevation at the longitudinal centre of gravity, + up"},
    {kWaveAtFp, "wave_fp", "m", "wave elevation at the forward perpendicular, + up"},
    {kWaveProbe, "wave_probe", "m",
     "wave elevation at an earth-fixed probe (at the CG at t = 0), + up: absolute frequencies"},
    {kHeave, "heave", "m", "heave of the centre of gravity, + up (zero when held)"},
    {kPitch, "pitch", "rad", "pitch about the centre of gravity, rotation about +y: + bow down (zero when held)"},
    {kHeaveRate, "heave_rate", "mps", "heave velocity, + up"},
    {kPitchRate, "pitch_rate", "radps", "pitch rate, + bow going down"},
    {kResistanceAdded, "resistance_added", "N",
     "mean added resistance in waves R_aw = r^2 sum a^2 Raw/za^2 (r: wave ramp)"},
}};

constexpr bool specs_in_enum_order() {
  for (std::size_t i = 0; i < kSpecs.size(); ++i)
    if (kSpecs[i].channel != i) return false;
  return true;
}
static_assert(specs_in_enum_order(), "base_channel::kSpecs must list the channels in Index order");

inline std::vector<ChannelInfo> channel_infos() {
  std::vector<ChannelInfo> channels;
  channels.reserve(kSpecs.size());
  for (const auto& c : kSpecs) channels.push_back({c.name, c.unit, c.description});
  return channels;
}

}  // namespace seaprop::base_channel
