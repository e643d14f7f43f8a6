// TEMPORARY (replaced by strip_theory / added_resistance work in this
// session): keeps the build linking while the frequency-domain model lands.
#include "engine/seakeeping/ship_response.h"

#include "seaprop/v1/case.pb.h"

namespace seaprop {

Result<std::unique_ptr<ShipResponseModel>> build_ship_response_model(const v1::CaseSpec& spec,
                                                                     const ShipResponseContext&) {
  if (!spec.has_motions()) return std::unique_ptr<ShipResponseModel>{};
  return Status::failed_precondition("motions: the strip-theory model is not built yet");
}

}  // namespace seaprop
