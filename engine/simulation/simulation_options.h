// How a Simulation is created beyond its CaseSpec: where the files the case
// refers to come from, and (for tests) which ship-response model to use.
#pragma once

#include <functional>
#include <memory>

#include "engine/seakeeping/ship_response.h"

namespace seaprop {

// Builds the frequency-domain model for spec.motions (contract:
// build_ship_response_model in ship_response.h).
using ShipResponseFactory = std::function<Result<std::unique_ptr<ShipResponseModel>>(const v1::CaseSpec& spec,
                                                                                     const ShipResponseContext& context)>;

struct SimulationOptions {
  // Relative hull-geometry paths resolve against context.case_directory;
  // artifacts through its resolver. The default has neither: an artifact
  // reference then fails with an error naming motions.geometry.stl.
  ShipResponseContext ship_response_context;
  // Empty: build_ship_response_model. Tests inject a model with a known
  // transfer function here.
  ShipResponseFactory ship_response_factory;
};

}  // namespace seaprop
