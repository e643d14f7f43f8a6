// The ship's linear response to head-sea wave components: heave and pitch
// transfer functions and the mean added resistance per unit amplitude
// squared, per wave frequency (docs/engine.md §3.2, §3.3). This is the contract
// between the frequency-domain seakeeping (strip theory, added resistance)
// and the time loop (motions by superposition, docs/engine.md §6).
//
// Phase convention (the wave field's, linear_wave_field.h): a component of
// amplitude a and phase φ has the elevation ζ = Re[a e^{i(k x + φ)} e^{iωe t}]
// in the frame advancing with the ship, head seas. With ζ_cg = a e^{i(k x_cg + φ)}
// its complex elevation at the centre of gravity,
//   heave(t) = Re[heave_per_amplitude · ζ_cg · e^{iωe t}]     (m, + up, at the CG)
//   pitch(t) = Re[pitch_per_amplitude · ζ_cg · e^{iωe t}]     (rad, + bow down)
// and the mean added resistance of the component is
// added_resistance_n_per_m2 · a² (N, opposing the ship's motion).
//
// Usage:
//   auto model = build_ship_response_model(spec, context);     // once per run
//   auto rows = (*model)->response({omega1, omega2});           // per frequency
#pragma once

#include <Eigen/Core>
#include <complex>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/common/status.h"

namespace seaprop {
namespace v1 {
class CaseSpec;
}

struct ShipResponseAtFrequency {
  double wave_frequency_radps = 0;       // ω (earth-fixed)
  double encounter_frequency_radps = 0;  // ωe = ω + kU (head seas)
  double wavenumber_radpm = 0;           // k
  std::complex<double> heave_per_amplitude;  // m per m of wave amplitude
  std::complex<double> pitch_per_amplitude;  // rad per m (normalise by k for Eq. 67)
  double added_resistance_n_per_m2 = 0;      // Raw / ζa²
};

class ShipResponseModel {
 public:
  virtual ~ShipResponseModel() = default;
  // Response at each wave frequency ω > 0 (InvalidArgument otherwise).
  virtual Result<std::vector<ShipResponseAtFrequency>> response(const std::vector<double>& wave_frequencies_radps) const = 0;
  // The centre of gravity in the ship frame (from the AP on the calm
  // waterline), where heave is measured and phases refer.
  virtual Eigen::Vector3d centre_of_gravity_m() const = 0;
  // Whether heave and pitch are computed (false: held, only added resistance).
  virtual bool has_motions() const = 0;
  // What the summary lists: method, geometry source, estimated inputs.
  virtual std::vector<std::string> notes() const = 0;
};

// Where the geometry a case refers to comes from: relative STL paths resolve
// against case_directory; artifacts through the resolver (service runs), which
// returns the artifact's bytes.
struct CaseHullSurface;  // engine/seakeeping/case_hull_surface.h

struct ShipResponseContext {
  std::filesystem::path case_directory;
  std::function<Result<std::string>(const std::string& sha256)> artifact_resolver;
  // The case's hull surface when already loaded (the case model reads it once
  // for the hull wake and the strip theory both); null: read it.
  std::shared_ptr<const CaseHullSurface> hull_surface;
};

// The model for spec.motions() (nullptr when the case has neither motions
// nor added resistance: calm water, or motions held with
// ADDED_RESISTANCE_NONE). Errors name the field: a missing or unreadable
// STL, a hull the sections cannot be cut from, GERRITSMA_BEUKELMAN_FALTINSEN
// without MOTIONS_STRIP_THEORY.
Result<std::unique_ptr<ShipResponseModel>> build_ship_response_model(const v1::CaseSpec& spec,
                                                                     const ShipResponseContext& context);

}  // namespace seaprop
