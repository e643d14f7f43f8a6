#include "engine/openfoam/openfoam_summary.h"

#include <nlohmann/json.hpp>

#include "engine/openfoam/number_text.h"
#include "engine/openfoam/openfoam_dictionaries.h"
#include "engine/summary/run_summary.h"

namespace seaprop {
namespace {

// The estimates a run without a hull used: the hull's own (Holtrop form
// factors, wetted surface, ...) do not enter the CFD case.
bool used_by_open_water_domain(const EstimatedInput& estimate) {
  for (const char* prefix : {"propeller.", "fluid.", "model.", "hull.interaction.wake_fraction"})
    if (estimate.field.rfind(prefix, 0) == 0) return true;
  return false;
}

std::string backend_settings(const OpenFoamCasePlan& plan, const OpenFoamRunResult& run) {
  const bool below_waves = plan.domain == OpenFoamDomainKind::kPropellerBelowWaves;
  nlohmann::ordered_json settings = {
      {"domain", below_waves ? "PROPELLER_BELOW_WAVES" : "PROPELLER_OPEN_WATER"},
      {"solver", openfoam_solver(plan)},
      {"turbulence", below_waves ? "laminar" : "kOmegaSST"},
      {"mesh", mesh_preset_name(plan.mesh)},
      {"mesh_refinement_ratio", kMeshRefinementRatio},
      {"cells", plan.cell_count()},
      {"ranks", plan.ranks},
      {"time_step_s", plan.time_step_s},
      {"max_courant", plan.max_courant},
      {"courant_velocity_mps", plan.courant_velocity_mps},
      {"inflow_mps", plan.inflow_mps},
      {"disk_thickness_m", plan.thickness_m},
      {"suction_correction", plan.suction_correction},
      {"inflow_sampling", plan.inflow_sampling},
      {"solver_steps", run.solver_steps},
      {"solver_wall_s", run.solver_wall_s},
      {"seconds_per_step", run.solver_steps > 0 ? run.solver_wall_s / run.solver_steps : 0.0},
  };
  return settings.dump();
}

}  // namespace

Result<std::string> openfoam_summary_json(const CaseModel& model, const OpenFoamCasePlan& plan,
                                          const OpenFoamRunResult& run) {
  if (plan.domain == OpenFoamDomainKind::kWaveTank) return wave_tank_summary_json(model, plan, run);
  SummaryCase summary = summary_case(model);
  summary.time_step_s = plan.time_step_s;
  summary.output_every_steps = 1;
  summary.step_count = run.solver_steps;
  summary.analysis_start_s = plan.analysis_start_s;
  summary.activation_time_s = plan.activation_time_s;
  std::vector<EstimatedInput> estimates;
  for (const auto& e : model.estimates)
    if (used_by_open_water_domain(e)) estimates.push_back(e);
  summary.estimates = estimates;

  std::vector<RunEvent> events;
  const auto step_at = [&](double t) { return static_cast<std::int64_t>(run.series.first_row_at(t - 1e-9)); };
  events.push_back({step_at(plan.activation_time_s), plan.activation_time_s, "propeller_active",
                    "the disk's load ramps in over " + number_text(plan.load_ramp_s) + " s"});

  SummaryInputs inputs;
  inputs.model = &summary;
  inputs.series = &run.series;
  inputs.events = &events;
  inputs.model_name = "ad";
  inputs.model_notes = plan.notes;
  inputs.backend = "openfoam";
  inputs.backend_settings_json = backend_settings(plan, run);
  const std::string disk = "the disk's loads are the thesis's AD (Algorithm 1, Eq. 44 " +
                           std::string(plan.suction_correction ? "on" : "off") + ") on the " +
                           mesh_preset_name(plan.mesh) + " mesh";
  if (plan.domain == OpenFoamDomainKind::kPropellerBelowWaves) {
    inputs.backend_limits =
        "openfoam backend, PROPELLER_BELOW_WAVES: laminar VOF (interFoam) of the actuator disk alone below the "
        "regular wave, in a uniform stream; no hull, so no wake field, no shielding of the wave by the hull and no "
        "motions; " + disk;
    ASSIGN_OR_RETURN(std::string summary, run_summary_json(inputs));
    return below_waves_summary_json(model, plan, run, summary);
  }
  inputs.backend_limits =
      "openfoam backend, PROPELLER_OPEN_WATER: RANS (pimpleFoam, k-omega SST) of the actuator disk alone in a "
      "uniform stream; no hull and no free surface, so no wake field, no hull-propeller interaction and no waves; " +
      disk;
  return run_summary_json(inputs);
}

}  // namespace seaprop
