// The case's hull surface from motions.geometry (an STL or an offsets
// table) in the keel frame at the case's scale: what the strip theory cuts
// its sections from and the hull wake (propeller.wake.hull_boundary_layer)
// measures its distances to.
#pragma once

#include <string>

#include "engine/common/status.h"
#include "engine/hull/stl_reader.h"
#include "engine/seakeeping/ship_response.h"

namespace seaprop {

struct CaseHullSurface {
  TriangleMesh keel_mesh;  // x from the AP, z from the keel (engine/hull/hull_mesh.h)
  std::string note;        // e.g. "geometry: STL …, 116062 triangles, scaled ×0.93334 (1:59.407 → 1:63.65)"
};

// Errors name the field: a missing or unreadable file, an artifact without a
// store, no triangles, an offsets table that cannot be meshed, or neither
// stl nor offsets given.
Result<CaseHullSurface> load_case_hull_surface(const v1::CaseSpec& spec, const ShipResponseContext& context);

// The surface in the ship's body frame at rest (x from the AP, z up from
// the calm waterline at the case's draughts, trim as they give it).
Result<TriangleMesh> hull_surface_at_rest(const v1::CaseSpec& spec, const CaseHullSurface& surface);

}  // namespace seaprop
