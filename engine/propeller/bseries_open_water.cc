#include "engine/propeller/bseries_open_water.h"

#include <array>
#include <cmath>
#include <sstream>

#include "engine/common/bracketed_root.h"
#include "engine/common/constants.h"
#include "engine/propeller/bseries_coefficients.h"

namespace seaprop {
namespace {

// Ranges of the series data (Oosterveld & van Oossanen 1975; the Reynolds
// correction was fitted for 2·10⁶ < Rn < 2·10⁹).
constexpr int kMinBlades = 2, kMaxBlades = 7;
constexpr double kMinAreaRatio = 0.30, kMaxAreaRatio = 1.05;
constexpr double kMinPitchRatio = 0.5, kMaxPitchRatio = 1.4;
constexpr double kReferenceReynolds = 2e6;
constexpr double kReynoldsBlendEnd = 3e6;  // bseries_open_water.h: bseries_reynolds_blend_weight
constexpr double kMaxReynolds = 2e9;
// Zero-thrust J lies below 2 for every series member (about 1.6 at P/D 1.4).
constexpr double kZeroThrustSearchMax = 2.0;
constexpr int kRootScanIntervals = 400;
constexpr double kRootTolerance = 1e-13;

Status out_of_validity(const char* name, double value, double lo, double hi) {
  std::ostringstream msg;
  msg << "B-series " << name << ": must be in [" << lo << ", " << hi << "], got " << value;
  return Status::invalid_argument(msg.str());
}

Status validate_blades_area_reynolds(int z, double area_ratio, std::optional<double> rn) {
  if (z < kMinBlades || z > kMaxBlades) {
    return out_of_validity("blade_count", z, kMinBlades, kMaxBlades);
  }
  if (!(area_ratio >= kMinAreaRatio && area_ratio <= kMaxAreaRatio)) {
    return out_of_validity("expanded_area_ratio", area_ratio, kMinAreaRatio, kMaxAreaRatio);
  }
  if (rn && !(*rn > 0 && *rn <= kMaxReynolds)) {
    std::ostringstream msg;
    msg << "B-series reynolds_number_075: must be in (0, " << kMaxReynolds << "], got " << *rn;
    return Status::invalid_argument(msg.str());
  }
  return Status::ok();
}

Status validate_pitch(double pitch_ratio) {
  if (!(pitch_ratio >= kMinPitchRatio && pitch_ratio <= kMaxPitchRatio)) {
    return out_of_validity("pitch_ratio", pitch_ratio, kMinPitchRatio, kMaxPitchRatio);
  }
  return Status::ok();
}

// Σ C·J^s·P^t·A^u·z^v with the small integer powers tabulated once.
double sum_terms(std::span<const BSeriesTerm> terms, double j, double p, double a, int z) {
  std::array<double, 7> jp{1}, pp{1}, ap{1}, zp{1};
  for (std::size_t k = 1; k < 7; ++k) {
    jp[k] = jp[k - 1] * j;
    pp[k] = pp[k - 1] * p;
    ap[k] = ap[k - 1] * a;
    zp[k] = zp[k - 1] * z;
  }
  double sum = 0;
  for (const BSeriesTerm& term : terms) {
    sum += term.c * jp[term.s] * pp[term.t] * ap[term.u] * zp[term.v];
  }
  return sum;
}

// KT, KQ with the Reynolds correction where it applies (Rn > 2·10⁶), faded
// in over the blend range (bseries_reynolds_blend_weight).
OpenWaterPoint corrected(const BSeriesParameters& b, double j) {
  OpenWaterPoint k = bseries_polynomial(b.blade_count, b.pitch_ratio, b.expanded_area_ratio, j);
  if (b.reynolds_number_075 && *b.reynolds_number_075 > kReferenceReynolds) {
    const double w = bseries_reynolds_blend_weight(*b.reynolds_number_075);
    const BSeriesReynoldsCorrection d = bseries_reynolds_correction(
        b.blade_count, b.pitch_ratio, b.expanded_area_ratio, j, *b.reynolds_number_075);
    k.kt += w * d.delta_kt;
    k.kq += w * d.delta_kq;
  }
  return k;
}

}  // namespace

OpenWaterPoint bseries_polynomial(int blade_count, double pitch_ratio, double expanded_area_ratio,
                                  double advance_ratio) {
  return {
      sum_terms(bseries_kt_terms(), advance_ratio, pitch_ratio, expanded_area_ratio, blade_count),
      sum_terms(bseries_kq_terms(), advance_ratio, pitch_ratio, expanded_area_ratio, blade_count)};
}

double bseries_reynolds_blend_weight(double reynolds_number) {
  if (!(reynolds_number > kReferenceReynolds)) return 0.0;
  if (reynolds_number >= kReynoldsBlendEnd) return 1.0;
  return std::log10(reynolds_number / kReferenceReynolds) / std::log10(kReynoldsBlendEnd / kReferenceReynolds);
}

BSeriesReynoldsCorrection bseries_reynolds_correction(int blade_count, double pitch_ratio,
                                                      double expanded_area_ratio,
                                                      double advance_ratio,
                                                      double reynolds_number) {
  // Oosterveld & van Oossanen 1975, Reynolds-number correction polynomials.
  const double l = std::log10(reynolds_number) - 0.301;
  const double z = blade_count, a = expanded_area_ratio, p = pitch_ratio, j = advance_ratio;
  const double l2 = l * l, j2 = j * j, p2 = p * p, p3 = p2 * p, p6 = p3 * p3, a2 = a * a;
  BSeriesReynoldsCorrection d;
  d.delta_kt = 0.000353485 - 0.00333758 * a * j2 - 0.00478125 * a * p * j +
               0.000257792 * l2 * a * j2 + 0.0000643192 * l * p6 * j2 -
               0.0000110636 * l2 * p6 * j2 - 0.0000276305 * l2 * z * a * j2 +
               0.0000954 * l * z * a * p * j + 0.0000032049 * l * z * z * a * p3 * j;
  d.delta_kq = -0.000591412 + 0.00696898 * p - 0.0000666654 * z * p6 + 0.0160818 * a2 -
               0.000938091 * l * p - 0.00059593 * l * p2 + 0.0000782099 * l2 * p2 +
               0.0000052199 * l * z * a * j2 - 0.00000088528 * l2 * z * a * p * j +
               0.0000230171 * l * z * p6 - 0.00000184341 * l2 * z * p6 - 0.00400252 * l * a2 +
               0.000220915 * l2 * a2;
  return d;
}

Result<std::unique_ptr<BSeriesOpenWater>> BSeriesOpenWater::create(const BSeriesParameters& p) {
  if (Status s = validate_blades_area_reynolds(p.blade_count, p.expanded_area_ratio,
                                               p.reynolds_number_075);
      !s.is_ok()) {
    return s;
  }
  RETURN_IF_ERROR(validate_pitch(p.pitch_ratio));
  std::unique_ptr<BSeriesOpenWater> curve(new BSeriesOpenWater(p));
  auto kt = [&p](double j) { return corrected(p, j).kt; };
  const std::optional<RootBracket> bracket =
      find_sign_change(kt, 0.0, kZeroThrustSearchMax, kRootScanIntervals);
  if (!(kt(0.0) > 0) || !bracket) {
    return Status::internal("B-series: no zero-thrust advance ratio in (0, 2] for " +
                            curve->source());
  }
  curve->zero_thrust_advance_ratio_ = brent_root(kt, *bracket, kRootTolerance);
  curve->read_thrust_identity_grid();
  return curve;
}

Result<OpenWaterPoint> BSeriesOpenWater::at(double advance_ratio) const {
  const double j = advance_ratio;
  if (!(j >= 0 && j <= zero_thrust_advance_ratio_)) {
    std::ostringstream msg;
    msg << source() << ": advance ratio J = " << j << " is outside the valid range [0, "
        << zero_thrust_advance_ratio_ << "] (0 to zero thrust)";
    return Status::out_of_range(msg.str());
  }
  return corrected(parameters_, j);
}

std::string BSeriesOpenWater::source() const {
  const BSeriesParameters& p = parameters_;
  std::ostringstream s;
  s << "Wageningen B" << p.blade_count << "-" << std::lround(100 * p.expanded_area_ratio)
    << ", P/D " << p.pitch_ratio << ", ";
  if (p.reynolds_number_075 && *p.reynolds_number_075 > kReferenceReynolds) {
    const double w = bseries_reynolds_blend_weight(*p.reynolds_number_075);
    s << "Rn(0.75R) " << *p.reynolds_number_075 << " (corrected";
    if (w < 1.0) {
      s << " with weight " << w << ": the published correction does not vanish at Rn 2e6, so it is faded in "
        << "linearly in log10 Rn over 2e6..3e6";
    }
    s << ")";
  } else {
    s << "Rn(0.75R) 2e6 (uncorrected)";
  }
  return s.str();
}

Result<double> reynolds_number_075(double diameter_m, int blade_count, double expanded_area_ratio,
                                   double rate_rps, double advance_speed_mps,
                                   double kinematic_viscosity_m2ps,
                                   std::optional<double> chord_075_m) {
  auto positive = [](const char* name, double v) {
    std::ostringstream msg;
    msg << "reynolds_number_075 " << name << ": must be > 0, got " << v;
    return Status::invalid_argument(msg.str());
  };
  if (!(diameter_m > 0)) return positive("diameter_m", diameter_m);
  if (!(kinematic_viscosity_m2ps > 0)) {
    return positive("kinematic_viscosity_m2ps", kinematic_viscosity_m2ps);
  }
  double chord_m = 0;
  if (chord_075_m) {
    if (!(*chord_075_m > 0)) return positive("chord_075_m", *chord_075_m);
    chord_m = *chord_075_m;
  } else {
    if (blade_count < 1) return positive("blade_count", blade_count);
    if (!(expanded_area_ratio > 0)) return positive("expanded_area_ratio", expanded_area_ratio);
    // B-series blade outline: c·z/(D·AE/A0) = 2.073 at r/R = 0.75
    // (Oosterveld & van Oossanen 1975; as used by Bernitsas, Ray & Kinley 1981).
    chord_m = 2.073 * expanded_area_ratio * diameter_m / blade_count;
  }
  const double tangential_mps = 0.75 * kPi * rate_rps * diameter_m;
  const double relative_mps = std::hypot(advance_speed_mps, tangential_mps);
  if (!(relative_mps > 0) || !std::isfinite(relative_mps)) {
    return positive("relative speed sqrt(VA² + (0.75 π n D)²) [m/s]", relative_mps);
  }
  return chord_m * relative_mps / kinematic_viscosity_m2ps;
}

Result<double> bseries_pitch_ratio_for_kt(int blade_count, double expanded_area_ratio,
                                          double advance_ratio, double kt,
                                          std::optional<double> reynolds_number_075) {
  if (Status s =
          validate_blades_area_reynolds(blade_count, expanded_area_ratio, reynolds_number_075);
      !s.is_ok()) {
    return s;
  }
  if (!(advance_ratio >= 0 && std::isfinite(advance_ratio)) || !(kt > 0 && std::isfinite(kt))) {
    std::ostringstream msg;
    msg << "B-series pitch search: need advance_ratio >= 0 and kt > 0 (a thrusting point), got J = "
        << advance_ratio << ", KT = " << kt;
    return Status::invalid_argument(msg.str());
  }
  auto kt_at = [&](double pitch_ratio) {
    const BSeriesParameters trial{blade_count, pitch_ratio, expanded_area_ratio,
                                  reynolds_number_075};
    return corrected(trial, advance_ratio).kt;
  };
  auto residual = [&](double pitch_ratio) { return kt_at(pitch_ratio) - kt; };
  const std::optional<RootBracket> bracket =
      find_sign_change(residual, kMinPitchRatio, kMaxPitchRatio, kRootScanIntervals);
  if (!bracket) {
    std::ostringstream msg;
    msg << "B-series pitch search: KT = " << kt << " at J = " << advance_ratio
        << " is not reached for P/D in [" << kMinPitchRatio << ", " << kMaxPitchRatio
        << "] (KT there spans " << kt_at(kMinPitchRatio) << " to " << kt_at(kMaxPitchRatio) << ")";
    return Status::out_of_range(msg.str());
  }
  return brent_root(residual, *bracket, kRootTolerance);
}

}  // namespace seaprop
