// Validation: the DTC model at 1:63.65 (docs/validation/cases.md B) with the inputs
// documented in examples/dtc_calm.yaml. Prints quantity, reference (value
// and source), engine value and difference.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/analysis/harmonics.h"
#include "engine/common/constants.h"
#include "engine/resistance/ittc.h"
#include "tests/support/test_cases.h"

namespace seaprop {
namespace {

using testing::load_example;
using testing::run_summary;

void print_row(const char* quantity, double reference, const char* source, double engine) {
  std::printf("  %-26s %10.4f  %-34s %10.4f  %+7.2f %%\n", quantity, reference, source, engine,
              100.0 * (engine - reference) / reference);
}

// Thesis Table 11: measured T = 14.126 N, Q = 0.323 N·m; the thesis's CFD
// (CSM and AD, coarse and fine) was within 6 %, and so must the engine be.
TEST(DtcValidation, CalmWaterThrustAndTorqueWithinSixPercentOfTheExperiment) {
  const auto s = run_summary(load_example("dtc_calm.yaml"));
  const double thrust = s["channels"]["thrust"]["mean"], torque = s["channels"]["torque"]["mean"];
  std::printf("\nDTC 1:63.65, calm water, Fn 0.139, n = 11.5 rev/s (AD model)\n");
  std::printf("  %-26s %10s  %-34s %10s  %8s\n", "quantity", "reference", "source", "engine", "diff");
  print_row("thrust T, N", 14.126, "experiment, thesis Table 11", thrust);
  print_row("thrust T, N", 14.116, "thesis AD fine, Table 11", thrust);
  print_row("torque Q, N m", 0.323, "experiment, thesis Table 11", torque);
  print_row("torque Q, N m", 0.3073, "thesis AD fine, Table 11", torque);
  print_row("R with propeller, N", 14.043, "thesis AD fine, Table 11", double(s["propulsive_factors"]["resistance_with_propeller_N"]));
  print_row("KT", 0.27838, "14.126 / (rho n^2 D^4)", double(s["channels"]["KT"]["mean"]));
  EXPECT_NEAR(thrust / 14.126, 1.0, 0.06);
  EXPECT_NEAR(torque / 0.323, 1.0, 0.06);
  // The AD reads the open-water curve: its eta_R is exactly 1.
  EXPECT_NEAR(double(s["propulsive_factors"]["etaR"]), 1.0, 1e-12);
  std::printf(
      "  note: the resistance with the propeller is low because the benchmark's resistance table starts at Fn 0.174\n"
      "  and is extrapolated down to Fn 0.139 on the ITTC-57 line with Prohaska's form factor (docs/engine.md §4);\n"
      "  T and Q do not depend on it (fixed n and speed).\n");
}

// Sensitivity to the wake rule: scaling the benchmark's wT from 1:59.407 to
// 1:63.65 by ITTC-78 (Reynolds numbers of each model at its own speed)
// raises it; the test reports what that alternative rule would give.
TEST(DtcValidation, WakeScalingAlternativeIsReported) {
  // Benchmark propulsion test at vM 1.335 m/s: wT 0.264, t 0.081, Re 7.319e6.
  const double v = 0.139 * std::sqrt(9.81 * 5.577);
  const double cf_benchmark = *friction_coefficient_ittc57(7.319e6);
  const double cf_thesis = *friction_coefficient_ittc57(v * 5.577 / 1.090e-6);
  const double scaled = *scale_wake_ittc78(0.264, 0.081, 0.094, cf_benchmark, cf_thesis, 0.0);
  const auto s = run_summary(load_example("dtc_calm.yaml", {"hull.interaction.wake_fraction=" + std::to_string(scaled)}));
  const double thrust = s["channels"]["thrust"]["mean"], torque = s["channels"]["torque"]["mean"];
  std::printf("\nDTC calm water with the ITTC-78-scaled wake wT = %.4f instead of 0.264 (not the example's rule)\n", scaled);
  print_row("thrust T, N", 14.126, "experiment, thesis Table 11", thrust);
  print_row("torque Q, N m", 0.323, "experiment, thesis Table 11", torque);
  EXPECT_GT(scaled, 0.264);  // lower Reynolds number, thicker boundary layer
  EXPECT_GT(thrust, 14.126);
}

// Thesis Table 10 cases by λ/Lpp and H, surge fixed as in the thesis's CFD.
// The thesis states the means and first harmonics only as ranges read from
// its Figures 41-42 (docs/validation/cases.md B2-B4): printed here, compared in the
// blade-resolved validation report; asserted only for physical sense.
TEST(DtcValidation, RegularWaveCasesArePrintedWithTheirFirstHarmonics) {
  std::printf("\nDTC regular head waves, AD model, surge fixed, heave and pitch by strip theory (close-fit, STL)\n");
  std::printf("  %-6s %-8s %-8s %-10s %-10s %-12s %-12s\n", "case", "lam/Lpp", "H, m", "mean KT", "mean KQ", "KT 1st harm", "KQ 1st harm");
  double previous_harmonic = 0;
  for (int c = 1; c <= 3; ++c) {
    const auto s = run_summary(load_example("dtc_waves_case" + std::to_string(c) + ".yaml"));
    const auto& kt = s["channels"]["KT"];
    const auto& kq = s["channels"]["KQ"];
    std::printf("  %-6d %-8.3f %-8.3f %-10.4f %-10.5f %-12.4f %-12.5f\n", c, double(s["environment"]["wavelength_over_lpp"]),
                double(s["environment"]["height_m"]), double(kt["mean"]), double(kq["mean"]),
                double(kt["first_harmonic"]["amplitude"]), double(kq["first_harmonic"]["amplitude"]));
    if (c == 1) {  // how the strips were built (the bulb stations among them)
      bool method_noted = false;
      for (const auto& note : s["notes"]) {
        const std::string n = note;
        // The model's notes carry one "motions: " prefix, its own included.
        EXPECT_NE(n.rfind("motions: motions:", 0), 0u) << n;
        method_noted = method_noted || n == "motions: heave and pitch by strip theory";
        if (n.rfind("motions: strip theory", 0) == 0 || n.find("below the waterline") != std::string::npos)
          std::printf("         %s\n", n.c_str());
      }
      EXPECT_TRUE(method_noted);
    }
    const auto& rao = s["motions"]["rao"];
    std::printf("         heave/zeta %.4f (%.1f deg; frequency domain %.4f, %.1f deg), pitch/(k zeta) %.4f (%.1f deg; "
                "%.4f, %.1f deg), R_aw %.3f N\n",
                double(rao["heave_over_zeta"]["from_series"]["amplitude"]), double(rao["heave_over_zeta"]["from_series"]["phase_deg"]),
                double(rao["heave_over_zeta"]["frequency_domain"]["amplitude"]),
                double(rao["heave_over_zeta"]["frequency_domain"]["phase_deg"]),
                double(rao["pitch_over_k_zeta"]["from_series"]["amplitude"]),
                double(rao["pitch_over_k_zeta"]["from_series"]["phase_deg"]),
                double(rao["pitch_over_k_zeta"]["frequency_domain"]["amplitude"]),
                double(rao["pitch_over_k_zeta"]["frequency_domain"]["phase_deg"]),
                double(s["motions"]["added_resistance"]["mean_N"]));
    // The superposed motions reproduce the model's RAO in the time series.
    EXPECT_NEAR(double(rao["heave_over_zeta"]["from_series"]["amplitude"]),
                double(rao["heave_over_zeta"]["frequency_domain"]["amplitude"]), 1e-6);
    // Linear inflow fluctuation around a quasi-steady propeller: the mean
    // stays near the calm value and the harmonic grows with wave height.
    EXPECT_NEAR(double(kt["mean"]) / 0.2903, 1.0, 0.02);
    EXPECT_GT(double(kt["first_harmonic"]["amplitude"]), previous_harmonic);
    previous_harmonic = kt["first_harmonic"]["amplitude"];
  }
  std::printf(
      "  thesis (Figures 41-42): mean KT CSM 0.30-0.32, AD 0.29-0.30, experiment 0.27 -> 0.35; KT first harmonic\n"
      "  0.004-0.042. The engine's strip-theory motions are small in these short waves and it has no diffraction of the\n"
      "  orbital velocity by the stern (only the wake's Doppler factor), so its short-wave harmonics are larger than the\n"
      "  CFD's; its mean stays at the calm value (no speed loss, surge fixed).\n");
}

// Issue 14's bar, with the examples' hull boundary-layer wake: the blade
// model, whose blades pass through the wake's peaks, has thrust content at
// the blade rate z·n above 1 % of the mean in every wave case; the actuator
// disk, which sees only the disk mean, below 0.01 % (what is left there is
// the wave harmonics' leakage into the window).
TEST(DtcValidation, BladeRateThrustOnlyInTheBladeResolvedModel) {
  std::printf("\nDTC regular head waves, surge fixed: thrust amplitude at the blade rate z·n / mean thrust\n");
  std::printf("  %-6s %-16s %-16s\n", "case", "blade-resolved", "actuator disk");
  for (int c = 1; c <= 3; ++c) {
    double relative[2] = {0, 0};
    int slot = 0;
    for (const char* kind : {"BLADE_RESOLVED", "ACTUATOR_DISK"}) {
      auto spec = load_example("dtc_waves_case" + std::to_string(c) + ".yaml", {std::string("model.kind=") + kind});
      spec.mutable_numerics()->clear_output_rate_hz();  // every step: the blade rate is above 100 Hz's Nyquist
      const testing::RecordedRun run = testing::run_recorded(spec);
      const Series& series = run.series;
      const double rps = spec.operation().propeller_speed().fixed_rps();
      const double blade_rate = kTwoPi * spec.propeller().blade_count() * rps;
      const auto thrust = series.channel_index("thrust");
      ASSERT_TRUE(thrust.has_value());
      const double dt = series.times_s[1] - series.times_s[0];
      ASSERT_LT(blade_rate * dt, kPi) << kind << ": the blade rate must be below the series' Nyquist frequency";
      const double start = whole_period_window_start(double(run.summary["numerics"]["analysis_start_s"]),
                                                     series.times_s.back(), blade_rate);
      const std::size_t first = series.first_row_at(start - 1e-9);
      const std::vector<double> times(series.times_s.begin() + static_cast<std::ptrdiff_t>(first), series.times_s.end());
      const double amplitude = harmonic_at(times, series.column(*thrust, first), blade_rate).amplitude;
      relative[slot++] = amplitude / double(run.summary["channels"]["thrust"]["mean"]);
    }
    std::printf("  %-6d %-16.3e %-16.3e\n", c, relative[0], relative[1]);
    EXPECT_GT(relative[0], 1e-2) << "case " << c;
    EXPECT_LT(relative[1], 1e-4) << "case " << c;
  }
}

}  // namespace
}  // namespace seaprop
