// CaseSpec → propeller part of the CaseModel: geometry, open-water curve,
// wake shape, model selection and speed governor.
#include <cmath>
#include <cstdio>

#include "engine/case/model_names.h"
#include "engine/common/constants.h"
#include "engine/propeller/bseries_open_water.h"
#include "engine/propeller/hull_boundary_layer_wake.h"
#include "engine/propeller/open_water_table.h"
#include "engine/seakeeping/case_hull_surface.h"
#include "engine/simulation/case_model_parts.h"

namespace seaprop::case_model_internal {
namespace {

Status build_open_water(const v1::CaseSpec& spec, CaseModel& model) {
  const v1::Propeller& p = spec.propeller();
  if (p.open_water().has_table()) {
    const auto& t = p.open_water().table();
    const auto policy = t.out_of_range() == v1::OUT_OF_RANGE_LINEAR ? OpenWaterTable::OutOfRange::kLinear
                                                                      : OpenWaterTable::OutOfRange::kError;
    auto curve = OpenWaterTable::create({t.advance_ratio().begin(), t.advance_ratio().end()},
                                        {t.kt().begin(), t.kt().end()}, {t.kq().begin(), t.kq().end()}, policy,
                                        "open-water table (" + std::to_string(t.advance_ratio_size()) + " points)");
    if (!curve.is_ok()) return curve.status();
    model.open_water = std::move(*curve);
    return Status::ok();
  }
  BSeriesParameters b;
  b.blade_count = p.blade_count();
  b.pitch_ratio = p.pitch_ratio();
  b.expanded_area_ratio = p.expanded_area_ratio();
  const auto& options = p.open_water().bseries();
  // The chord Reynolds number needs n: the fixed rate when given, else the
  // rate at J = 0.7 with the effective wake (a documented estimate).
  const double va = model.speed_mps * (1.0 - model.wake_fraction);
  const auto& speed = spec.operation().propeller_speed();
  double n = speed.has_fixed_rps() ? speed.fixed_rps() : speed.has_fixed_rpm() ? speed.fixed_rpm() / 60.0 : 0.0;
  if (n <= 0) n = va / (0.7 * p.diameter_m());
  auto rn = reynolds_number_075(p.diameter_m(), p.blade_count(), p.expanded_area_ratio(), n, va,
                                model.fluid.kinematic_viscosity_m2ps,
                                options.has_chord_075_m() ? std::optional<double>(options.chord_075_m()) : std::nullopt);
  if (!rn.is_ok()) return rn.status();
  const bool correct = options.has_reynolds_correction() ? options.reynolds_correction() : *rn > 2e6;
  if (correct && *rn > 2e6) {
    b.reynolds_number_075 = *rn;
    model.estimates.push_back({"propeller.open_water.bseries (Rn 0.75R)", *rn,
                               "chord Reynolds number at 0.75R for the Reynolds correction (n from the case, or J = 0.7)"});
  }
  ASSIGN_OR_RETURN(auto curve, BSeriesOpenWater::create(b));
  model.open_water = std::move(curve);
  return Status::ok();
}

void build_geometry(const v1::CaseSpec& spec, CaseModel& model) {
  const v1::Propeller& p = spec.propeller();
  PropellerGeometry& g = model.geometry;
  g.diameter_m = p.diameter_m();
  g.hub_diameter_ratio = p.hub_diameter_ratio();
  g.blade_count = p.blade_count();
  g.centre_body_m = Eigen::Vector3d(p.centre_x_m(), 0.0, p.centre_z_m());
  // Positive tilt: the thrust axis points down going forward.
  const double tilt = p.shaft_tilt_deg() * kPi / 180.0;
  g.axis_body = Eigen::Vector3d(std::cos(tilt), 0.0, -std::sin(tilt));
  g.up_body = Eigen::Vector3d(std::sin(tilt), 0.0, std::cos(tilt));
  g.rotation_sign = p.rotation() == v1::LEFT_HANDED ? -1 : 1;
}

// The hull-boundary-layer wake measures the disk's distances to the hull
// surface at rest; its thickness is reported as an estimate, with the
// flat-plate figure beside it.
Status build_hull_boundary_layer_wake(const v1::CaseSpec& spec, const SimulationOptions& options, CaseModel& model) {
  const v1::HullBoundaryLayerWake& w = spec.propeller().wake().hull_boundary_layer();
  const auto& surface = options.ship_response_context.hull_surface;
  if (!surface) return Status::internal("propeller.wake.hull_boundary_layer: the hull surface was not loaded");
  ASSIGN_OR_RETURN(TriangleMesh hull, hull_surface_at_rest(spec, *surface));
  HullBoundaryLayerWakeOptions wake_options;
  wake_options.mean_wake_fraction = model.wake_fraction;
  if (w.has_profile_exponent()) wake_options.profile_exponent = w.profile_exponent();
  const double nu = model.fluid.kinematic_viscosity_m2ps;
  const double flat_plate = flat_plate_boundary_layer_thickness_m(model.lpp_m, model.speed_mps, nu);
  wake_options.spreading_rate = flat_plate_boundary_layer_growth_rate(model.lpp_m, model.speed_mps, nu);
  ASSIGN_OR_RETURN(HullBoundaryLayerWake wake, hull_boundary_layer_wake(hull, model.geometry, wake_options));
  char rule[320];
  std::snprintf(rule, sizeof rule,
                "stern boundary-layer thickness for which the 1/%.3g-power profile's disk mean is w = %.4g "
                "(%.3g D; flat plate of length Lpp: %.4g m, growing at %.3g); hull %.4g..%.4g m from the disk",
                wake_options.profile_exponent, model.wake_fraction, wake.thickness_m / model.geometry.diameter_m,
                flat_plate, wake_options.spreading_rate, wake.nearest_hull_distance_m, wake.farthest_hull_distance_m);
  model.estimates.push_back({"propeller.wake.hull_boundary_layer (thickness_m)", wake.thickness_m, rule});
  model.wake_shape = std::move(wake.field);
  return Status::ok();
}

Status build_wake_shape(const v1::CaseSpec& spec, const SimulationOptions& options, CaseModel& model) {
  const v1::WakeField& w = spec.propeller().wake();
  if (w.has_single_screw()) {
    model.wake_shape = NominalWakeField::single_screw({w.single_screw().cosine_harmonics().begin(),
                                                       w.single_screw().cosine_harmonics().end()},
                                                      w.single_screw().has_radial_decay() ? w.single_screw().radial_decay() : 0.5);
  } else if (w.has_table()) {
    auto table = NominalWakeField::table({w.table().radius_ratio().begin(), w.table().radius_ratio().end()},
                                         {w.table().angle_deg().begin(), w.table().angle_deg().end()},
                                         {w.table().wake_fraction().begin(), w.table().wake_fraction().end()});
    if (table.is_ok()) model.wake_shape = std::move(*table);  // validated upstream
  } else if (hull_wake_applies(spec, model)) {
    return build_hull_boundary_layer_wake(spec, options, model);
  } else if (w.has_hull_boundary_layer()) {
    // At rest there is no boundary layer and no nominal wake to shape.
    model.wake_shape = NominalWakeField::uniform();
    model.warnings.push_back("propeller.wake.hull_boundary_layer: the ship is at rest, so there is no boundary "
                             "layer; the wake is uniform (and −U(1 − w) is zero anyway)");
  } else {
    model.wake_shape = NominalWakeField::uniform();
  }
  return Status::ok();
}

Status build_governor(const v1::CaseSpec& spec, CaseModel& model) {
  const auto& s = spec.operation().propeller_speed();
  using Mode = SpeedGovernor::Mode;
  if (s.has_fixed_rps()) {
    model.governor.set(Mode::kFixedRps, s.fixed_rps());
  } else if (s.has_fixed_rpm()) {
    model.governor.set(Mode::kFixedRps, s.fixed_rpm() / 60.0);
  } else if (s.has_constant_torque_nm()) {
    model.governor.set(Mode::kConstantTorque, s.constant_torque_nm());
  } else if (s.has_constant_power_w()) {
    model.governor.set(Mode::kConstantPower, s.constant_power_w());
  } else if (s.has_self_propulsion()) {
    model.self_propulsion = true;
    if (s.self_propulsion().has_tolerance()) model.self_propulsion_tolerance = s.self_propulsion().tolerance();
    model.governor.set(Mode::kThrustTarget, 0.0);  // target set every step from R(U)
  } else {
    return Status::invalid_argument("operation.propeller_speed: one of fixed_rps, fixed_rpm, self_propulsion, "
                                    "constant_torque_nm, constant_power_w is required");
  }
  return Status::ok();
}

}  // namespace

bool hull_wake_applies(const v1::CaseSpec& spec, const CaseModel& model) {
  return spec.propeller().wake().has_hull_boundary_layer() && model.speed_mps > 0;
}

Status build_propeller(const v1::CaseSpec& spec, const SimulationOptions& options, CaseModel& model) {
  build_geometry(spec, model);
  RETURN_IF_ERROR(build_wake_shape(spec, options, model));
  model.wave_inflow_in_wake = spec.propeller().wave_inflow() != v1::WAVE_INFLOW_UNDISTURBED;
  RETURN_IF_ERROR(build_open_water(spec, model));
  const auto kind = spec.model().kind();
  model.model_name = model_name(kind);
  model.activation_time_s = spec.model().activation_time_s();
  return build_governor(spec, model);
}

}  // namespace seaprop::case_model_internal
