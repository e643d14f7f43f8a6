#include "engine/case/case_validation.h"

#include <google/protobuf/descriptor.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <tuple>

#include "engine/case/case_ranges.h"
#include "engine/case/case_validation_parts.h"
#include "engine/case/rule_checker.h"

namespace seaprop {

using case_validation::CaseContext;
using case_validation::check_derived;
using case_validation::check_motions;
using case_validation::check_scale_ratio;
using case_validation::kDefaultGravityMps2;
using namespace case_ranges;

namespace {

void check_fluid(RuleChecker& c, const v1::Fluid& f, CaseContext* ctx) {
  const std::string p = "fluid";
  if (f.has_water_density_kgpm3()) c.within(p + ".water_density_kgpm3", f.water_density_kgpm3(), 900, 1100);
  if (f.has_kinematic_viscosity_m2ps()) {
    c.within(p + ".kinematic_viscosity_m2ps", f.kinematic_viscosity_m2ps(), 5e-7, 2e-6);
  }
  if (f.has_gravity_mps2() && c.within(p + ".gravity_mps2", f.gravity_mps2(), 9.7, 9.9)) {
    ctx->gravity_mps2 = f.gravity_mps2();
  }
  if (f.has_air_density_kgpm3()) c.within(p + ".air_density_kgpm3", f.air_density_kgpm3(), 0.5, 2.0);
  if (f.has_water_depth_m() && c.positive_at_most(p + ".water_depth_m", f.water_depth_m(), kMaxCoordinateM) && ctx->max_draught_m > 0) {
    c.greater_than(p + ".water_depth_m", f.water_depth_m(), ctx->max_draught_m, "the largest draught");
  }
}

void check_resistance_table(RuleChecker& c, const std::string& p, const v1::ResistanceTable& t) {
  c.axis(p + ".speed_mps", t.speed_mps(), 2, Bound::open(0.0), Bound::closed(kMaxSpeedMps));
  c.same_length(p + ".resistance_n", t.resistance_n().size(), "speed_mps", t.speed_mps().size());
  c.each_positive_at_most(p + ".resistance_n", t.resistance_n(), kMaxResistanceN);
  if (t.has_scale_ratio()) check_scale_ratio(c, p + ".scale_ratio", t.scale_ratio());
  if (t.has_form_factor()) c.within(p + ".form_factor", t.form_factor(), 0.0, 1.0);
  if (t.has_kinematic_viscosity_m2ps()) {
    c.within(p + ".kinematic_viscosity_m2ps", t.kinematic_viscosity_m2ps(), 5e-7, 2e-6);
  }
  if (t.has_water_density_kgpm3()) c.within(p + ".water_density_kgpm3", t.water_density_kgpm3(), 900, 1100);
  if (t.has_wetted_surface_m2()) c.positive_at_most(p + ".wetted_surface_m2", t.wetted_surface_m2(), kMaxAreaM2);
}

void check_resistance(RuleChecker& c, const v1::Hull& h) {
  const std::string p = "hull.resistance";
  if (!h.has_resistance()) return c.missing(p, "is required (one of table, ittc57, holtrop)");
  const v1::ResistanceSource& r = h.resistance();
  if (!c.oneof_set(p, r, "source")) return;
  if (r.has_table()) check_resistance_table(c, p + ".table", r.table());
  if (r.has_ittc57()) {
    const v1::Ittc57Resistance& i = r.ittc57();
    c.within(p + ".ittc57.form_factor", i.form_factor(), 0.0, 1.0);
    if (i.has_wave_resistance_coefficient()) {
      c.within(p + ".ittc57.wave_resistance_coefficient", i.wave_resistance_coefficient(), 0.0, 0.01);
    }
    if (i.has_correlation_allowance()) {
      c.within(p + ".ittc57.correlation_allowance", i.correlation_allowance(), -0.002, 0.002);
    }
  }
  if (r.has_holtrop() && r.holtrop().has_variant() && r.holtrop().variant() != "1984" &&
      r.holtrop().variant() != "1982") {
    c.fail(p + ".holtrop.variant", "'" + r.holtrop().variant() + "'", "must be \"1984\" or \"1982\"");
  }
}

void check_interaction_and_air(RuleChecker& c, const v1::Hull& h) {
  if (h.has_interaction()) {
    const v1::HullPropellerInteraction& i = h.interaction();
    const std::string p = "hull.interaction";
    if (i.has_wake_fraction()) c.within(p + ".wake_fraction", i.wake_fraction(), 0.0, 0.7);
    if (i.has_thrust_deduction()) c.within(p + ".thrust_deduction", i.thrust_deduction(), 0.0, 0.5);
    if (i.has_relative_rotative_efficiency()) {
      c.within(p + ".relative_rotative_efficiency", i.relative_rotative_efficiency(), 0.8, 1.2);
    }
  }
  if (h.has_superstructure()) {
    const v1::Superstructure& s = h.superstructure();
    if (s.has_frontal_area_m2()) c.within("hull.superstructure.frontal_area_m2", s.frontal_area_m2(), 0.0, kMaxAreaM2);
    if (s.has_drag_coefficient()) c.within("hull.superstructure.drag_coefficient", s.drag_coefficient(), 0.0, 2.0);
  }
}

// Main dimensions and form coefficients.
void check_hull_form(RuleChecker& c, const v1::Hull& h, CaseContext* ctx) {
  const std::string p = "hull";
  if (c.within(p + ".lpp_m", h.lpp_m(), kMinLengthM, kMaxLengthM)) ctx->lpp_m = h.lpp_m();
  if (h.has_lwl_m()) c.within(p + ".lwl_m", h.lwl_m(), kMinLengthM, kMaxLengthM);
  if (c.positive(p + ".beam_m", h.beam_m()) && ctx->lpp_m > 0) {
    c.less_than(p + ".beam_m", h.beam_m(), ctx->lpp_m, "lpp_m");
  }
  for (const auto& [name, t] : {std::pair{"draught_aft_m", h.draught_aft_m()}, {"draught_fore_m", h.draught_fore_m()}}) {
    if (!c.positive(p + "." + name, t)) continue;
    ctx->max_draught_m = std::max(ctx->max_draught_m, t);
    if (h.beam_m() > 0) c.less_than(p + "." + name, t, 2.0 * h.beam_m(), "2 × beam_m");
  }
  if (h.has_displacement_volume_m3()) c.positive_at_most(p + ".displacement_volume_m3", h.displacement_volume_m3(), kMaxVolumeM3);
  if (h.has_mass_kg()) c.positive_at_most(p + ".mass_kg", h.mass_kg(), kMaxMassKg);
  c.within(p + ".block_coefficient", h.block_coefficient(), 0.3, 0.95);
  if (h.has_midship_coefficient()) c.within(p + ".midship_coefficient", h.midship_coefficient(), 0.5, 1.0);
  if (h.has_waterplane_coefficient() && c.within(p + ".waterplane_coefficient", h.waterplane_coefficient(), 0.3, 1.0)) {
    c.at_least(p + ".waterplane_coefficient", h.waterplane_coefficient(), h.block_coefficient(), "block_coefficient");
  }
  if (h.has_lcb_percent_lpp()) c.within(p + ".lcb_percent_lpp", h.lcb_percent_lpp(), -10.0, 10.0);
  if (h.has_wetted_surface_m2()) c.positive_at_most(p + ".wetted_surface_m2", h.wetted_surface_m2(), kMaxAreaM2);
  check_scale_ratio(c, p + ".scale_ratio", h.scale_ratio());
}

// Appendages, bulb, transom, mass distribution.
void check_hull_details(RuleChecker& c, const v1::Hull& h, const CaseContext& ctx) {
  const std::string p = "hull";
  if (h.has_bulb_transverse_area_m2()) c.within(p + ".bulb_transverse_area_m2", h.bulb_transverse_area_m2(), 0.0, kMaxAreaM2);
  if (h.has_bulb_centre_height_m() && c.at_least(p + ".bulb_centre_height_m", h.bulb_centre_height_m(), 0.0) &&
      h.draught_fore_m() > 0) {
    c.less_than(p + ".bulb_centre_height_m", h.bulb_centre_height_m(), h.draught_fore_m(), "draught_fore_m");
  }
  if (h.has_transom_area_m2()) c.within(p + ".transom_area_m2", h.transom_area_m2(), 0.0, kMaxAreaM2);
  if (h.has_stern_shape_coefficient()) c.within(p + ".stern_shape_coefficient", h.stern_shape_coefficient(), -25, 10);
  if (h.has_appendage_area_m2()) c.within(p + ".appendage_area_m2", h.appendage_area_m2(), 0.0, kMaxAreaM2);
  if (h.has_appendage_form_factor()) c.within(p + ".appendage_form_factor", h.appendage_form_factor(), 1.0, 3.0);
  if (h.has_lcg_m() && ctx.lpp_m > 0) c.within(p + ".lcg_m", h.lcg_m(), 0.0, ctx.lpp_m, RangeNote::named("0..lpp_m"));
  if (h.has_vcg_m() && c.positive(p + ".vcg_m", h.vcg_m()) && ctx.lpp_m > 0) c.less_than(p + ".vcg_m", h.vcg_m(), ctx.lpp_m, "lpp_m");
  if (h.has_radius_of_gyration_pitch_m() && c.positive(p + ".radius_of_gyration_pitch_m", h.radius_of_gyration_pitch_m()) &&
      ctx.lpp_m > 0) {
    c.less_than(p + ".radius_of_gyration_pitch_m", h.radius_of_gyration_pitch_m(), ctx.lpp_m, "lpp_m");
  }
  if (h.has_surge_added_mass_fraction()) {
    c.within(p + ".surge_added_mass_fraction", h.surge_added_mass_fraction(), 0.0, 1.0);
  }
}

void check_hull(RuleChecker& c, const v1::CaseSpec& spec, CaseContext* ctx) {
  if (!spec.has_hull()) return c.missing("hull", "is required");
  check_hull_form(c, spec.hull(), ctx);
  check_hull_details(c, spec.hull(), *ctx);
  check_resistance(c, spec.hull());
  check_interaction_and_air(c, spec.hull());
}

void check_open_water_table(RuleChecker& c, const std::string& p, const v1::OpenWaterTable& t) {
  c.axis(p + ".advance_ratio", t.advance_ratio(), 4, Bound::closed(0.0), Bound::closed(2.0));
  c.same_length(p + ".kt", t.kt().size(), "advance_ratio", t.advance_ratio().size());
  c.same_length(p + ".kq", t.kq().size(), "advance_ratio", t.advance_ratio().size());
  c.each_within(p + ".kt", t.kt(), -kMaxAbsKt, kMaxAbsKt);
  c.each_within(p + ".kq", t.kq(), -kMaxAbsKq, kMaxAbsKq);
}

// Oosterveld & van Oossanen (1975): the polynomials' range of validity.
void check_bseries(RuleChecker& c, const v1::Propeller& prop) {
  const std::string rule = "for the B-series open-water source";
  c.within("propeller.blade_count", prop.blade_count(), 2, 7, RangeNote::because(rule));
  if (!prop.has_pitch_ratio()) c.missing("propeller.pitch_ratio", "is required " + rule);
  else c.within("propeller.pitch_ratio", prop.pitch_ratio(), 0.5, 1.4, RangeNote::because(rule));
  if (!prop.has_expanded_area_ratio()) c.missing("propeller.expanded_area_ratio", "is required " + rule);
  else c.within("propeller.expanded_area_ratio", prop.expanded_area_ratio(), 0.3, 1.05, RangeNote::because(rule));
  const v1::BSeriesOpenWater& b = prop.open_water().bseries();
  if (b.has_chord_075_m()) c.positive_at_most("propeller.open_water.bseries.chord_075_m", b.chord_075_m(), kMaxChordM);
}

void check_wake(RuleChecker& c, const v1::CaseSpec& spec, const CaseContext& ctx) {
  const v1::WakeField& w = spec.propeller().wake();
  const std::string p = "propeller.wake";
  if (w.has_hull_boundary_layer()) {
    const v1::HullBoundaryLayerWake& b = w.hull_boundary_layer();
    if (b.has_profile_exponent()) c.within(p + ".hull_boundary_layer.profile_exponent", b.profile_exponent(), 4.0, 12.0);
    const v1::HullGeometry& g = spec.motions().geometry();
    if (!g.has_stl() && !g.has_offsets()) {
      c.fail(p + ".hull_boundary_layer", "no hull surface",
             "needs motions.geometry.stl or motions.geometry.offsets (the distances are measured to it)");
    }
    const v1::HullPropellerInteraction& i = spec.hull().interaction();
    if (i.has_wake_fraction() && !(i.wake_fraction() > 0)) {
      c.fail(p + ".hull_boundary_layer", "hull.interaction.wake_fraction " + std::to_string(i.wake_fraction()),
             "needs a wake fraction > 0 (the layer's thickness is solved for it)");
    }
  }
  if (w.has_single_screw()) {
    const v1::SingleScrewWake& s = w.single_screw();
    c.max_size(p + ".single_screw.cosine_harmonics", s.cosine_harmonics().size(), 12);
    c.each_within(p + ".single_screw.cosine_harmonics", s.cosine_harmonics(), -1.0, 1.0);
    if (s.has_radial_decay()) c.within(p + ".single_screw.radial_decay", s.radial_decay(), 0.0, 3.0);
  }
  if (w.has_table()) {
    const v1::WakeTable& t = w.table();
    const double hub = ctx.hub_ratio > 0 ? ctx.hub_ratio : 0.0;
    c.axis(p + ".table.radius_ratio", t.radius_ratio(), 2, Bound::closed(hub), Bound::closed(1.0));
    c.axis(p + ".table.angle_deg", t.angle_deg(), 2, Bound::closed(0.0), Bound::open(360.0));
    const long cells = static_cast<long>(t.radius_ratio().size()) * t.angle_deg().size();
    if (t.wake_fraction().size() != cells) {
      c.fail(p + ".table.wake_fraction", std::to_string(t.wake_fraction().size()) + " values",
             "must have radius_ratio × angle_deg = " + std::to_string(cells) + " values");
    }
    c.each_within(p + ".table.wake_fraction", t.wake_fraction(), -0.5, 1.0);
  }
}

void check_propeller(RuleChecker& c, const v1::CaseSpec& spec, CaseContext* ctx) {
  if (!spec.has_propeller()) return c.missing("propeller", "is required");
  const v1::Propeller& prop = spec.propeller();
  const std::string p = "propeller";
  c.positive_at_most(p + ".diameter_m", prop.diameter_m(), kMaxDiameterM);
  c.within(p + ".blade_count", prop.blade_count(), 2, 8);
  if (c.within(p + ".hub_diameter_ratio", prop.hub_diameter_ratio(), 0.05, 0.4)) ctx->hub_ratio = prop.hub_diameter_ratio();
  if (prop.has_pitch_ratio()) c.within(p + ".pitch_ratio", prop.pitch_ratio(), 0.4, 1.6);
  if (prop.has_expanded_area_ratio()) c.within(p + ".expanded_area_ratio", prop.expanded_area_ratio(), 0.2, 1.2);
  if (ctx->lpp_m > 0) {
    c.within(p + ".centre_x_m", prop.centre_x_m(), -0.1 * ctx->lpp_m, 0.2 * ctx->lpp_m,
             RangeNote::named("(-0.1 lpp_m, 0.2 lpp_m)", /*open=*/true));
  }
  if (std::isfinite(prop.centre_z_m()) && !(prop.centre_z_m() < 0.0)) {
    c.fail(p + ".centre_z_m", format_number(prop.centre_z_m()), "must be < 0 (below the calm waterline)");
  }
  if (ctx->lpp_m > 0) c.greater_than(p + ".centre_z_m", prop.centre_z_m(), -ctx->lpp_m, "-lpp_m");
  if (prop.has_shaft_tilt_deg()) c.within(p + ".shaft_tilt_deg", prop.shaft_tilt_deg(), -10.0, 10.0);
  if (!prop.has_open_water()) {
    c.missing(p + ".open_water", "is required (one of table, bseries)");
  } else if (c.oneof_set(p + ".open_water", prop.open_water(), "source")) {
    if (prop.open_water().has_table()) check_open_water_table(c, p + ".open_water.table", prop.open_water().table());
    if (prop.open_water().has_bseries()) check_bseries(c, prop);
  }
  if (prop.has_wake()) check_wake(c, spec, *ctx);
}

void check_model(RuleChecker& c, const v1::CaseSpec& spec, const CaseContext& ctx) {
  if (!spec.has_model()) return;  // actuator disk with defaults
  const v1::PropulsionModel& m = spec.model();
  if (m.has_activation_time_s() && c.at_least("model.activation_time_s", m.activation_time_s(), 0.0) &&
      ctx.duration_s > 0) {
    c.less_than("model.activation_time_s", m.activation_time_s(), ctx.duration_s, "numerics.duration_s");
  }
  if (m.has_blade_resolved()) {
    const v1::BladeResolvedParameters& b = m.blade_resolved();
    const std::string q = "model.blade_resolved";
    if (b.has_strips_per_blade()) c.within(q + ".strips_per_blade", b.strips_per_blade(), 2, 200);
    if (b.has_unsteady_lag_chords()) c.within(q + ".unsteady_lag_chords", b.unsteady_lag_chords(), 0.0, 20.0);
    if (b.has_chord_075_m()) c.positive_at_most(q + ".chord_075_m", b.chord_075_m(), kMaxChordM);
    if (b.pitch_deviation_size() > std::max(spec.propeller().blade_count(), 1))
      c.fail(q + ".pitch_deviation", std::to_string(b.pitch_deviation_size()) + " values",
            "must have at most propeller.blade_count values");
    c.each_within(q + ".pitch_deviation", b.pitch_deviation(), -0.1, 0.1);
  }
  if (!m.has_actuator_disk()) return;
  const v1::ActuatorDiskParameters& a = m.actuator_disk();
  const std::string p = "model.actuator_disk";
  if (a.has_radial_cells()) c.within(p + ".radial_cells", a.radial_cells(), 2, 200);
  if (a.has_circumferential_cells()) c.within(p + ".circumferential_cells", a.circumferential_cells(), 4, 720);
  if (a.has_axial_cells()) c.within(p + ".axial_cells", a.axial_cells(), 1, 20);
  if (a.has_thickness_over_diameter()) c.within(p + ".thickness_over_diameter", a.thickness_over_diameter(), 0.001, 0.5);
  if (a.has_max_corrector_iterations()) c.within(p + ".max_corrector_iterations", a.max_corrector_iterations(), 1, 1000);
  if (a.has_corrector_tolerance()) c.within(p + ".corrector_tolerance", a.corrector_tolerance(), 1e-15, 1e-2);
}

void check_propeller_speed(RuleChecker& c, const v1::Operation& op, CaseContext* ctx) {
  const std::string p = "operation.propeller_speed";
  if (!op.has_propeller_speed()) {
    return c.missing(p, "is required (one of fixed_rps, fixed_rpm, self_propulsion, constant_torque_nm, "
                        "constant_power_w)");
  }
  const v1::PropellerSpeed& s = op.propeller_speed();
  if (!c.oneof_set(p, s, "mode")) return;
  if (s.has_fixed_rps() && c.positive_at_most(p + ".fixed_rps", s.fixed_rps(), kMaxRps)) ctx->rps = s.fixed_rps();
  if (s.has_fixed_rpm() && c.positive_at_most(p + ".fixed_rpm", s.fixed_rpm(), 60.0 * kMaxRps)) ctx->rps = s.fixed_rpm() / 60.0;
  if (s.has_constant_torque_nm()) c.positive_at_most(p + ".constant_torque_nm", s.constant_torque_nm(), kMaxTorqueNm);
  if (s.has_constant_power_w()) c.positive_at_most(p + ".constant_power_w", s.constant_power_w(), kMaxPowerW);
  if (s.has_self_propulsion()) {
    const v1::SelfPropulsionSearch& sp = s.self_propulsion();
    if (sp.has_initial_rps()) c.positive_at_most(p + ".self_propulsion.initial_rps", sp.initial_rps(), kMaxRps);
    if (sp.has_tolerance() && c.positive(p + ".self_propulsion.tolerance", sp.tolerance())) {
      c.within(p + ".self_propulsion.tolerance", sp.tolerance(), 0.0, 0.01);
    }
  }
}

void check_operation(RuleChecker& c, const v1::CaseSpec& spec, CaseContext* ctx) {
  if (!spec.has_operation()) return c.missing("operation", "is required");
  const v1::Operation& op = spec.operation();
  if (c.oneof_set("operation", op, "speed")) {
    // 0 is allowed: zero-speed motions and bollard pull (docs/engine.md §10);
    // check_zero_speed() refuses the models that are undefined there.
    if (op.has_speed_mps()) c.within("operation.speed_mps", op.speed_mps(), 0.0, kMaxSpeedMps);
    if (op.has_speed_kn()) c.within("operation.speed_kn", op.speed_kn(), 0.0, kMaxSpeedKn);
    if (op.has_froude_number()) c.within("operation.froude_number", op.froude_number(), 0.0, 1.0);
  }
  check_propeller_speed(c, op, ctx);
  if (op.has_head_wind_speed_mps()) c.within("operation.head_wind_speed_mps", op.head_wind_speed_mps(), -100, 100);
  if (op.surge_balance() != v1::SURGE_BALANCE_UNSPECIFIED && op.surge() != v1::SURGE_FREE)
    c.fail("operation.surge_balance", v1::SurgeBalance_Name(op.surge_balance()),
           "applies to operation.surge: SURGE_FREE only (a fixed-speed run needs no balance)");
}

// Wavelength of a regular wave when it can be known without the dispersion
// solver: given, via λ/Lpp, or deep-water λ = g T² / (2π) from the period
// (an upper bound on the finite-depth wavelength, so the steepness check
// below never rejects a wave that is in fact gentle enough).
double regular_wavelength_m(const v1::RegularWave& w, const CaseContext& ctx) {
  if (w.has_wavelength_m()) return w.wavelength_m();
  if (w.has_wavelength_over_lpp()) return w.wavelength_over_lpp() * ctx.lpp_m;
  if (w.has_period_s()) return ctx.gravity_mps2 * w.period_s() * w.period_s() / (2.0 * std::numbers::pi);
  return 0.0;
}

void check_regular_wave(RuleChecker& c, const v1::RegularWave& w, const CaseContext& ctx) {
  const std::string p = "environment.regular";
  const bool height_ok = c.positive_at_most(p + ".height_m", w.height_m(), kMaxWaveHeightM);
  if (!c.oneof_set(p, w, "length")) return;
  bool length_ok = false;
  if (w.has_period_s()) length_ok = c.positive_at_most(p + ".period_s", w.period_s(), kMaxWavePeriodS);
  if (w.has_wavelength_m()) length_ok = c.positive_at_most(p + ".wavelength_m", w.wavelength_m(), kMaxWavelengthM);
  if (w.has_wavelength_over_lpp())
    length_ok = c.positive_at_most(p + ".wavelength_over_lpp", w.wavelength_over_lpp(), kMaxWavelengthOverLpp);
  const double lambda_m = regular_wavelength_m(w, ctx);
  // Michell (1893): a deep-water wave breaks at H/λ ≈ 0.142 ≈ 1/7.
  if (height_ok && length_ok && lambda_m > 0 && !(w.height_m() / lambda_m < 1.0 / 7.0)) {
    c.fail(p + ".height_m", format_number(w.height_m()) + " (H/λ = " + format_number(w.height_m() / lambda_m) + ")",
           "wave steepness H/λ must be < 1/7 (breaking limit; λ = " + format_number(lambda_m) + " m)");
  }
}

// A significant height and a period of a spectrum, within case_ranges.h.
void check_height_and_period(RuleChecker& c, const std::string& p, double height_m, const char* period_name,
                             double period_s) {
  c.positive_at_most(p + ".significant_height_m", height_m, kMaxWaveHeightM);
  c.positive_at_most(p + "." + period_name, period_s, kMaxWavePeriodS);
}

void check_spectrum(RuleChecker& c, const v1::WaveSpectrum& s) {
  const std::string p = "environment.irregular.spectrum";
  if (!c.oneof_set(p, s, "kind")) return;
  if (s.has_pierson_moskowitz_thesis()) {
    const v1::PiersonMoskowitzThesis& m = s.pierson_moskowitz_thesis();
    const std::string q = p + ".pierson_moskowitz_thesis";
    check_height_and_period(c, q, m.significant_height_m(), "zero_crossing_period_s", m.zero_crossing_period_s());
    if (m.has_wind_speed_mps()) c.positive_at_most(q + ".wind_speed_mps", m.wind_speed_mps(), kMaxWindSpeedMps);
  }
  if (s.has_pierson_moskowitz()) {
    const v1::PiersonMoskowitz& m = s.pierson_moskowitz();
    const std::string q = p + ".pierson_moskowitz";
    c.positive_at_most(q + ".significant_height_m", m.significant_height_m(), kMaxWaveHeightM);
    if (c.oneof_set(q, m, "period")) {
      if (m.has_zero_crossing_period_s())
        c.positive_at_most(q + ".zero_crossing_period_s", m.zero_crossing_period_s(), kMaxWavePeriodS);
      if (m.has_peak_period_s()) c.positive_at_most(q + ".peak_period_s", m.peak_period_s(), kMaxWavePeriodS);
      if (m.has_mean_period_s()) c.positive_at_most(q + ".mean_period_s", m.mean_period_s(), kMaxWavePeriodS);
    }
  }
  if (s.has_jonswap()) {
    c.positive_at_most(p + ".jonswap.significant_height_m", s.jonswap().significant_height_m(), kMaxWaveHeightM);
    const v1::Jonswap& j = s.jonswap();
    if (c.oneof_set(p + ".jonswap", j, "period")) {
      if (j.has_peak_period_s()) c.positive_at_most(p + ".jonswap.peak_period_s", j.peak_period_s(), kMaxWavePeriodS);
      if (j.has_zero_crossing_period_s())
        c.positive_at_most(p + ".jonswap.zero_crossing_period_s", j.zero_crossing_period_s(), kMaxWavePeriodS);
      if (j.has_mean_period_s()) c.positive_at_most(p + ".jonswap.mean_period_s", j.mean_period_s(), kMaxWavePeriodS);
    }
    if (s.jonswap().has_gamma()) c.within(p + ".jonswap.gamma", s.jonswap().gamma(), 1.0, 10.0);
  }
  if (s.has_table()) {
    c.axis(p + ".table.omega_radps", s.table().omega_radps(), 3, Bound::open(0.0), Bound::closed(kMaxOmegaRadps));
    c.same_length(p + ".table.density_m2s", s.table().density_m2s().size(), "omega_radps",
                  s.table().omega_radps().size());
    c.each_within(p + ".table.density_m2s", s.table().density_m2s(), 0.0, kMaxSpectralDensityM2s);
  }
}

void check_irregular_sea(RuleChecker& c, const v1::IrregularSea& sea) {
  const std::string p = "environment.irregular";
  if (!sea.has_spectrum()) c.missing(p + ".spectrum", "is required");
  else check_spectrum(c, sea.spectrum());
  c.within(p + ".component_count", sea.component_count(), 1, kMaxWaveComponents);
  const bool min_ok =
      sea.has_omega_min_radps() && c.positive_at_most(p + ".omega_min_radps", sea.omega_min_radps(), kMaxOmegaRadps);
  if (sea.has_omega_max_radps() && c.positive_at_most(p + ".omega_max_radps", sea.omega_max_radps(), kMaxOmegaRadps) &&
      min_ok) {
    c.greater_than(p + ".omega_max_radps", sea.omega_max_radps(), sea.omega_min_radps(), "omega_min_radps");
  }
}

void check_environment(RuleChecker& c, const v1::CaseSpec& spec, const CaseContext& ctx) {
  if (!spec.has_environment()) return c.missing("environment", "is required (one of calm, regular, irregular)");
  const v1::Environment& env = spec.environment();
  if (c.oneof_set("environment", env, "sea")) {
    if (env.has_regular()) check_regular_wave(c, env.regular(), ctx);
    if (env.has_irregular()) check_irregular_sea(c, env.irregular());
  }
  if (env.has_heading_deg() && std::isfinite(env.heading_deg()) && env.heading_deg() != 180.0) {
    c.fail("environment.heading_deg", format_number(env.heading_deg()), "only head seas (180) are supported");
  }
}

// duration / Δt steps, bounded so that a run's cost and output stay finite.
void check_step_count(RuleChecker& c, const std::string& path, double duration_s, double dt_s) {
  const double steps = duration_s / dt_s;
  if (steps > kMaxTimeSteps) {
    c.fail(path, format_number(dt_s) + " s (" + format_number(std::ceil(steps)) + " steps)",
           "duration_s / time step must be at most " + format_number(kMaxTimeSteps) + " steps");
  }
}

void check_numerics(RuleChecker& c, const v1::CaseSpec& spec, const CaseContext& ctx) {
  if (!spec.has_numerics()) return c.missing("numerics", "is required (at least duration_s)");
  const v1::Numerics& n = spec.numerics();
  const std::string p = "numerics";
  const bool duration_ok = c.positive(p + ".duration_s", n.duration_s()) &&
                           c.at_most(p + ".duration_s", n.duration_s(), kMaxDurationS);
  double dt_s = 0.0;
  if (n.has_time_step_s() && c.positive(p + ".time_step_s", n.time_step_s()) && duration_ok &&
      c.less_than(p + ".time_step_s", n.time_step_s(), n.duration_s(), "duration_s")) {
    dt_s = n.time_step_s();
    check_step_count(c, p + ".time_step_s", n.duration_s(), dt_s);
  }
  if (n.has_angle_increment_deg() && c.within(p + ".angle_increment_deg", n.angle_increment_deg(), 0.1, 10.0) &&
      duration_ok && ctx.rps > 0 && !n.has_time_step_s()) {
    dt_s = n.angle_increment_deg() / (360.0 * ctx.rps);  // Δt = Δθ / (2π n), docs/engine.md §5.4
    check_step_count(c, p + ".angle_increment_deg", n.duration_s(), dt_s);
  }
  for (const auto& [name, has, t] : {std::tuple{"calm_run_in_s", n.has_calm_run_in_s(), n.calm_run_in_s()},
                                     std::tuple{"analysis_start_s", n.has_analysis_start_s(), n.analysis_start_s()}}) {
    if (has && c.at_least(p + "." + name, t, 0.0) && duration_ok) {
      c.less_than(p + "." + name, t, n.duration_s(), "duration_s");
    }
  }
  if (n.has_wave_ramp_periods()) c.within(p + ".wave_ramp_periods", n.wave_ramp_periods(), 0.0, 100.0);
  if (n.has_output_rate_hz() && c.positive_at_most(p + ".output_rate_hz", n.output_rate_hz(), kMaxOutputRateHz) &&
      dt_s > 0) {
    c.at_most(p + ".output_rate_hz", n.output_rate_hz(), 1.0 / dt_s, "1 / time step");
  }
}

// Ranges only; whether the openfoam backend can run the case is its own check
// (engine/openfoam/openfoam_case_plan.h), made when that backend is asked for.
void check_openfoam(RuleChecker& c, const v1::CaseSpec& spec, const CaseContext& ctx) {
  if (!spec.has_openfoam()) return;
  const v1::OpenFoamCase& of = spec.openfoam();
  if (of.has_max_courant()) c.within("openfoam.max_courant", of.max_courant(), 0.05, 5.0);
  if (of.has_load_ramp_s() && c.at_least("openfoam.load_ramp_s", of.load_ramp_s(), 0.0) && ctx.duration_s > 0)
    c.less_than("openfoam.load_ramp_s", of.load_ramp_s(), ctx.duration_s, "numerics.duration_s");
  if (of.has_tank_depth_m()) c.positive_at_most("openfoam.tank_depth_m", of.tank_depth_m(), kMaxCoordinateM);
}

}  // namespace

std::vector<FieldError> validate_case(const v1::CaseSpec& spec) {
  std::vector<FieldError> errors;
  RuleChecker c(&errors);
  c.all_numbers_finite(spec);
  if (spec.name().empty() || spec.name().size() > 128) {
    c.fail("name", std::to_string(spec.name().size()) + " characters", "must be 1..128 characters");
  }
  if (spec.description().size() > 4096) {
    c.fail("description", std::to_string(spec.description().size()) + " characters", "must be at most 4096 characters");
  }
  CaseContext ctx;
  if (spec.has_numerics() && std::isfinite(spec.numerics().duration_s()) && spec.numerics().duration_s() > 0) {
    ctx.duration_s = spec.numerics().duration_s();
  }
  check_hull(c, spec, &ctx);
  if (spec.has_fluid()) check_fluid(c, spec.fluid(), &ctx);
  check_propeller(c, spec, &ctx);
  check_model(c, spec, ctx);
  check_operation(c, spec, &ctx);
  check_environment(c, spec, ctx);
  check_numerics(c, spec, ctx);
  check_motions(c, spec, ctx);
  check_openfoam(c, spec, ctx);
  check_derived(c, spec, ctx);
  return errors;
}

}  // namespace seaprop
