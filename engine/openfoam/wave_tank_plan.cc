#include "engine/openfoam/wave_tank_plan.h"

#include <cmath>

#include "engine/common/constants.h"
#include "engine/openfoam/number_text.h"
#include "engine/openfoam/plan_rules.h"
#include "engine/waves/regular_wave.h"

namespace seaprop {
namespace {

using openfoam_plan::Refusals;

// The measured study's best settings (docs/openfoam_backend.md, "The wave
// tank"), as rules in the wave's own scales.
constexpr double kTankWavelengths = 4.0;          // inlet to wall
constexpr double kSpongeStartWavelengths = 2.5;   // damping over the last 1.5 λ
constexpr double kMidTankWavelengths = 2.0;
constexpr int kGaugesPerWavelength = 8;
constexpr double kCoarseCellsPerWavelength = 84;  // dx = λ/84 (30 mm for λ 2.515 m)
constexpr int kCoarseBandHalfCells = 16;          // dz = H/16 over depth ± H
constexpr double kAirHeights = 3.4;               // the top H·3.4 above still water (0.4 m for H 0.119 m)
constexpr double kMaxGrowth = 1.15;               // below and above the band
constexpr double kDefaultDepthWavelengths = 0.8;  // k h = 5.0: tanh k h = 0.9999
constexpr double kMinDepthWavelengths = 0.1;
constexpr double kDefaultMaxCourant = 0.5;
constexpr double kStepsPerPeriod = 250;
constexpr double kDefaultRampPeriods = 2.0;       // numerics.wave_ramp_periods' default           // maxDeltaT = T/250, rounded down
constexpr double kReflectionFirstWavelengths = 1.5, kReflectionLastWavelengths = 2.5;

void refuse_unsupported(const v1::CaseSpec& spec, Refusals& r) {
  if (!spec.environment().has_regular())
    r.add("environment", "WAVE_TANK needs environment.regular: irregular seas are not in the backend yet, and calm "
                         "water has no wave to verify");
  const v1::Numerics& n = spec.numerics();
  if (n.has_time_step_s()) r.add("numerics.time_step_s", "interFoam's time step adjusts to openfoam.max_courant");
  if (n.has_output_rate_hz()) r.add("numerics.output_rate_hz", "the wave gauges write every solver step");
  if (n.has_calm_run_in_s() && n.calm_run_in_s() > 0)
    r.add("numerics.calm_run_in_s", "the wave-making inlet ramps up from t = 0");
  const v1::OpenFoamCase& of = spec.openfoam();
  if (of.has_load_ramp_s()) r.add("openfoam.load_ramp_s", "WAVE_TANK has no propeller");
  if (of.disk_inflow_sampling() != v1::DISK_INFLOW_SAMPLING_UNSPECIFIED)
    r.add("openfoam.disk_inflow_sampling", "WAVE_TANK has no propeller");
}

const char* wave_model_name(v1::WaveTheory theory) {
  switch (theory) {
    case v1::STOKES_I: return "StokesI";
    case v1::STOKES_V: return "StokesV";
    default: return "StokesII";
  }
}

// The case's wave in the tank's depth: the quantity the case gave is kept,
// the other follows the finite-depth dispersion ω² = g k tanh(k h).
Result<RegularWave> tank_wave(const CaseModel& model, double depth_m) {
  const RegularWave& wave = *model.regular;
  const double g = model.fluid.gravity_mps2;
  if (wave.given() == RegularWave::GivenQuantity::kPeriod)
    return RegularWave::from_height_and_period(wave.height_m(), wave.period_s(), g, depth_m);
  return RegularWave::from_height_and_wavelength(wave.height_m(), wave.wavelength_m(), g, depth_m);
}

Result<double> tank_depth(const CaseModel& model) {
  const double lambda = model.regular->wavelength_m();
  const double default_depth = kDefaultDepthWavelengths * lambda;
  const v1::OpenFoamCase& of = model.spec.openfoam();
  double depth = default_depth;
  if (of.has_tank_depth_m()) depth = of.tank_depth_m();
  else if (model.spec.fluid().has_water_depth_m()) depth = std::min(model.spec.fluid().water_depth_m(), default_depth);
  if (depth < kMinDepthWavelengths * lambda)
    return Status::invalid_argument("openfoam.tank_depth_m: " + number_text(depth) + " m is below 0.1 λ = " +
                                    number_text(kMinDepthWavelengths * lambda) +
                                    " m: shallow water, outside the Stokes theories' range");
  return depth;
}

// The coarse blocks, then every block's count × 1.5 per preset with its
// expansion kept (as the open-water box: a systematic refinement).
void plan_mesh(WaveTankPlan& tank, MeshPreset preset) {
  const double lambda = tank.wavelength_m, h = tank.wave_height_m;
  const double dz = h / kCoarseBandHalfCells;
  tank.length_m = kTankWavelengths * lambda;
  tank.band_half_height_m = h;
  GradedSegment below = graded_segment(tank.depth_m - h, dz, kMaxGrowth);
  below.expansion = 1.0 / below.expansion;  // fine at the band
  const GradedSegment band{h, kCoarseBandHalfCells, 1.0};
  tank.z_segments = {below, band, band, graded_segment((kAirHeights - 1.0) * h, dz, kMaxGrowth)};
  for (GradedSegment& s : tank.z_segments) s.cells = openfoam_plan::refined(s.cells, preset);
  tank.x_cells = openfoam_plan::refined(static_cast<int>(std::lround(kTankWavelengths * kCoarseCellsPerWavelength)), preset);
  tank.width_m = tank.length_m / tank.x_cells;
}

void plan_gauges_and_windows(WaveTankPlan& tank, double end_time_s, const std::optional<double>& window_start) {
  const double lambda = tank.wavelength_m, period = tank.wave_period_s;
  // Each gauge at the centre of the column of cells holding i λ/8: a gauge
  // on a face would be ambiguous.
  const double dx = tank.length_m / tank.x_cells;
  for (int i = 1; i < kTankWavelengths * kGaugesPerWavelength; ++i)
    tank.gauge_x_m.push_back((std::floor(lambda * i / kGaugesPerWavelength / dx) + 0.5) * dx);
  const auto gauge_at = [&](double wavelengths) { return static_cast<int>(std::lround(wavelengths * kGaugesPerWavelength)) - 1; };
  tank.mid_gauge = gauge_at(kMidTankWavelengths);
  tank.reflection_first_gauge = gauge_at(kReflectionFirstWavelengths);
  tank.reflection_last_gauge = gauge_at(kReflectionLastWavelengths);

  const double cg = tank.group_velocity_mps, two_l = 2.0 * tank.length_m;
  const double x_mid = tank.gauge_x_m[tank.mid_gauge];
  tank.incident_window_start_s = window_start ? *window_start : tank.ramp_time_s + x_mid / cg + period;
  tank.incident_window_end_s = std::min((two_l - x_mid) / cg, end_time_s);
  tank.reflection_window_start_s =
      tank.ramp_time_s + (two_l - tank.gauge_x_m[tank.reflection_first_gauge]) / cg + period;
}

}  // namespace

long long WaveTankPlan::cell_count() const {
  long long nz = 0;
  for (const auto& s : z_segments) nz += s.cells;
  return nz * x_cells;
}

Result<OpenFoamCasePlan> plan_wave_tank(const CaseModel& model, const OpenFoamRunOptions& options) {
  Refusals refusals;
  refuse_unsupported(model.spec, refusals);
  if (!refusals.lines.empty()) {
    std::string message;
    for (const auto& line : refusals.lines) message += (message.empty() ? "" : "\n") + line;
    return Status::invalid_argument(message);
  }
  ASSIGN_OR_RETURN(const double depth, tank_depth(model));
  ASSIGN_OR_RETURN(const RegularWave wave, tank_wave(model, depth));

  OpenFoamCasePlan plan;
  plan.domain = OpenFoamDomainKind::kWaveTank;
  plan.case_name = model.spec.name();
  plan.mesh = options.mesh;
  plan.ranks = options.ranks;
  plan.plugin_path = options.plugin_path;
  plan.water_density_kgpm3 = model.fluid.water_density_kgpm3;
  plan.kinematic_viscosity_m2ps = model.fluid.kinematic_viscosity_m2ps;
  plan.gravity_mps2 = model.fluid.gravity_mps2;

  WaveTankPlan& tank = plan.wave_tank;
  tank.wave_model = wave_model_name(model.spec.openfoam().wave_theory());
  tank.wave_height_m = wave.height_m();
  tank.wave_period_s = wave.period_s();
  tank.wavelength_m = wave.wavelength_m();
  tank.depth_m = depth;
  const double k = wave.wavenumber_radpm(), omega = wave.omega_radps(), kh2 = 2.0 * k * depth;
  tank.group_velocity_mps = 0.5 * omega / k * (1.0 + kh2 / std::sinh(kh2));
  // numerics.wave_ramp_periods of the tank's own period (the built-in
  // engine's ramp counts encounter periods; the tank has no ship).
  const v1::Numerics& numerics = model.spec.numerics();
  tank.ramp_time_s = (numerics.has_wave_ramp_periods() ? numerics.wave_ramp_periods() : kDefaultRampPeriods) *
                     tank.wave_period_s;
  tank.sponge_start_m = kSpongeStartWavelengths * tank.wavelength_m;
  tank.sponge_rate_per_s = omega;
  plan_mesh(tank, options.mesh);

  const v1::OpenFoamCase& of = model.spec.openfoam();
  plan.max_courant = of.has_max_courant() ? of.max_courant() : kDefaultMaxCourant;
  tank.max_time_step_s = openfoam_plan::round_down_2_digits(tank.wave_period_s / kStepsPerPeriod);
  plan.time_step_s = tank.max_time_step_s / 5.0;  // the first step; interFoam adjusts it
  plan.end_time_s = model.duration_s;
  plan_gauges_and_windows(tank, plan.end_time_s,
                          numerics.has_analysis_start_s() ? std::optional<double>(numerics.analysis_start_s())
                                                          : std::nullopt);
  plan.analysis_start_s = tank.incident_window_start_s;
  if (plan.end_time_s / tank.max_time_step_s > 5e6)
    return Status::invalid_argument("numerics.duration_s: more than 5e6 solver steps of at most " +
                                    number_text(tank.max_time_step_s) + " s; the openfoam backend runs at most 5e6");

  plan.notes.push_back("openfoam WAVE_TANK: the case's regular wave alone in a 2-D tank " + number_text(tank.length_m) +
                       " m long and " + number_text(depth) + " m deep; the hull, the propeller, the model and the "
                       "operation are not in the CFD domain (the series has wave elevations only)");
  if (model.spec.environment().has_heading_deg())
    plan.notes.push_back("environment.heading_deg is not used: the tank is 2-D, the wave runs along it");
  if (model.spec.motions().mode() == v1::MOTIONS_STRIP_THEORY)
    plan.notes.push_back("motions are not used: no hull in the tank");
  return plan;
}

}  // namespace seaprop
