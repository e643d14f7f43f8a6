// ShipResponseModel on the frequency-domain analysis (strip theory + added
// resistance, frequency_domain_analysis.h).
#include "engine/seakeeping/ship_response.h"

#include <cmath>

#include "engine/seakeeping/frequency_domain_analysis.h"
#include "seaprop/v1/case.pb.h"

namespace seaprop {
namespace {

class StripTheoryShipResponse final : public ShipResponseModel {
 public:
  explicit StripTheoryShipResponse(std::unique_ptr<FrequencyDomainAnalysis> analysis)
      : analysis_(std::move(analysis)) {}

  Result<std::vector<ShipResponseAtFrequency>> response(const std::vector<double>& omegas) const override {
    std::vector<ShipResponseAtFrequency> rows;
    rows.reserve(omegas.size());
    for (double omega : omegas) {
      if (!(omega > 0) || !std::isfinite(omega)) {
        return Status::invalid_argument("wave frequency " + std::to_string(omega) + " rad/s: must be finite and > 0");
      }
      ASSIGN_OR_RETURN(auto row, analysis_->at(omega));
      ShipResponseAtFrequency r;
      r.wave_frequency_radps = omega;
      r.encounter_frequency_radps = row.strip.encounter_frequency_radps;
      r.wavenumber_radpm = row.strip.wavenumber_radpm;
      r.heave_per_amplitude = row.strip.heave_per_amplitude;
      r.pitch_per_amplitude = row.strip.pitch_per_amplitude;
      r.added_resistance_n_per_m2 = row.added_resistance_n_per_m2;
      rows.push_back(r);
    }
    return rows;
  }

  Eigen::Vector3d centre_of_gravity_m() const override { return analysis_->centre_of_gravity_m(); }
  bool has_motions() const override { return analysis_->has_motions(); }
  std::vector<std::string> notes() const override { return analysis_->notes(); }

 private:
  std::unique_ptr<FrequencyDomainAnalysis> analysis_;
};

}  // namespace

Result<std::unique_ptr<ShipResponseModel>> build_ship_response_model(const v1::CaseSpec& spec,
                                                                     const ShipResponseContext& context) {
  if (!spec.has_motions()) return std::unique_ptr<ShipResponseModel>{};
  const v1::Motions& m = spec.motions();
  const bool motions = m.mode() == v1::MOTIONS_STRIP_THEORY;
  const bool calm = spec.has_environment() && spec.environment().has_calm();
  if (calm || (!motions && m.added_resistance() == v1::ADDED_RESISTANCE_NONE)) {
    return std::unique_ptr<ShipResponseModel>{};
  }
  ASSIGN_OR_RETURN(auto analysis, FrequencyDomainAnalysis::build(spec, context));
  return std::unique_ptr<ShipResponseModel>(std::make_unique<StripTheoryShipResponse>(std::move(analysis)));
}

}  // namespace seaprop
