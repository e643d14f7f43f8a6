// Closed triangle meshes of hulls with known hydrostatics, for checks and
// tests: a rectangular box barge and a parabolic Wigley hull.
#pragma once

#include "engine/hull/stl_reader.h"

namespace seaprop {

// Box x ∈ [0, L], y ∈ [−B/2, B/2], z ∈ [0, D] (keel frame), 12 triangles,
// outward normals.
TriangleMesh box_mesh(double length_m, double beam_m, double depth_m);

// Parabolic Wigley hull y = ±B/2 (1 − ξ²)(1 − ζ²), ξ = 2x/L − 1 ∈ [−1, 1],
// ζ = (z − T)/T ∈ [−1, 0] (keel frame: keel at z = 0, x from the stern),
// closed by a flat deck at z = T; nx × nz panels per side, outward normals.
// Analytic: ∇ = 4/9 L B T, Awp = 2/3 L B (DTMB Wigley form, Journée 1992).
TriangleMesh wigley_mesh(double length_m, double beam_m, double draught_m, int nx, int nz);

}  // namespace seaprop
