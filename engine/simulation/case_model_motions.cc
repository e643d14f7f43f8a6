// CaseSpec → motions part of the CaseModel: the ship-response model for
// spec.motions and its response at every wave component, computed once per
// run (the time loop superposes them, superposed_motions.h).
#include <cmath>
#include <string>

#include "engine/simulation/case_model_parts.h"
#include "engine/waves/dispersion.h"

namespace seaprop::case_model_internal {

Status build_motions(const v1::CaseSpec& spec, const SimulationOptions& options, CaseModel& model) {
  if (!spec.has_motions()) return Status::ok();
  if (model.sea == SeaKind::kCalm) {
    // A held ship in calm water may still give a geometry for the hull wake.
    if (spec.motions().mode() != v1::MOTIONS_STRIP_THEORY) return Status::ok();
    model.warnings.push_back("motions: calm water, so heave, pitch and the added resistance stay zero "
                             "(the ship-response model is not built)");
    return Status::ok();
  }
  const ShipResponseFactory& factory =
      options.ship_response_factory ? options.ship_response_factory : ShipResponseFactory(build_ship_response_model);
  ASSIGN_OR_RETURN(auto built, factory(spec, options.ship_response_context));
  if (built == nullptr) return Status::ok();  // held and no added resistance
  std::vector<double> omegas;
  omegas.reserve(model.components.size());
  for (const auto& c : model.components) omegas.push_back(c.omega_radps);
  auto responses = built->response(omegas);
  if (!responses.is_ok()) return responses.status();
  if (responses->size() != omegas.size())
    return Status::internal("motions: the ship-response model returned " + std::to_string(responses->size()) +
                            " responses for " + std::to_string(omegas.size()) + " wave components");
  // The motions are superposed with the wave field's ωe = ω + kU; a model
  // evaluated at another speed or wavenumber would drift out of phase.
  for (std::size_t j = 0; j < omegas.size(); ++j) {
    const auto& c = model.components[j];
    const double we = encounter_frequency_radps(c.omega_radps, c.wavenumber_radpm, model.speed_mps, 180.0);
    const double model_we = (*responses)[j].encounter_frequency_radps;
    if (std::abs(model_we - we) > 1e-6 * we) {
      model.warnings.push_back("motions: the ship-response model's encounter frequency " + std::to_string(model_we) +
                               " rad/s differs from the wave field's " + std::to_string(we) + " rad/s (component " +
                               std::to_string(j) + "); the time loop uses the wave field's");
      break;
    }
  }
  model.component_responses = std::move(*responses);
  model.ship_response = std::shared_ptr<const ShipResponseModel>(std::move(built));
  return Status::ok();
}

}  // namespace seaprop::case_model_internal
