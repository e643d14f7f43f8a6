// The thesis's observed trends in the DTC wave cases (docs/validation/cases.md B2-B4),
// decided from the engine's runs by the criterion stated with each.
#include <cmath>

#include "engine/common/constants.h"
#include "engine/report/dtc_sections.h"

namespace seaprop::report::internal {
namespace {

constexpr double kExperimentRise = 0.35 - 0.27;  // mean KT, λ/Lpp 0.19 -> 0.45
constexpr double kPeakThreshold = 1e-3;       // amplitude / mean that a spectrum shows as a peak
constexpr double kBladeRateThreshold = 1e-2;  // issue 14's bar for the blade-rate thrust of the blade model
constexpr double kAbsentThreshold = 1e-4;

std::string triple(const DtcRuns& runs, Surge s, ModelKind m, const RunValue& v) {
  std::string out;
  for (int c = 0; c < kWaveCases; ++c) out += (c ? ", " : "") + format_number(v(runs.waves[c][s].get(m)), 4);
  return out;
}

TrendStatement rising_mean_kt(const DtcRuns& runs, ModelKind m) {
  const RunValue kt = stat_of("KT", "mean");
  double v[kWaveCases];
  for (int c = 0; c < kWaveCases; ++c) v[c] = kt(runs.waves[c][kSurgeFree].get(m));
  const bool monotonic = v[0] < v[1] && v[1] < v[2];
  const double rise = v[2] - v[0];
  TrendStatement t;
  t.trend = std::string("experiment's mean KT rises with λ/Lpp (≈0.27 at 0.19 to ≈0.35 at 0.45): ") + model_label(m);
  t.criterion = "with free surge (the experiment's condition), mean KT increases from case 1 to 2 to 3 and rises by at "
                "least half the experiment's rise (" + format_number(0.5 * kExperimentRise, 2) + ")";
  t.reproduced = monotonic && rise >= 0.5 * kExperimentRise;
  t.evidence = "mean KT, cases 1-3, surge free: " + triple(runs, kSurgeFree, m, kt) + " (rise " + format_number(rise, 3) +
               (monotonic ? ", monotonic" : ", not monotonic") + "); surge fixed: " + triple(runs, kSurgeFixed, m, kt);
  return t;
}

TrendStatement blade_above_ad(const DtcRuns& runs, const char* channel, double csm, double ad) {
  const ModelPair& p = runs.waves[2][kSurgeFixed];
  const double blade = first_harmonic(p.blade->summary, channel), disk = first_harmonic(p.ad->summary, channel);
  TrendStatement t;
  t.trend = std::string("CSM (blade-resolved) first harmonic of ") + channel + " above the AD's at λ/Lpp 0.45 (thesis: " +
            format_number(csm, 3) + (std::isfinite(ad) ? " vs " + format_number(ad, 3) : std::string(", AD below")) + ")";
  t.criterion = "case 3, surge fixed (as the thesis's CFD): blade-resolved amplitude more than 1 % above the AD's";
  t.reproduced = blade > 1.01 * disk;
  const ModelPair& f = runs.waves[2][kSurgeFree];
  t.evidence = "blade-resolved " + format_number(blade, 4) + ", AD " + format_number(disk, 4) + " (ratio " +
               format_number(blade / disk, 4) + "); surge free: blade-resolved " +
               format_number(first_harmonic(f.blade->summary, channel), 4) + ", AD " +
               format_number(first_harmonic(f.ad->summary, channel), 4);
  return t;
}

TrendStatement rate_content(const DtcRuns& runs, const char* channel, double omega, const std::string& what,
                            double present_above, const std::string& trend) {
  bool blade_has = true, ad_lacks = true;
  std::string evidence = "amplitude / mean, cases 1-3, surge fixed: ";
  for (int c = 0; c < kWaveCases; ++c) {
    const ModelPair& p = runs.waves[c][kSurgeFixed];
    const double b = amplitude_at(*p.blade, channel, omega) / channel_stat(p.blade->summary, channel, "mean");
    const double a = amplitude_at(*p.ad, channel, omega) / channel_stat(p.ad->summary, channel, "mean");
    blade_has = blade_has && std::abs(b) > present_above;
    ad_lacks = ad_lacks && std::abs(a) < kAbsentThreshold;
    evidence += (c ? "; " : "") + std::string("case ") + std::to_string(c + 1) + " blade-resolved " +
                format_number(b, 3) + ", AD " + format_number(a, 3);
  }
  TrendStatement t;
  t.trend = trend;
  t.criterion = "at " + what + ", over whole periods of the analysis window: blade-resolved amplitude above " +
                format_number(present_above, 2) + " of the mean in every case, AD below " +
                format_number(kAbsentThreshold, 2);
  t.reproduced = blade_has && ad_lacks;
  t.evidence = evidence;
  return t;
}

}  // namespace

std::vector<TrendStatement> dtc_trends(const DtcRuns& runs) {
  const double blade_rate = kTwoPi * runs.blades * runs.rps, shaft_rate = kTwoPi * runs.rps;
  return {rising_mean_kt(runs, ModelKind::kActuatorDisk),
          rising_mean_kt(runs, ModelKind::kBladeResolved),
          blade_above_ad(runs, "KT", 0.042, kNoValue),
          blade_above_ad(runs, "KQ", 0.0047, 0.0032),
          rate_content(runs, "thrust", blade_rate, "the blade rate z·n = " + format_number(runs.blades * runs.rps, 3) + " Hz",
                       kBladeRateThreshold, "blade-rate content in thrust only in the blade-resolved model"),
          rate_content(runs, "torque", shaft_rate, "the shaft rate n = " + format_number(runs.rps, 3) + " Hz",
                       kPeakThreshold, "shaft-rate peak in torque (the experiment's and CSM's spectra), not in the AD")};
}

}  // namespace seaprop::report::internal
