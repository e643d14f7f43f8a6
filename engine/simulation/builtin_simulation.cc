#include "engine/simulation/builtin_simulation.h"

#include <algorithm>
#include <cmath>

#include "engine/common/constants.h"
#include "engine/propeller/builtin_models.h"
#include "engine/propeller/wake_wave_velocity.h"
#include "engine/resistance/air_resistance.h"
#include "engine/simulation/base_channels.h"

namespace seaprop {
namespace {

// Event kinds, each reported once; the bit index is the position here.
constexpr const char* kEventKinds[] = {"propeller_active", "self_propulsion_converged", "surge_released",
                                       "wave_ramp_start",  "wave_ramp_end",             "analysis_window_start",
                                       "surge_balanced"};

}  // namespace

Result<std::unique_ptr<Simulation>> Simulation::create(const v1::CaseSpec& spec, const SimulationOptions& options) {
  ASSIGN_OR_RETURN(auto model, build_case_model(spec, options));
  ASSIGN_OR_RETURN(auto sim, BuiltinSimulation::create(std::move(model)));
  return std::unique_ptr<Simulation>(std::move(sim));
}

BuiltinSimulation::BuiltinSimulation(std::shared_ptr<const CaseModel> model) : model_(std::move(model)) {}

Result<std::unique_ptr<BuiltinSimulation>> BuiltinSimulation::create(std::shared_ptr<const CaseModel> model) {
  std::unique_ptr<BuiltinSimulation> sim(new BuiltinSimulation(model));
  if (model->sea != SeaKind::kCalm)
    sim->waves_ = std::make_unique<LinearWaveField>(model->components, model->speed_mps, model->fluid.water_depth_m);
  if (model->ship_response && sim->waves_) {
    std::vector<double> encounter;
    for (std::size_t j = 0; j < model->components.size(); ++j) encounter.push_back(sim->waves_->encounter_frequency_radps(j));
    sim->motions_ = std::make_unique<SuperposedMotions>(model->components, encounter, model->component_responses,
                                                        model->ship_response->centre_of_gravity_m(),
                                                        model->ship_response->has_motions(),
                                                        model->spec.motions().slowly_varying_drift());
  }
  if (sim->waves_ && model->wave_inflow_in_wake)
    sim->waves_in_wake_ = std::make_unique<LinearWaveField>(
        components_in_wake(model->components, model->wake_fraction, model->speed_mps), model->speed_mps,
        model->fluid.water_depth_m);
  sim->inflow_ = std::make_unique<PropellerInflow>(model->wake_shape,
                                                   sim->waves_in_wake_ ? sim->waves_in_wake_.get() : sim->waves_.get());
  ensure_builtin_propeller_models();
  PropellerModelContext context{model->geometry, model->fluid, model->open_water.get(), sim->inflow_.get(),
                                model->spec.model(), model->time_step_s,
                                model->spec.propeller().has_expanded_area_ratio() ? model->spec.propeller().expanded_area_ratio() : 0.6};
  ASSIGN_OR_RETURN(auto propeller, PropellerModelRegistry::create(model->model_name, context));
  sim->propeller_ = std::move(propeller);
  std::vector<DiskPoint> points;
  std::vector<double> weights, radius_ratio, theta;
  sim->propeller_->disk_sample_points(points, weights);
  for (const auto& p : points) {
    radius_ratio.push_back(p.radius_ratio);
    theta.push_back(p.theta_rad);
  }
  sim->inflow_->wake().scale_to_mean(model->wake_fraction, radius_ratio, theta, weights);
  RETURN_IF_ERROR(sim->inflow_->prepare_disk_mean(points, weights));
  sim->series_.channels = base_channel::channel_infos();
  for (auto& extra : sim->propeller_->extra_channels()) sim->series_.channels.push_back(extra);
  sim->speed_mps_ = model->speed_mps;
  sim->governor_ = model->governor;
  return sim;
}

double BuiltinSimulation::wave_scale(double t) const {
  if (!waves_ || t < model_->calm_run_in_s) return 0.0;
  if (model_->wave_ramp_s <= 0 || t >= model_->calm_run_in_s + model_->wave_ramp_s) return 1.0;
  return 0.5 * (1.0 - std::cos(kPi * (t - model_->calm_run_in_s) / model_->wave_ramp_s));  // half-cosine ramp
}

double BuiltinSimulation::wave_scale_rate_per_s(double t) const {
  if (!waves_ || t < model_->calm_run_in_s || model_->wave_ramp_s <= 0 || t >= model_->calm_run_in_s + model_->wave_ramp_s)
    return 0.0;
  const double rate = kPi / model_->wave_ramp_s;
  return 0.5 * rate * std::sin(rate * (t - model_->calm_run_in_s));  // d/dt of the half-cosine ramp
}

ShipMotionState BuiltinSimulation::motion_state(double t) const {
  if (!motions_) return {};
  return motions_->evaluate({t, wave_scale(t), wave_scale_rate_per_s(t), surge_offset_m_, speed_mps_ - model_->speed_mps});
}

void BuiltinSimulation::note_event(const char* kind, std::string detail, std::vector<RunEvent>& pending) {
  for (std::size_t bit = 0; bit < std::size(kEventKinds); ++bit) {
    if (std::string_view(kEventKinds[bit]) != kind) continue;
    if (events_emitted_ & (1ull << bit)) return;
    events_emitted_ |= 1ull << bit;
    RunEvent event{static_cast<std::int64_t>(series_.rows()), step_ * model_->time_step_s, kind, std::move(detail)};
    events_.push_back(event);
    pending.push_back(std::move(event));
    return;
  }
}

// Self-propulsion: the thrust that balances towed, air and added resistance,
// T (1 − t) = R_towed + R_air + R_aw (R_aw is zero in the calm phase).
Result<double> BuiltinSimulation::required_thrust_n(double speed, double added_resistance_n) const {
  ASSIGN_OR_RETURN(auto towed, model_->resistance->towed_resistance_n(speed));
  ASSIGN_OR_RETURN(auto air, air_resistance_n(model_->air, model_->fluid.air_density_kgpm3, speed, model_->head_wind_mps));
  return (towed + air + added_resistance_n) / (1.0 - model_->thrust_deduction);
}

Status BuiltinSimulation::step_once(std::vector<double>* row) {
  const CaseModel& m = *model_;
  const double t = step_ * m.time_step_s;
  const bool active = t >= m.activation_time_s;
  std::vector<RunEvent>& pending = *pending_events_;
  if (active) note_event("propeller_active", "", pending);
  if (waves_ && t >= m.calm_run_in_s) note_event("wave_ramp_start", "", pending);
  if (waves_ && t >= m.calm_run_in_s + m.wave_ramp_s) note_event("wave_ramp_end", "", pending);
  if (t >= m.analysis_start_s) note_event("analysis_window_start", "", pending);

  const ShipMotionState motion = motion_state(t);
  const bool searching = m.self_propulsion && !self_propulsion_done_;
  if (searching) {
    ASSIGN_OR_RETURN(auto target, required_thrust_n(speed_mps_, motion.added_resistance_n));
    governor_.set(SpeedGovernor::Mode::kThrustTarget, target);
  }
  InflowConditions conditions;
  conditions.time_s = t;
  conditions.ship_speed_mps = speed_mps_;
  conditions.wave_scale = wave_scale(t);
  conditions.pose = motions_ ? motions_->pose(motion, surge_offset_m_) : RigidBodyState::identity();
  if (!motions_) conditions.pose.origin_m = Eigen::Vector3d(surge_offset_m_, 0, 0);
  ASSIGN_OR_RETURN(auto loads, propeller_->solve(conditions, governor_, active));
  if (searching && active) {
    self_propulsion_done_ = true;
    governor_.set(SpeedGovernor::Mode::kFixedRps, loads.rps);
    note_event("self_propulsion_converged", "n = " + std::to_string(loads.rps) + " rps (" +
                                                std::to_string(60.0 * loads.rps) + " rpm), held from here on",
               pending);
  }
  ASSIGN_OR_RETURN(auto towed, m.resistance->towed_resistance_n(speed_mps_));
  ASSIGN_OR_RETURN(auto air, air_resistance_n(m.air, m.fluid.air_density_kgpm3, speed_mps_, m.head_wind_mps));
  const double with_propeller = towed + m.thrust_deduction * loads.thrust_n;

  if (row != nullptr) write_row(t, conditions.wave_scale, loads, motion, {towed, air, with_propeller}, *row);

  const bool surge_free = m.free_surge && active && !(m.self_propulsion && !self_propulsion_done_);
  // T(1 − t) − R_towed − R_air − R_aw
  if (surge_free)
    RETURN_IF_ERROR(advance_surge(t, loads.thrust_n - with_propeller - air - motion.added_resistance_n, loads.rps, pending));
  ++step_;
  return Status::ok();
}

Status BuiltinSimulation::advance_surge(double t, double net_force_n, double rps, std::vector<RunEvent>& pending) {
  const CaseModel& m = *model_;
  if (m.surge_balance_towing && !surge_balance_.done()) {
    if (wave_scale(t) > 0)
      return Status::failed_precondition(
          "operation.surge_balance: the towing-force balance needs " + std::to_string(SurgeBalance::kRevolutions) +
          " shaft revolutions in calm water after the propeller is active; the waves start at numerics.calm_run_in_s = " +
          std::to_string(m.calm_run_in_s) + " s, before it is done (lengthen calm_run_in_s or set surge_balance: "
          "SURGE_BALANCE_NONE)");
    if (surge_balance_.add_step(t, net_force_n, rps, m.time_step_s))
      note_event("surge_balanced", "towing force F_B = " + std::to_string(surge_balance_.balance_force_n()) + " N",
                 pending);
    return Status::ok();  // the speed is held while the balance is measured
  }
  note_event("surge_released", "", pending);
  speed_mps_ += m.time_step_s * (net_force_n + surge_balance_.balance_force_n()) / (m.mass_kg + m.surge_added_mass_kg);
  surge_offset_m_ += m.time_step_s * (speed_mps_ - m.speed_mps);
  return Status::ok();
}

void BuiltinSimulation::write_row(double t, double wave_factor, const PropellerLoads& loads,
                                  const ShipMotionState& motion, const SurgeForces& forces,
                                  std::vector<double>& row) const {
  const CaseModel& m = *model_;
  const double wave_x = surge_offset_m_;
  using namespace base_channel;
  row.assign(kCount, 0.0);
  row[kThrust] = loads.thrust_n;
  row[kTorque] = loads.torque_nm;
  row[kRps] = loads.rps;
  row[kAdvanceRatio] = loads.advance_ratio;
  row[kThrustCoefficient] = loads.kt;
  row[kTorqueCoefficient] = loads.kq;
  row[kAdvanceVelocity] = loads.va_mps;
  row[kDiskInflow] = loads.vad_mps;
  row[kPower] = kTwoPi * loads.rps * loads.torque_nm;
  row[kSpeed] = speed_mps_;
  row[kSurge] = surge_offset_m_;
  row[kResistanceTowed] = forces.towed_n;
  row[kResistanceAir] = forces.air_n;
  row[kResistanceWithPropeller] = forces.with_propeller_n;
  row[kResistanceTotal] = forces.with_propeller_n + forces.air_n + motion.added_resistance_n;
  if (waves_) {
    row[kWaveAtCg] = wave_factor * waves_->elevation_m(m.lcg_m + wave_x, t);
    row[kWaveAtFp] = wave_factor * waves_->elevation_m(m.lpp_m + wave_x, t);
    row[kWaveProbe] = wave_factor * waves_->elevation_m(m.lcg_m - m.speed_mps * t, t);
  }
  row[kHeave] = motion.heave_m;
  row[kPitch] = motion.pitch_rad;
  row[kHeaveRate] = motion.heave_rate_mps;
  row[kPitchRate] = motion.pitch_rate_radps;
  row[kResistanceAdded] = motion.added_resistance_n;
  propeller_->append_extra_values(row);
}

Status BuiltinSimulation::advance(std::size_t max_samples, SampleSink& sink) {
  SampleBatch batch;
  batch.channel_count = series_.channels.size();
  // The run's whole series is kept (the summary reads it): sized once, not
  // regrown and copied (the copies were ~10 % of a blade-resolved run's time).
  const auto total_rows = static_cast<std::size_t>(model_->output_step_count());
  if (series_.times_s.capacity() < total_rows) {
    series_.times_s.reserve(total_rows);
    series_.values.reserve(total_rows * batch.channel_count);
  }
  const std::size_t batch_rows = std::min(max_samples, total_rows - std::min(total_rows, series_.rows()));
  batch.steps.reserve(batch_rows);
  batch.times_s.reserve(batch_rows);
  batch.values.reserve(batch_rows * batch.channel_count);
  std::vector<RunEvent> pending;
  pending_events_ = &pending;
  std::vector<double> row;
  while (!finished() && batch.size() < max_samples) {
    const bool output = step_ % model_->output_every_steps == 0;
    const double t = step_ * model_->time_step_s;
    if (Status s = step_once(output ? &row : nullptr); !s.is_ok()) {
      pending_events_ = nullptr;
      return s;
    }
    if (!output) continue;
    batch.steps.push_back(static_cast<std::int64_t>(series_.rows()));
    batch.times_s.push_back(t);
    batch.values.insert(batch.values.end(), row.begin(), row.end());
    series_.times_s.push_back(t);
    series_.values.insert(series_.values.end(), row.begin(), row.end());
  }
  pending_events_ = nullptr;
  if (batch.size() > 0)
    RETURN_IF_ERROR(sink.write(batch));
  for (const auto& event : pending)
    RETURN_IF_ERROR(sink.event(event));
  return Status::ok();
}

}  // namespace seaprop
