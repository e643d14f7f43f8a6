// build_case_model(): validation, then the case converted part by part.
#include "engine/simulation/case_model.h"

#include <cmath>
#include <sstream>

#include "engine/case/case_validation.h"
#include "engine/common/constants.h"
#include "engine/propeller/builtin_models.h"
#include "engine/propeller/propeller_model.h"
#include "engine/seakeeping/case_hull_surface.h"
#include "engine/simulation/case_model_parts.h"
#include "engine/waves/dispersion.h"
#include "engine/waves/wave_synthesis.h"

namespace seaprop {
namespace case_model_internal {
namespace {

FluidProperties fluid_from(const v1::Fluid& f) {
  FluidProperties fluid;
  if (f.has_water_density_kgpm3()) fluid.water_density_kgpm3 = f.water_density_kgpm3();
  if (f.has_kinematic_viscosity_m2ps()) fluid.kinematic_viscosity_m2ps = f.kinematic_viscosity_m2ps();
  if (f.has_gravity_mps2()) fluid.gravity_mps2 = f.gravity_mps2();
  if (f.has_air_density_kgpm3()) fluid.air_density_kgpm3 = f.air_density_kgpm3();
  if (f.has_water_depth_m()) fluid.water_depth_m = f.water_depth_m();
  return fluid;
}

double speed_from(const v1::Operation& op, const FluidProperties& fluid, double lpp_m) {
  if (op.has_speed_kn()) return op.speed_kn() * kKnot_mps;
  if (op.has_froude_number()) return op.froude_number() * std::sqrt(fluid.gravity_mps2 * lpp_m);
  return op.speed_mps();
}

Result<WaveSpectrum> spectrum_from(const v1::WaveSpectrum& s, double g) {
  using PK = WaveSpectrum::PeriodKind;
  if (s.has_pierson_moskowitz_thesis()) {
    const auto& p = s.pierson_moskowitz_thesis();
    return WaveSpectrum::pierson_moskowitz_thesis(
        p.significant_height_m(), p.zero_crossing_period_s(), g,
        p.has_wind_speed_mps() ? std::optional<double>(p.wind_speed_mps()) : std::nullopt);
  }
  if (s.has_pierson_moskowitz()) {
    const auto& p = s.pierson_moskowitz();
    if (p.has_peak_period_s()) return WaveSpectrum::pierson_moskowitz(p.significant_height_m(), p.peak_period_s(), PK::kPeak);
    if (p.has_mean_period_s()) return WaveSpectrum::pierson_moskowitz(p.significant_height_m(), p.mean_period_s(), PK::kMean);
    return WaveSpectrum::pierson_moskowitz(p.significant_height_m(), p.zero_crossing_period_s(), PK::kZeroCrossing);
  }
  if (s.has_jonswap()) {
    const v1::Jonswap& j = s.jonswap();
    const double gamma = j.has_gamma() ? j.gamma() : 3.3;
    if (j.has_zero_crossing_period_s())
      return WaveSpectrum::jonswap_from_period(j.significant_height_m(), j.zero_crossing_period_s(), PK::kZeroCrossing, gamma);
    if (j.has_mean_period_s())
      return WaveSpectrum::jonswap_from_period(j.significant_height_m(), j.mean_period_s(), PK::kMean, gamma);
    return WaveSpectrum::jonswap(j.significant_height_m(), j.peak_period_s(), gamma);
  }
  return WaveSpectrum::tabulated({s.table().omega_radps().begin(), s.table().omega_radps().end()},
                                 {s.table().density_m2s().begin(), s.table().density_m2s().end()});
}

Status build_regular(const v1::RegularWave& r, CaseModel& model) {
  const double g = model.fluid.gravity_mps2;
  Result<RegularWave> wave = r.has_period_s()
                                 ? RegularWave::from_height_and_period(r.height_m(), r.period_s(), g, model.fluid.water_depth_m)
                                 : RegularWave::from_height_and_wavelength(
                                       r.height_m(), r.has_wavelength_m() ? r.wavelength_m() : r.wavelength_over_lpp() * model.lpp_m,
                                       g, model.fluid.water_depth_m);
  if (!wave.is_ok()) return Status::invalid_argument("environment.regular: " + wave.status().message());
  model.regular = *wave;
  model.components = {wave->component()};
  model.encounter_frequency_radps = encounter_frequency_radps(wave->omega_radps(), wave->wavenumber_radpm(), model.speed_mps, 180.0);
  return Status::ok();
}

Status build_irregular(const v1::IrregularSea& irregular, CaseModel& model) {
  const double g = model.fluid.gravity_mps2;
  auto spectrum = spectrum_from(irregular.spectrum(), g);
  if (!spectrum.is_ok()) return Status::invalid_argument("environment.irregular.spectrum: " + spectrum.status().message());
  const double wp = spectrum->peak_frequency_radps();
  DiscretisationOptions options;
  options.component_count = irregular.component_count();
  options.spacing = irregular.spacing() == v1::EQUAL_ENERGY ? FrequencySpacing::kEqualEnergy : FrequencySpacing::kConstant;
  // Default band: the tails beyond hold at most 0.25 % of m0 and of m2 on each
  // side (and it spans at least 0.5..4 ωp), so that the discrete sea's Hs and Tz follow the spectrum's
  // (moment_band_radps, docs/engine.md §2).
  constexpr double kBandLostFraction = 0.005;
  auto band = moment_band_radps(*spectrum, kBandLostFraction);
  if (!band.is_ok()) return Status::invalid_argument("environment.irregular: " + band.status().message());
  // Never narrower than the former 0.5..4 ωp: below 0.5 ωp lies the little
  // energy a large ship's heave and pitch respond to.
  options.omega_min_radps = irregular.has_omega_min_radps() ? irregular.omega_min_radps() : std::min(band->first, 0.5 * wp);
  options.omega_max_radps = irregular.has_omega_max_radps() ? irregular.omega_max_radps() : std::max(band->second, 4.0 * wp);
  options.seed = irregular.seed();
  const char* rule = "band whose tails hold <= 0.25 % of m0 and of m2 on each side, at least 0.5..4 x peak frequency";
  if (!irregular.has_omega_min_radps())
    model.estimates.push_back({"environment.irregular.omega_min_radps", options.omega_min_radps, rule});
  if (!irregular.has_omega_max_radps())
    model.estimates.push_back({"environment.irregular.omega_max_radps", options.omega_max_radps, rule});
  auto components = discretise(*spectrum, options, g, model.fluid.water_depth_m);
  if (!components.is_ok()) return Status::invalid_argument("environment.irregular: " + components.status().message());
  model.components = std::move(*components);
  model.spectrum = *spectrum;
  model.repetition_period_s = repetition_period_s(model.components);
  model.encounter_frequency_radps =
      encounter_frequency_radps(wp, wavenumber_radpm(wp, g, model.fluid.water_depth_m), model.speed_mps, 180.0);
  return Status::ok();
}

}  // namespace

Status build_environment(const v1::CaseSpec& spec, CaseModel& model) {
  const v1::Environment& env = spec.environment();
  if (env.has_regular()) {
    model.sea = SeaKind::kRegular;
    return build_regular(env.regular(), model);
  }
  if (env.has_irregular()) {
    model.sea = SeaKind::kIrregular;
    return build_irregular(env.irregular(), model);
  }
  model.sea = SeaKind::kCalm;
  return Status::ok();
}

// The propeller model's own default step (PropellerModelRegistry), if it has one.
std::optional<ModelTimeStep> model_time_step(const v1::Numerics& n, const CaseModel& model) {
  ensure_builtin_propeller_models();
  TimeStepInputs inputs;
  if (n.has_angle_increment_deg()) inputs.angle_increment_deg = n.angle_increment_deg();
  if (model.governor.mode() == SpeedGovernor::Mode::kFixedRps) inputs.fixed_rps = model.governor.set_value();
  inputs.speed_mps = model.speed_mps;
  inputs.wake_fraction = model.wake_fraction;
  inputs.diameter_m = model.geometry.diameter_m;
  return PropellerModelRegistry::default_time_step(model.model_name, inputs);
}

// Time step: from the case; else the propeller model's own rule (the
// blade-resolved propeller's angle increment); else 1/100 of the encounter
// period (regular waves, so that a period holds a whole number of steps),
// 1/20 of the shortest encounter period of the components up to 4 ωp
// (irregular), or the time
// the ship takes to travel 1 % of its length (calm water).
Status build_numerics(const v1::CaseSpec& spec, CaseModel& model) {
  const v1::Numerics& n = spec.numerics();
  model.duration_s = n.duration_s();
  double encounter_period = 0;
  if (model.sea == SeaKind::kRegular) encounter_period = kTwoPi / model.encounter_frequency_radps;
  const std::optional<ModelTimeStep> by_model =
      n.has_time_step_s() ? std::nullopt : model_time_step(n, model);
  if (n.has_time_step_s()) {
    model.time_step_s = n.time_step_s();
  } else if (by_model) {
    model.time_step_s = by_model->time_step_s;
    if (by_model->estimate) model.estimates.push_back(*by_model->estimate);
  } else if (model.sea == SeaKind::kRegular) {
    model.time_step_s = encounter_period / 100.0;
  } else if (model.sea == SeaKind::kIrregular) {
    // Components up to 4 ωp carry all but ~0.5 % of m0 (PM: B/(4ωp)⁴ = 1.25/256);
    // those above, in the default band for m2's sake (moment_band_radps), are
    // evaluated exactly at every step (analytic superposition) and need not
    // set the step, which would cost ~20× at no gain in the propeller loads.
    const double resolved_up_to = 4.0 * model.spectrum->peak_frequency_radps();
    double fastest_resolved = 0, fastest = 0;
    for (const auto& c : model.components) {
      const double omega_e = encounter_frequency_radps(c.omega_radps, c.wavenumber_radpm, model.speed_mps, 180.0);
      fastest = std::max(fastest, omega_e);
      if (c.omega_radps <= resolved_up_to) fastest_resolved = std::max(fastest_resolved, omega_e);
    }
    model.time_step_s = kTwoPi / (fastest_resolved > 0 ? fastest_resolved : fastest) / 20.0;
  } else {
    model.time_step_s = 0.01 * model.lpp_m / model.speed_mps;
  }
  if (!n.has_time_step_s() && !by_model)
    model.estimates.push_back({"numerics.time_step_s", model.time_step_s,
                               model.sea == SeaKind::kRegular     ? "encounter period / 100"
                               : model.sea == SeaKind::kIrregular ? "shortest encounter period of the components up to 4 omega_p / 20"
                                                                  : "time to travel 1 % of Lpp"});
  model.step_count = static_cast<std::int64_t>(std::llround(model.duration_s / model.time_step_s));
  if (model.step_count < 1) return Status::invalid_argument("numerics.duration_s: shorter than one time step");
  if (n.has_output_rate_hz())
    model.output_every_steps = std::max<std::int64_t>(1, std::llround(1.0 / (n.output_rate_hz() * model.time_step_s)));
  model.calm_run_in_s = n.calm_run_in_s();
  const double ramp_periods = n.has_wave_ramp_periods() ? n.wave_ramp_periods() : 2.0;
  const double ramp_period = model.sea == SeaKind::kCalm ? 0.0 : kTwoPi / model.encounter_frequency_radps;
  model.wave_ramp_s = ramp_periods * ramp_period;
  const double settled = std::max(model.activation_time_s, model.calm_run_in_s + model.wave_ramp_s);
  model.analysis_start_s = n.has_analysis_start_s() ? n.analysis_start_s() : settled;
  if (model.analysis_start_s >= model.duration_s)
    return Status::invalid_argument("numerics.analysis_start_s: the analysis window starts at " +
                                    std::to_string(model.analysis_start_s) + " s, after the run ends at " +
                                    std::to_string(model.duration_s) + " s (lengthen numerics.duration_s)");
  if (model.repetition_period_s && *model.repetition_period_s < model.duration_s)
    model.warnings.push_back("the irregular sea repeats after " + std::to_string(*model.repetition_period_s) +
                             " s (2 pi / d_omega), shorter than the run; use more components or equal-energy spacing");
  return Status::ok();
}

}  // namespace case_model_internal

Result<std::shared_ptr<const CaseModel>> build_case_model(const v1::CaseSpec& spec, const SimulationOptions& options) {
  using namespace case_model_internal;
  const auto errors = validate_case(spec);
  if (!errors.empty()) {
    std::ostringstream message;
    message << "invalid case (" << errors.size() << (errors.size() == 1 ? " error" : " errors") << "):";
    for (const auto& e : errors) message << "\n  " << e.to_string();
    return Status::invalid_argument(message.str());
  }
  auto model = std::make_shared<CaseModel>();
  model->spec = spec;
  model->fluid = fluid_from(spec.fluid());
  model->lpp_m = spec.hull().lpp_m();
  model->scale_ratio = spec.hull().scale_ratio();
  model->speed_mps = speed_from(spec.operation(), model->fluid, model->lpp_m);
  model->free_surge = spec.operation().surge() == v1::SURGE_FREE;
  model->surge_balance_towing = model->free_surge && spec.operation().surge_balance() != v1::SURGE_BALANCE_NONE;
  for (auto step : {build_mass, build_resistance, build_interaction}) {
    RETURN_IF_ERROR(step(spec, *model));
  }
  build_air(spec, *model);
  model->lcg_m = spec.hull().has_lcg_m() ? spec.hull().lcg_m()
                                         : 0.5 * model->lpp_m + 0.01 * spec.hull().lcb_percent_lpp() * model->lpp_m;
  // The hull surface, when the wake needs it, is read once for the wake and
  // the strip theory both.
  SimulationOptions with_hull = options;
  if (hull_wake_applies(spec, *model) && !with_hull.ship_response_context.hull_surface) {
    ASSIGN_OR_RETURN(CaseHullSurface surface, load_case_hull_surface(spec, options.ship_response_context));
    with_hull.ship_response_context.hull_surface = std::make_shared<const CaseHullSurface>(std::move(surface));
  }
  RETURN_IF_ERROR(build_propeller(spec, with_hull, *model));
  RETURN_IF_ERROR(build_environment(spec, *model));
  RETURN_IF_ERROR(build_numerics(spec, *model));
  RETURN_IF_ERROR(build_motions(spec, with_hull, *model));
  return std::shared_ptr<const CaseModel>(std::move(model));
}

}  // namespace seaprop
