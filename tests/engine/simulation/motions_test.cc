// Motions in the time loop against a test-double ShipResponseModel with a
// known (constant) transfer function, injected through SimulationOptions:
// superposition, phases and ramp consistent with the wave elevation, analytic
// rates, the pose reaching the propeller inflow, the added resistance in the
// surge balance, checkpoints; and the moving-disk orbital mean against the
// per-point field.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "engine/analysis/harmonics.h"
#include "engine/common/constants.h"
#include "engine/propeller/pitching_disk_orbital_mean.h"
#include "engine/seakeeping/added_resistance.h"
#include "engine/simulation/builtin_simulation.h"
#include "tests/support/test_cases.h"

namespace seaprop {
namespace {

using testing::CsvCollector;
using testing::load_example;
using testing::run_to_end;

// H3, H5 and Raw/ζa² the same at every frequency; ωe = ω + kU in deep water.
class ConstantResponse final : public ShipResponseModel {
 public:
  ConstantResponse(std::complex<double> heave, std::complex<double> pitch, double raw, Eigen::Vector3d cg, double speed,
                   double g)
      : heave_(heave), pitch_(pitch), raw_(raw), cg_(cg), speed_(speed), g_(g) {}
  Result<std::vector<ShipResponseAtFrequency>> response(const std::vector<double>& omegas) const override {
    std::vector<ShipResponseAtFrequency> rows;
    for (double w : omegas) {
      const double k = w * w / g_;
      rows.push_back({w, w + k * speed_, k, heave_, pitch_, raw_});
    }
    return rows;
  }
  Eigen::Vector3d centre_of_gravity_m() const override { return cg_; }
  bool has_motions() const override { return true; }
  std::vector<std::string> notes() const override { return {"test double: constant transfer function"}; }

 private:
  std::complex<double> heave_, pitch_;
  double raw_;
  Eigen::Vector3d cg_;
  double speed_, g_;
};


double dtc_speed() { return 0.139 * std::sqrt(9.81 * 5.577); }

SimulationOptions with_response(std::complex<double> heave, std::complex<double> pitch, double raw, double speed,
                                double lcg = 2.721) {
  SimulationOptions options = testing::example_options();  // the hull wake's STL
  options.ship_response_factory = [=](const v1::CaseSpec&, const ShipResponseContext&) {
    return Result<std::unique_ptr<ShipResponseModel>>(
        std::make_unique<ConstantResponse>(heave, pitch, raw, Eigen::Vector3d(lcg, 0, 0.05), speed, 9.81));
  };
  return options;
}

struct FinishedRun {
  std::unique_ptr<Simulation> sim;
  const Series* series = nullptr;
  std::vector<double> column(const char* name) const { return series->column(*series->channel_index(name)); }
};

FinishedRun run(const v1::CaseSpec& spec, const SimulationOptions& options) {
  FinishedRun r;
  auto sim = Simulation::create(spec, options);
  EXPECT_TRUE(sim.is_ok()) << sim.status().message();
  if (!sim.is_ok()) return r;
  r.sim = std::move(*sim);
  CsvCollector sink;
  run_to_end(*r.sim, sink);
  r.series = &static_cast<BuiltinSimulation&>(*r.sim).series();
  return r;
}

// With H3 = 1 the heave at the CG is the wave elevation there, sample by
// sample, in an irregular sea (same components, phases and ramp).
TEST(SimulationMotions, UnitHeaveResponseReproducesTheElevationAtTheCg) {
  auto spec = load_example("teu14000_sea_state.yaml", {"numerics.duration_s=80", "numerics.calm_run_in_s=10",
                                                       "environment.irregular.component_count=40"});
  const double lcg = 0.5 * 349.5;
  FinishedRun r = run(spec, with_response(1.0, 0.0, 0.0, 19.8 * kKnot_mps, lcg));
  ASSERT_TRUE(r.series);
  const auto heave = r.column("heave"), wave = r.column("wave_cg");
  double largest = 0;
  for (std::size_t i = 0; i < heave.size(); ++i) {
    ASSERT_NEAR(heave[i], wave[i], 1e-9) << "row " << i;
    largest = std::max(largest, std::abs(wave[i]));
  }
  EXPECT_GT(largest, 0.3);
}

// Regular waves: first harmonic of heave = |H3| ζa with phase arg H3 against
// the wave at the CG; pitch likewise; R_aw = ζa² Raw after the ramp and
// r² ζa² Raw during it; the summary's RAO from the series equals the model's.
TEST(SimulationMotions, RegularWaveRaoPhaseAndAddedResistance) {
  const std::complex<double> h3 = std::polar(0.8, 0.3), h5 = std::polar(0.05, -0.7);
  const double raw = 250.0;
  auto spec = load_example("dtc_waves_case3.yaml", {"numerics.duration_s=12"});
  FinishedRun r = run(spec, with_response(h3, h5, raw, dtc_speed()));
  ASSERT_TRUE(r.series);
  const auto& t = r.series->times_s;
  const double we = std::sqrt(9.81 * kTwoPi / (0.451 * 5.577)) + kTwoPi / (0.451 * 5.577) * dtc_speed();
  const std::size_t first = r.series->first_row_at(whole_period_window_start(8.0, t.back(), we) - 1e-9);
  const std::vector<double> times(t.begin() + first, t.end());
  auto tail = [&](const char* name) {
    auto c = r.column(name);
    return std::vector<double>(c.begin() + first, c.end());
  };
  const Harmonic wave = harmonic_at(times, tail("wave_cg"), we), heave = harmonic_at(times, tail("heave"), we),
                 pitch = harmonic_at(times, tail("pitch"), we);
  EXPECT_NEAR(wave.amplitude, 0.0595, 1e-9);
  EXPECT_NEAR(heave.amplitude, 0.8 * 0.0595, 1e-9);
  EXPECT_NEAR(std::remainder(heave.phase_rad - wave.phase_rad - 0.3, kTwoPi), 0.0, 1e-9);
  EXPECT_NEAR(pitch.amplitude, 0.05 * 0.0595, 1e-9);
  EXPECT_NEAR(std::remainder(pitch.phase_rad - wave.phase_rad + 0.7, kTwoPi), 0.0, 1e-9);
  const auto added = r.column("resistance_added");
  EXPECT_NEAR(added.back(), raw * 0.0595 * 0.0595, 1e-12);
  EXPECT_EQ(added.front(), 0.0);  // calm run-in
  const auto summary = nlohmann::json::parse(*r.sim->summary_json());
  const auto& rao = summary["motions"]["rao"]["heave_over_zeta"];
  EXPECT_NEAR(double(rao["from_series"]["amplitude"]), 0.8, 1e-9);
  EXPECT_NEAR(double(rao["frequency_domain"]["amplitude"]), 0.8, 1e-12);
  EXPECT_NEAR(double(rao["from_series"]["phase_deg"]), 0.3 * 180 / kPi, 1e-6);
}

// The rates are the time derivatives of the recorded heave and pitch,
// ramp included (fourth-order central differences of the 100 Hz samples).
TEST(SimulationMotions, RatesAreTheDerivativesOfTheMotions) {
  auto spec = load_example("dtc_waves_case1.yaml", {"numerics.duration_s=8"});
  FinishedRun r = run(spec, with_response(std::polar(1.2, 1.0), std::polar(0.3, 2.0), 0.0, dtc_speed()));
  ASSERT_TRUE(r.series);
  const auto& t = r.series->times_s;
  for (const auto& [value, rate] : {std::pair{"heave", "heave_rate"}, std::pair{"pitch", "pitch_rate"}}) {
    const auto x = r.column(value), v = r.column(rate);
    double largest = 0, worst = 0;
    for (std::size_t i = 2; i + 2 < x.size(); ++i) {
      const double h = t[i + 1] - t[i];
      const double d = (-x[i + 2] + 8 * x[i + 1] - 8 * x[i - 1] + x[i - 2]) / (12 * h);
      worst = std::max(worst, std::abs(d - v[i]));
      largest = std::max(largest, std::abs(v[i]));
    }
    EXPECT_GT(largest, 0.0) << value;
    EXPECT_LT(worst, 2e-3 * largest) << value;
  }
}

// The pose reaches the propeller: a pitch response changes the first
// harmonic of VA (the disk 2.6 m aft of the CG moves vertically through the
// orbital field and with the pitch rate).
TEST(SimulationMotions, PitchChangesTheInflowFirstHarmonic) {
  auto spec = load_example("dtc_waves_case3.yaml", {"numerics.duration_s=10"});
  auto va_harmonic = [&](std::complex<double> pitch) {
    FinishedRun r = run(spec, with_response(0.0, pitch, 0.0, dtc_speed()));
    auto s = nlohmann::json::parse(*r.sim->summary_json());
    return double(s["channels"]["VA"]["first_harmonic"]["amplitude"]);
  };
  const double held = va_harmonic(0.0), pitching = va_harmonic(std::polar(2.0, 0.0));
  EXPECT_GT(std::abs(pitching - held), 0.05 * held) << held << " " << pitching;
}

// Free surge: the added resistance slows the ship below the held-speed run.
TEST(SimulationMotions, AddedResistanceSlowsTheShipInFreeSurge) {
  auto spec = load_example("dtc_waves_case2.yaml", {"operation.surge=SURGE_FREE", "numerics.duration_s=20"});
  auto final_speed = [&](double raw) {
    FinishedRun r = run(spec, with_response(0.0, 0.0, raw, dtc_speed()));
    return r.column("speed").back();
  };
  EXPECT_LT(final_speed(2000.0), final_speed(0.0) - 1e-3);
}

TEST(SimulationMotions, ResumeFromACheckpointIsBitIdentical) {
  auto spec = load_example("teu14000_sea_state.yaml", {"numerics.duration_s=60", "numerics.calm_run_in_s=10",
                                                       "environment.irregular.component_count=30"});
  const auto options = with_response(std::polar(0.7, 0.4), std::polar(0.01, -1.0), 5000.0, 19.8 * kKnot_mps, 174.75);
  auto whole = Simulation::create(spec, options);
  ASSERT_TRUE(whole.is_ok());
  CsvCollector reference, resumed;
  run_to_end(**whole, reference, 40);
  auto first = Simulation::create(spec, options);
  ASSERT_TRUE((*first)->advance(50, resumed).is_ok());
  auto second = Simulation::create(spec, options);
  ASSERT_TRUE((*second)->restore((*first)->checkpoint()).is_ok());
  run_to_end(**second, resumed, 40);
  EXPECT_EQ(resumed.csv(), reference.csv());
}

// The series over a pitched and heaved disk equals the mean of the field at
// the moved points (deep water, 30 components).
TEST(SimulationMotions, PitchingDiskMeanMatchesThePointwiseField) {
  std::vector<WaveComponent> components;
  for (int j = 0; j < 30; ++j) {
    const double w = 0.3 + 0.1 * j;
    components.push_back({0.05 + 0.01 * (j % 7), w, w * w / 9.81, 0.37 * j});
  }
  LinearWaveField field(components, 10.0);
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights;
  for (int i = 0; i < 40; ++i) {
    const double r = 0.5 + 4.0 * (i % 8) / 8.0, th = 0.7 * i;
    points.emplace_back(6.0 + 0.2 * (i % 2), r * std::sin(th), -9.7 + r * std::cos(th));
    weights.push_back(1.0 + 0.1 * i);
  }
  auto mean = PitchingDiskOrbitalMean::create(field, points, weights);
  ASSERT_TRUE(mean.is_ok()) << mean.status().message();
  RigidBodyState pose;
  pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitY()));
  pose.centre_of_rotation_body_m = Eigen::Vector3d(170, 0, 0);
  pose.origin_m = Eigen::Vector3d(1.5, 0, 0.4) + pose.centre_of_rotation_body_m -
                  pose.orientation * pose.centre_of_rotation_body_m;
  ASSERT_TRUE(mean->applies(pose));
  for (double t : {0.0, 3.7, 41.2}) {
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    double total = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      expected += weights[i] * field.orbital_velocity_mps(pose.to_reference(points[i]), t);
      total += weights[i];
    }
    expected /= total;
    const Eigen::Vector3d got = mean->mean_velocity_mps(pose, t);
    EXPECT_LT((got - expected).norm(), 1e-9 * expected.norm()) << t;
  }
  pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX()));
  EXPECT_FALSE(mean->applies(pose));  // roll is not covered
}

// Newman's slowly varying drift in the time loop equals the reference
// function (added_resistance.h) for the components' phases at the CG, has the
// spectral mean Σ a² T over a long record, and in regular waves is the
// constant mean.
TEST(SimulationMotions, SlowlyVaryingDriftIsNewmansGroupForce) {
  std::vector<WaveComponent> components;
  std::vector<double> encounter;
  std::vector<ShipResponseAtFrequency> responses;
  std::vector<DriftComponent> reference;
  const double speed = 5.0, x_cg = 120.0;
  double mean = 0;
  for (int j = 0; j < 25; ++j) {
    const double w = 0.4 + 0.02 * j, k = w * w / 9.81, a = 0.3 + 0.05 * (j % 4), raw = 1e4 * (1.0 + 0.2 * j);
    components.push_back({a, w, k, 0.91 * j});
    encounter.push_back(w + k * speed);
    ShipResponseAtFrequency r;
    r.wave_frequency_radps = w, r.encounter_frequency_radps = w + k * speed, r.wavenumber_radpm = k;
    r.added_resistance_n_per_m2 = raw;
    responses.push_back(r);
    reference.push_back({a, w + k * speed, k * x_cg + 0.91 * j, raw});
    mean += a * a * raw;
  }
  const SuperposedMotions drift(components, encounter, responses, Eigen::Vector3d(x_cg, 0, 0), false, true);
  const SuperposedMotions steady(components, encounter, responses, Eigen::Vector3d(x_cg, 0, 0), false, false);
  EXPECT_NEAR(steady.evaluate({12.0, 1.0, 0.0, 0.0, 0.0}).added_resistance_n, mean, 1e-9 * mean);
  double spread = 0;
  for (double t : {0.0, 7.3, 55.1, 180.4}) {
    const double want = newman_slowly_varying_force(reference, t);
    EXPECT_NEAR(drift.evaluate({t, 1.0, 0.0, 0.0, 0.0}).added_resistance_n, want, 1e-9 * want) << t;
    EXPECT_NEAR(drift.evaluate({t, 0.5, 0.0, 0.0, 0.0}).added_resistance_n, 0.25 * want, 1e-9 * want) << t;
    spread = std::max(spread, std::abs(want - mean));
  }
  EXPECT_GT(spread, 0.1 * mean);  // it does vary with the groups
  // The cross terms oscillate at ωe_i − ωe_j ≠ 0 and average out: the time
  // mean over a window of many group periods is Σ a² T.
  const int n = 20000;
  const double window = 4000.0;
  double time_mean = 0;
  for (int i = 0; i < n; ++i) time_mean += drift.evaluate({window * i / n, 1.0, 0.0, 0.0, 0.0}).added_resistance_n / n;
  EXPECT_NEAR(time_mean, mean, 0.03 * mean);

  const std::vector<WaveComponent> one(components.begin(), components.begin() + 1);
  const SuperposedMotions regular(one, {encounter[0]}, {responses[0]}, Eigen::Vector3d(x_cg, 0, 0), false, true);
  const double regular_mean = components[0].amplitude_m * components[0].amplitude_m * responses[0].added_resistance_n_per_m2;
  for (double t : {0.0, 3.3, 17.9})
    EXPECT_NEAR(regular.evaluate({t, 1.0, 0.0, 2.0, 0.1}).added_resistance_n, regular_mean, 1e-9 * regular_mean);
}

// The case option reaches the run: the drift series varies about the mean
// the steady run holds constant.
TEST(SimulationMotions, SlowlyVaryingDriftOptionVariesTheAddedResistance) {
  // 60 components over 0.5..4 ωp (ωp = 0.8116 rad/s), the former default band: dense
  // enough that the wave groups' difference frequencies lie below the components'
  // ωe. Over the default moment band (to ~22 ωp) 60 components are 6× sparser.
  auto overrides = std::vector<std::string>{"numerics.duration_s=300", "numerics.calm_run_in_s=10",
                                            "environment.irregular.component_count=60",
                                            "environment.irregular.omega_min_radps=0.4058",
                                            "environment.irregular.omega_max_radps=3.2465"};
  auto steady_spec = load_example("teu14000_sea_state.yaml", overrides);
  overrides.push_back("motions.slowly_varying_drift=true");
  auto drift_spec = load_example("teu14000_sea_state.yaml", overrides);
  const auto options = with_response(0.0, 0.0, 4.0e4, 19.8 * kKnot_mps, 174.75);
  FinishedRun steady = run(steady_spec, options), drift = run(drift_spec, options);
  ASSERT_TRUE(steady.series && drift.series);
  const auto a = steady.column("resistance_added"), b = drift.column("resistance_added");
  const auto& t = drift.series->times_s;
  double lo = b.back(), hi = b.back(), mean_b = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (t[i] < 60.0) continue;  // after the ramp
    lo = std::min(lo, b[i]), hi = std::max(hi, b[i]);
    mean_b += b[i], ++count;
    EXPECT_EQ(a[i], a.back()) << "steady run at row " << i;
  }
  mean_b /= count;
  EXPECT_GT(hi - lo, 0.5 * a.back());
  EXPECT_NEAR(mean_b, a.back(), 0.35 * a.back());  // a 240 s window of a random group process
  // The summary gives the drift's spread and its spectrum, whose peak lies at
  // wave-group (difference) frequencies, below the wave components' ωe.
  const auto summary = nlohmann::json::parse(*drift.sim->summary_json());
  const auto& added = summary["motions"]["added_resistance"];
  ASSERT_TRUE(added.contains("slowly_varying")) << added.dump();
  EXPECT_GT(double(added["slowly_varying"]["std"]), 0.2 * a.back());
  const double peak = summary["motions"]["spectra"]["resistance_added_N2"]["peak_omega_radps"];
  double lowest_encounter = 1e9;
  for (const auto& c : static_cast<BuiltinSimulation&>(*drift.sim).model().components)
    lowest_encounter = std::min(lowest_encounter, c.omega_radps + c.wavenumber_radpm * 19.8 * kKnot_mps);
  EXPECT_LT(peak, lowest_encounter);
  EXPECT_FALSE(nlohmann::json::parse(*steady.sim->summary_json())["motions"]["added_resistance"].contains(
      "slowly_varying"));
}

}  // namespace
}  // namespace seaprop
