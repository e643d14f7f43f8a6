#include "engine/openfoam/below_waves_plan.h"

#include <cmath>

#include "engine/common/constants.h"
#include "engine/openfoam/number_text.h"
#include "engine/openfoam/plan_rules.h"
#include "engine/propeller/actuator_disk.h"
#include "engine/waves/regular_wave.h"

namespace seaprop {
namespace {

using openfoam_plan::Refusals;
using openfoam_plan::refined;

// Short ahead of the disk (the inlet imposes the wave; 9 D of stream let
// the disk's suction fade), a sponge of 1 λ behind half a wavelength of
// slipstream: 2 λ in all, for a CI-sized run.
constexpr double kUpstreamWavelengths = 0.5;         // inlet to disk
constexpr double kSpongeStartWavelengths = 0.5;      // behind the disk
constexpr double kOutletWavelengths = 1.5;           // behind the disk
constexpr double kCoarseCellsPerWavelength = 42;     // along the stream, away from the disk
constexpr double kCoarseCellsPerDiameter = 8;        // across the disk's core, and the disk block's axial cell
constexpr double kCoarseCellsPerWaveHeight = 8;      // the band about the still water
constexpr double kCoreDiameters = 1.2, kHalfWidthDiameters = 2.0, kDiskBlockDiameters = 1.0;
constexpr double kAirHeights = 3.4;
constexpr double kDefaultDepthWavelengths = 0.8;
constexpr double kGrowthAlong = 1.15, kGrowthAcross = 1.25;
constexpr double kGaugeOffsetDiameters = 1.6;        // beside the disk, outside the slipstream
constexpr double kDefaultMaxCourant = 0.5;
constexpr double kStepsPerEncounterPeriod = 250;
constexpr double kDefaultRampPeriods = 2.0;

void refuse_unsupported(const CaseModel& model, Refusals& r) {
  const v1::CaseSpec& spec = model.spec;
  if (!spec.environment().has_regular())
    r.add("environment", "PROPELLER_BELOW_WAVES needs environment.regular (irregular seas are not in the backend yet)");
  if (spec.environment().has_heading_deg() && spec.environment().heading_deg() != 180)
    r.add("environment.heading_deg", "head seas (180) only");
  if (spec.hull().interaction().has_wake_fraction() && spec.hull().interaction().wake_fraction() != 0)
    r.add("hull.interaction.wake_fraction",
          "no hull in the domain: the stream is operation's speed; give the advance speed V(1 - w) as the speed and w 0");
  else if (!spec.hull().interaction().has_wake_fraction() && model.wake_fraction != 0)
    r.add("hull.interaction.wake_fraction", "no hull in the domain: set it to 0 (the built-in engine estimated " +
                                                number_text(model.wake_fraction) + ")");
  const v1::Propeller& p = spec.propeller();
  if (p.has_wake() && !p.wake().has_uniform()) r.add("propeller.wake", "no hull: the stream is uniform");
  if (p.has_shaft_tilt_deg() && p.shaft_tilt_deg() != 0) r.add("propeller.shaft_tilt_deg", "the disk's axis is the stream's");
  if (spec.model().kind() == v1::MODEL_KIND_BLADE_RESOLVED)
    r.add("model.kind", "the blade-resolved model is not in the openfoam backend yet; use ACTUATOR_DISK");
  const v1::ActuatorDiskParameters& a = spec.model().actuator_disk();
  const char* grid = "the disk's cells are the CFD mesh's: choose --mesh coarse|medium|fine";
  if (a.has_radial_cells()) r.add("model.actuator_disk.radial_cells", grid);
  if (a.has_circumferential_cells()) r.add("model.actuator_disk.circumferential_cells", grid);
  const v1::Operation& op = spec.operation();
  if (op.surge() == v1::SURGE_FREE) r.add("operation.surge", "SURGE_FREE: no ship to accelerate");
  if (op.propeller_speed().mode_case() != v1::PropellerSpeed::kFixedRps &&
      op.propeller_speed().mode_case() != v1::PropellerSpeed::kFixedRpm)
    r.add("operation.propeller_speed", "fixed rps or rpm only: no hull to balance");
  if (op.has_head_wind_speed_mps() && op.head_wind_speed_mps() != 0)
    r.add("operation.head_wind_speed_mps", "the air phase has no wind");
  if (spec.motions().mode() == v1::MOTIONS_STRIP_THEORY) r.add("motions.mode", "MOTIONS_STRIP_THEORY: no hull to move");
  const v1::Numerics& n = spec.numerics();
  if (n.has_time_step_s()) r.add("numerics.time_step_s", "interFoam's time step adjusts to openfoam.max_courant");
  if (n.has_output_rate_hz()) r.add("numerics.output_rate_hz", "the plugin writes every solver step");
  if (n.has_calm_run_in_s() && n.calm_run_in_s() > 0) r.add("numerics.calm_run_in_s", "the wave ramps in from t = 0");
  if (n.has_angle_increment_deg()) r.add("numerics.angle_increment_deg", "the blade-resolved model's step");
}

// A graded run of cells from `from_cell` to `to_cell` (growth ≤ max_growth):
// the fewest cells, their length following from the geometric series.
GradedSegment transition(double from_cell, double to_cell, double max_growth) {
  if (to_cell <= from_cell * (1 + 1e-9)) return {from_cell, 1, 1.0};
  const int cells = static_cast<int>(std::ceil(std::log(to_cell / from_cell) / std::log(max_growth) - 1e-9)) + 1;
  const double q = std::pow(to_cell / from_cell, 1.0 / (cells - 1));
  return {from_cell * (std::pow(q, cells) - 1.0) / (q - 1.0), cells, to_cell / from_cell};
}

GradedSegment uniform(double length_m, double cell_m) {
  return {length_m, std::max(1, static_cast<int>(std::ceil(length_m / cell_m - 1e-9))), 1.0};
}

GradedSegment reversed(GradedSegment s) {
  s.expansion = 1.0 / s.expansion;
  return s;
}

Status plan_mesh(BelowWavesPlan& w, double diameter, double axial_cell, MeshPreset preset) {
  const double lambda = w.wavelength_m, far = lambda / kCoarseCellsPerWavelength;
  const double core_cell = diameter / kCoarseCellsPerDiameter;
  const double half_block = 0.5 * kDiskBlockDiameters * diameter;
  // x: uniform far cells, a transition to the disk block's axial cell, the block, and back.
  const GradedSegment grow = transition(axial_cell, far, kGrowthAlong);
  const double upstream = kUpstreamWavelengths * lambda - half_block - grow.length_m;
  const double downstream = kOutletWavelengths * lambda - half_block - grow.length_m;
  if (upstream <= 0) return Status::invalid_argument("environment.regular: the wave is too short for the disk's block");
  w.x_min_m = -kUpstreamWavelengths * lambda;
  w.x_segments = {uniform(upstream, far), reversed(grow), uniform(2 * half_block, axial_cell), grow,
                  uniform(downstream, far)};
  // y: the core at D/8, the sides growing to ±2 D (symmetry planes).
  const double core = kCoreDiameters * diameter;
  const GradedSegment side = graded_segment((kHalfWidthDiameters - 0.5 * kCoreDiameters) * diameter, core_cell, kGrowthAcross);
  w.y_min_m = -kHalfWidthDiameters * diameter;
  w.y_segments = {reversed(side), uniform(core, core_cell), side};
  // z: one uniform band from below the disk's core to the crest band's top.
  const double dz = std::min(w.wave_height_m / kCoarseCellsPerWaveHeight, core_cell);
  const double band_low = std::min(-w.disk_depth_m - 0.5 * core, -w.wave_height_m);
  const double band_high = w.wave_height_m;
  w.z_min_m = -w.depth_m;
  w.z_segments = {reversed(graded_segment(w.depth_m + band_low, dz, kGrowthAlong)), uniform(band_high - band_low, dz),
                  graded_segment((kAirHeights - 1.0) * w.wave_height_m, dz, kGrowthAlong)};
  for (auto* segments : {&w.x_segments, &w.y_segments, &w.z_segments})
    for (GradedSegment& s : *segments) s.cells = refined(s.cells, preset);
  return Status::ok();
}

}  // namespace

long long BelowWavesPlan::cell_count() const {
  long long nx = 0, ny = 0, nz = 0;
  for (const auto& s : x_segments) nx += s.cells;
  for (const auto& s : y_segments) ny += s.cells;
  for (const auto& s : z_segments) nz += s.cells;
  return nx * ny * nz;
}

Result<OpenFoamCasePlan> plan_below_waves(const CaseModel& model, const OpenFoamRunOptions& options) {
  Refusals refusals;
  refuse_unsupported(model, refusals);
  OpenFoamCasePlan plan;
  plan.domain = OpenFoamDomainKind::kPropellerBelowWaves;
  BelowWavesPlan& w = plan.below_waves;
  if (refusals.lines.empty()) {
    const RegularWave& wave = *model.regular;
    w.wave_height_m = wave.height_m();
    w.wavelength_m = wave.wavelength_m();
    w.disk_depth_m = -model.spec.propeller().centre_z_m();
    const double tip = -w.disk_depth_m + 0.5 * model.geometry.diameter_m;
    if (tip > -0.5 * w.wave_height_m)
      refusals.add("propeller.centre_z_m", "the disk's tip at z = " + number_text(tip) +
                                               " m rises above the wave's trough at " +
                                               number_text(-0.5 * w.wave_height_m) + " m: the disk would load air");
  }
  if (!refusals.lines.empty()) {
    std::string message;
    for (const auto& line : refusals.lines) message += (message.empty() ? "" : "\n") + line;
    return Status::invalid_argument(message);
  }
  RETURN_IF_ERROR(plan_disk(model, options, plan));
  plan.disk_origin_m = {0.0, 0.0, -w.disk_depth_m};

  const v1::OpenFoamCase& of = model.spec.openfoam();
  w.wave_order = of.wave_theory() == v1::STOKES_I ? 1 : 2;
  if (of.wave_theory() == v1::STOKES_V)
    return Status::invalid_argument("openfoam.wave_theory: not supported by the openfoam backend (STOKES_V: "
                                    "PROPELLER_BELOW_WAVES's inlet is Stokes first or second order)");
  w.depth_m = of.has_tank_depth_m() ? of.tank_depth_m() : kDefaultDepthWavelengths * w.wavelength_m;
  w.current_mps = plan.inflow_mps;
  const double k = kTwoPi / w.wavelength_m;
  const double omega0 = std::sqrt(plan.gravity_mps2 * k * std::tanh(k * w.depth_m));
  w.intrinsic_period_s = kTwoPi / omega0;
  w.encounter_period_s = kTwoPi / (omega0 + k * w.current_mps);
  const v1::Numerics& n = model.spec.numerics();
  w.ramp_time_s = (n.has_wave_ramp_periods() ? n.wave_ramp_periods() : kDefaultRampPeriods) * w.encounter_period_s;
  w.sponge_start_m = kSpongeStartWavelengths * w.wavelength_m;
  w.sponge_rate_per_s = kTwoPi / w.encounter_period_s;
  const v1::ActuatorDiskParameters& a = model.spec.model().actuator_disk();
  const int axial_cells = a.has_axial_cells() ? a.axial_cells() : ActuatorDiskSettings{}.axial_cells;
  const double axial_cell = std::min(plan.diameter_m / kCoarseCellsPerDiameter, plan.thickness_m / axial_cells);
  RETURN_IF_ERROR(plan_mesh(w, plan.diameter_m, axial_cell, options.mesh));
  w.gauge_x_m = {-0.25 * w.wavelength_m, 0.0, 0.25 * w.wavelength_m};
  w.gauge_y_m = kGaugeOffsetDiameters * plan.diameter_m;

  plan.max_courant = of.has_max_courant() ? of.max_courant() : kDefaultMaxCourant;
  w.max_time_step_s = openfoam_plan::round_down_2_digits(w.encounter_period_s / kStepsPerEncounterPeriod);
  plan.time_step_s = w.max_time_step_s / 5.0;
  plan.end_time_s = model.duration_s;
  plan.activation_time_s = model.activation_time_s;
  plan.load_ramp_s = of.has_load_ramp_s() ? of.load_ramp_s() : 0.1 * (plan.end_time_s - plan.activation_time_s);
  // The window: after the wave has reached the disk at full height (the
  // ramp, the travel from the inlet at c_g + U_c, one period more).
  const double cg = 0.5 * omega0 / k * (1.0 + 2 * k * w.depth_m / std::sinh(2 * k * w.depth_m));
  plan.analysis_start_s = n.has_analysis_start_s()
                              ? n.analysis_start_s()
                              : std::max(w.ramp_time_s + kUpstreamWavelengths * w.wavelength_m / (cg + w.current_mps) +
                                             w.encounter_period_s,
                                         plan.activation_time_s + plan.load_ramp_s);
  if (plan.analysis_start_s + 2 * w.encounter_period_s > plan.end_time_s)
    return Status::invalid_argument("numerics.duration_s: " + number_text(plan.end_time_s) +
                                    " s ends before 2 encounter periods after the wave reaches the disk (run to at least " +
                                    number_text(plan.analysis_start_s + 2 * w.encounter_period_s) + " s)");
  if (plan.end_time_s / w.max_time_step_s > 5e6)
    return Status::invalid_argument("numerics.duration_s: more than 5e6 solver steps; the openfoam backend runs at most 5e6");
  plan.notes.push_back("openfoam PROPELLER_BELOW_WAVES: the disk alone below the wave, in a stream of " +
                       number_text(w.current_mps) + " m/s; no hull, so no wake field, no shielding of the wave by "
                       "the hull and no motions");
  return plan;
}

}  // namespace seaprop
