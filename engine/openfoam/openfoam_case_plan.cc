#include "engine/openfoam/openfoam_case_plan.h"

#include <algorithm>
#include <cmath>

#include "engine/common/constants.h"
#include "engine/openfoam/number_text.h"
#include "engine/openfoam/plan_rules.h"
#include "engine/openfoam/below_waves_plan.h"
#include "engine/openfoam/wave_tank_plan.h"
#include "engine/propeller/actuator_disk.h"

namespace seaprop {
namespace {

using openfoam_plan::Refusals;
using openfoam_plan::refined;
using openfoam_plan::round_down_2_digits;

// The open-water box, in propeller diameters (the verified phase-1 set-up,
// openfoam/README.md): inlet 2 D ahead of the disk, outlet 6 D behind it,
// a 4 D × 4 D section with symmetry sides. The disk sits in a uniform block
// 1 D long whose cross-section core is 1.2 D wide.
constexpr double kUpstreamDiameters = 2.0;
constexpr double kDownstreamDiameters = 6.0;
constexpr double kHalfWidthDiameters = 2.0;
constexpr double kDiskBlockDiameters = 1.0;
constexpr double kCoreDiameters = 1.2;
// Coarse preset: D/12 across the core and along the disk block, finer along
// the axis where the disk's thickness over model.actuator_disk.axial_cells
// asks for it; the outer blocks grow by at most 25 % per cell.
constexpr double kCoarseCellsPerDiameter = 12.0;
constexpr double kMaxGrowth = 1.25;
constexpr double kDefaultMaxCourant = 1.0;
constexpr double kInletTurbulenceIntensity = 0.01;    // a towing tank's calm water
constexpr double kInletMixingLengthDiameters = 0.1;
constexpr double kBSeriesTableStep = 0.025;           // J spacing of a tabulated polynomial curve

void refuse_unsupported_operation(const v1::CaseSpec& spec, Refusals& r) {
  const v1::Operation& op = spec.operation();
  if (op.surge() == v1::SURGE_FREE) r.add("operation.surge", "SURGE_FREE: the open-water domain has no ship to accelerate");
  switch (op.propeller_speed().mode_case()) {
    case v1::PropellerSpeed::kFixedRps:
    case v1::PropellerSpeed::kFixedRpm:
      break;
    case v1::PropellerSpeed::kSelfPropulsion:
      r.add("operation.propeller_speed.self_propulsion", "no hull in the open-water domain: nothing to balance");
      break;
    case v1::PropellerSpeed::kConstantTorqueNm:
      r.add("operation.propeller_speed.constant_torque_nm", "the plugin's rpm modes are fixed and thrust");
      break;
    case v1::PropellerSpeed::kConstantPowerW:
      r.add("operation.propeller_speed.constant_power_w", "the plugin's rpm modes are fixed and thrust");
      break;
    case v1::PropellerSpeed::MODE_NOT_SET:
      break;  // validation has refused it already
  }
  if (op.has_head_wind_speed_mps() && op.head_wind_speed_mps() != 0)
    r.add("operation.head_wind_speed_mps", "no air phase in the open-water domain");
}

void refuse_unsupported_propeller(const v1::CaseSpec& spec, Refusals& r) {
  const v1::Propeller& p = spec.propeller();
  if (p.has_wake() && !p.wake().has_uniform())
    r.add("propeller.wake", "the open-water domain's inflow is uniform; a wake field needs the hull");
  if (p.has_shaft_tilt_deg() && p.shaft_tilt_deg() != 0)
    r.add("propeller.shaft_tilt_deg", "the open-water domain's disk axis is the stream's");
  const v1::PropulsionModel& m = spec.model();
  if (m.kind() == v1::MODEL_KIND_BLADE_RESOLVED)
    r.add("model.kind", "the blade-resolved model is not in the openfoam backend yet; use ACTUATOR_DISK");
  const v1::ActuatorDiskParameters& a = m.actuator_disk();
  const char* grid = "the disk's cells are the CFD mesh's: choose --mesh coarse|medium|fine";
  if (a.has_radial_cells()) r.add("model.actuator_disk.radial_cells", grid);
  if (a.has_circumferential_cells()) r.add("model.actuator_disk.circumferential_cells", grid);
}

void refuse_unsupported_environment(const v1::CaseSpec& spec, Refusals& r) {
  if (!spec.environment().has_calm())
    r.add("environment", "PROPELLER_OPEN_WATER is single phase: calm water only");
  if (spec.motions().mode() == v1::MOTIONS_STRIP_THEORY)
    r.add("motions.mode", "MOTIONS_STRIP_THEORY: the open-water domain has no hull to move");
  if (spec.numerics().has_angle_increment_deg())
    r.add("numerics.angle_increment_deg", "the blade-resolved model's step; the CFD's follows openfoam.max_courant");
  if (spec.numerics().has_output_rate_hz())
    r.add("numerics.output_rate_hz", "the plugin writes every solver step");
}

Refusals refusals_of(const v1::CaseSpec& spec) {
  Refusals r;
  if (spec.openfoam().domain() == v1::OPENFOAM_DOMAIN_UNSPECIFIED) {
    r.lines.push_back("openfoam.domain: required by the openfoam backend (PROPELLER_OPEN_WATER, WAVE_TANK or PROPELLER_BELOW_WAVES)");
    return r;
  }
  refuse_unsupported_operation(spec, r);
  refuse_unsupported_propeller(spec, r);
  refuse_unsupported_environment(spec, r);
  return r;
}

// The case's open-water data as the plugin's table: a table as given; a
// polynomial curve (B-series) sampled every kBSeriesTableStep in J, which
// the plugin's PCHIP then follows to well within the polynomial's accuracy.
Result<std::vector<OpenWaterRow>> open_water_rows(const CaseModel& model) {
  std::vector<OpenWaterRow> rows;
  const v1::OpenWaterSource& source = model.spec.propeller().open_water();
  if (source.has_table()) {
    const v1::OpenWaterTable& t = source.table();
    for (int i = 0; i < t.advance_ratio_size(); ++i) rows.push_back({t.advance_ratio(i), t.kt(i), t.kq(i)});
    return rows;
  }
  const double j_min = model.open_water->min_advance_ratio(), j_max = model.open_water->max_advance_ratio();
  const int intervals = std::max(3, static_cast<int>(std::ceil((j_max - j_min) / kBSeriesTableStep)));
  for (int i = 0; i <= intervals; ++i) {
    const double j = j_min + (j_max - j_min) * i / intervals;
    ASSIGN_OR_RETURN(OpenWaterPoint point, model.open_water->at(j));
    rows.push_back({j, point.kt, point.kq});
  }
  return rows;
}

const char* inflow_sampling_keyword(v1::DiskInflowSampling sampling) {
  switch (sampling) {
    case v1::CELL_CENTRES: return "cells";
    case v1::DISK_PLANE_FLUX: return "plane";
    default: return "flux";
  }
}

BoxMesh box_mesh(double diameter_m, double thickness_m, int axial_cells, MeshPreset preset) {
  const double d = diameter_m;
  const double core_cell = d / kCoarseCellsPerDiameter;
  const double axial_cell = std::min(core_cell, thickness_m / axial_cells);
  const double disk_block = kDiskBlockDiameters * d, core = kCoreDiameters * d;
  const double outer = (kHalfWidthDiameters - 0.5 * kCoreDiameters) * d;

  GradedSegment upstream = graded_segment((kUpstreamDiameters - 0.5 * kDiskBlockDiameters) * d, axial_cell, kMaxGrowth);
  upstream.expansion = 1.0 / upstream.expansion;  // fine end at the disk block
  const GradedSegment disk{disk_block, static_cast<int>(std::ceil(disk_block / axial_cell - 1e-9)), 1.0};
  const GradedSegment downstream =
      graded_segment((kDownstreamDiameters - 0.5 * kDiskBlockDiameters) * d, axial_cell, kMaxGrowth);
  GradedSegment side = graded_segment(outer, core_cell, kMaxGrowth);
  const GradedSegment middle{core, static_cast<int>(std::ceil(core / core_cell - 1e-9)), 1.0};
  GradedSegment side_low = side;
  side_low.expansion = 1.0 / side.expansion;

  BoxMesh box;
  box.x_min_m = -kUpstreamDiameters * d;
  box.x_segments = {upstream, disk, downstream};
  box.cross_min_m = -kHalfWidthDiameters * d;
  box.cross_segments = {side_low, middle, side};
  for (auto* segments : {&box.x_segments, &box.cross_segments})
    for (GradedSegment& s : *segments) s.cells = refined(s.cells, preset);
  box.smallest_cell_m = disk_block / box.x_segments[1].cells;
  return box;
}

// The slipstream's speed by momentum theory, at the imposed J's thrust: the
// time step keeps the Courant number at the disk below the bound for it.
double slipstream_speed_mps(const OpenFoamCasePlan& plan, double thrust_n) {
  const double area = kPi / 4.0 * (plan.diameter_m * plan.diameter_m - plan.hub_diameter_m * plan.hub_diameter_m);
  return std::sqrt(plan.inflow_mps * plan.inflow_mps + 2.0 * std::max(thrust_n, 0.0) / (plan.water_density_kgpm3 * area));
}

Status plan_time(const CaseModel& model, OpenFoamCasePlan& plan) {
  const v1::OpenFoamCase& of = model.spec.openfoam();
  plan.max_courant = of.has_max_courant() ? of.max_courant() : kDefaultMaxCourant;
  const double j = plan.inflow_mps / (plan.rps * plan.diameter_m);
  auto point_or = model.open_water->at(j);
  if (!point_or.is_ok())
    return Status::invalid_argument("operation: the imposed advance ratio V(1 - w)/(nD) = " + number_text(j) +
                                    " is outside the open-water data (" + point_or.status().message() + ")");
  const OpenWaterPoint point = *point_or;
  const double thrust = point.kt * plan.water_density_kgpm3 * std::pow(plan.rps, 2) * std::pow(plan.diameter_m, 4);
  plan.courant_velocity_mps = slipstream_speed_mps(plan, thrust);
  plan.time_step_s = model.spec.numerics().has_time_step_s()
                         ? model.spec.numerics().time_step_s()
                         : round_down_2_digits(plan.max_courant * plan.box.smallest_cell_m / plan.courant_velocity_mps);
  plan.end_time_s = model.duration_s;
  plan.activation_time_s = model.activation_time_s;
  plan.load_ramp_s = of.has_load_ramp_s() ? of.load_ramp_s() : 0.1 * (plan.end_time_s - plan.activation_time_s);
  // The window: the given start, else the second half of the run after the ramp
  // (the flow behind the disk takes that long to settle from the uniform start).
  const double loaded = plan.activation_time_s + plan.load_ramp_s;
  plan.analysis_start_s = model.spec.numerics().has_analysis_start_s() ? model.spec.numerics().analysis_start_s()
                                                                        : loaded + 0.5 * (plan.end_time_s - loaded);
  if (plan.end_time_s / plan.time_step_s > 5e6)
    return Status::invalid_argument("numerics.duration_s: " + number_text(plan.end_time_s / plan.time_step_s) +
                                    " solver steps of " + number_text(plan.time_step_s) +
                                    " s; the openfoam backend runs at most 5e6");
  return Status::ok();
}

void add_domain_notes(const CaseModel& model, OpenFoamCasePlan& plan) {
  plan.notes.push_back(
      "openfoam PROPELLER_OPEN_WATER: the disk alone in a uniform stream V(1 - w) = " +
      number_text(plan.inflow_mps) + " m/s; the hull, its resistance and the propeller's position on it are not in "
      "the CFD domain (the series has no resistance or motion channels)");
  if (model.spec.hull().interaction().has_thrust_deduction())
    plan.notes.push_back("hull.interaction.thrust_deduction is not used: no hull in the domain");
  if (model.spec.fluid().has_water_depth_m())
    plan.notes.push_back("fluid.water_depth_m is not used: the open-water box has symmetry planes, not a bottom");
}

}  // namespace

Status plan_disk(const CaseModel& model, const OpenFoamRunOptions& options, OpenFoamCasePlan& plan) {
  plan.case_name = model.spec.name();
  plan.mesh = options.mesh;
  plan.ranks = options.ranks;
  plan.plugin_path = options.plugin_path;
  plan.water_density_kgpm3 = model.fluid.water_density_kgpm3;
  plan.kinematic_viscosity_m2ps = model.fluid.kinematic_viscosity_m2ps;
  plan.gravity_mps2 = model.fluid.gravity_mps2;
  plan.ship_speed_mps = model.speed_mps;
  plan.inflow_mps = model.speed_mps * (1.0 - model.wake_fraction);
  plan.turbulence_intensity = kInletTurbulenceIntensity;
  plan.turbulence_length_m = kInletMixingLengthDiameters * model.geometry.diameter_m;

  plan.diameter_m = model.geometry.diameter_m;
  plan.hub_diameter_m = model.geometry.diameter_m * model.geometry.hub_diameter_ratio;
  const v1::ActuatorDiskParameters& a = model.spec.model().actuator_disk();
  const ActuatorDiskSettings defaults;
  plan.thickness_m = (a.has_thickness_over_diameter() ? a.thickness_over_diameter() : defaults.thickness_over_diameter) *
                     plan.diameter_m;
  plan.right_handed = model.geometry.rotation_sign > 0;
  plan.rps = model.governor.set_value();  // fixed rps: the refusals leave no other mode
  plan.suction_correction = !a.has_suction_correction() || a.suction_correction();
  plan.inflow_sampling = inflow_sampling_keyword(model.spec.openfoam().disk_inflow_sampling());
  if (a.has_max_corrector_iterations()) plan.max_corrector_iterations = a.max_corrector_iterations();
  if (a.has_corrector_tolerance()) plan.corrector_tolerance = a.corrector_tolerance();
  ASSIGN_OR_RETURN(plan.open_water, open_water_rows(model));
  plan.extrapolate_out_of_range = model.spec.propeller().open_water().table().out_of_range() == v1::OUT_OF_RANGE_LINEAR;
  plan.open_water_source = model.open_water->source();
  return Status::ok();
}

Result<MeshPreset> parse_mesh_preset(std::string_view name) {
  if (name == "coarse") return MeshPreset::kCoarse;
  if (name == "medium") return MeshPreset::kMedium;
  if (name == "fine") return MeshPreset::kFine;
  return Status::invalid_argument("--mesh: \"" + std::string(name) + "\" is not a preset (coarse, medium or fine)");
}

const char* mesh_preset_name(MeshPreset preset) {
  switch (preset) {
    case MeshPreset::kCoarse: return "coarse";
    case MeshPreset::kMedium: return "medium";
    case MeshPreset::kFine: return "fine";
  }
  return "coarse";
}

long long BoxMesh::cell_count() const {
  long long nx = 0, ny = 0;
  for (const auto& s : x_segments) nx += s.cells;
  for (const auto& s : cross_segments) ny += s.cells;
  return nx * ny * ny;
}

GradedSegment graded_segment(double length_m, double fine_cell_m, double max_growth) {
  if (length_m <= fine_cell_m) return {length_m, 1, 1.0};
  // Fewest cells: fine·(g^n − 1)/(g − 1) >= length at g = max_growth.
  const int cells = static_cast<int>(
      std::ceil(std::log(1.0 + length_m * (max_growth - 1.0) / fine_cell_m) / std::log(max_growth) - 1e-9));
  // The growth q in [1, max_growth] for which the n cells fill the length.
  auto filled = [&](double q) { return q == 1.0 ? fine_cell_m * cells : fine_cell_m * (std::pow(q, cells) - 1.0) / (q - 1.0); };
  double low = 1.0, high = max_growth;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (low + high);
    (filled(mid) < length_m ? low : high) = mid;
  }
  return {length_m, cells, std::pow(0.5 * (low + high), cells - 1)};
}

long long OpenFoamCasePlan::cell_count() const {
  switch (domain) {
    case OpenFoamDomainKind::kWaveTank: return wave_tank.cell_count();
    case OpenFoamDomainKind::kPropellerBelowWaves: return below_waves.cell_count();
    case OpenFoamDomainKind::kPropellerOpenWater: break;
  }
  return box.cell_count();
}

Result<OpenFoamCasePlan> plan_openfoam_case(const CaseModel& model, const OpenFoamRunOptions& options) {
  if (options.ranks < 1 || options.ranks > kMaxOpenFoamRanks)
    return Status::invalid_argument("--ranks: " + std::to_string(options.ranks) + " must be 1.." +
                                    std::to_string(kMaxOpenFoamRanks));
  if (model.spec.openfoam().domain() == v1::WAVE_TANK) return plan_wave_tank(model, options);
  if (model.spec.openfoam().domain() == v1::PROPELLER_BELOW_WAVES) return plan_below_waves(model, options);
  const Refusals refusals = refusals_of(model.spec);
  if (!refusals.lines.empty()) {
    std::string message;
    for (const auto& line : refusals.lines) message += (message.empty() ? "" : "\n") + line;
    return Status::invalid_argument(message);
  }
  OpenFoamCasePlan plan;
  RETURN_IF_ERROR(plan_disk(model, options, plan));
  const v1::ActuatorDiskParameters& a = model.spec.model().actuator_disk();
  const ActuatorDiskSettings defaults;
  plan.box = box_mesh(plan.diameter_m, plan.thickness_m, a.has_axial_cells() ? a.axial_cells() : defaults.axial_cells,
                      options.mesh);
  RETURN_IF_ERROR(plan_time(model, plan));
  add_domain_notes(model, plan);
  return plan;
}

}  // namespace seaprop
