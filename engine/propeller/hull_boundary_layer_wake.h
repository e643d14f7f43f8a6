// Nominal wake at the propeller from the hull's turbulent boundary layer
// (propeller.wake.hull_boundary_layer, docs/engine.md §5.2).
//
// The boundary layer leaving the aftbody is carried along the shaft axis to
// the disk, so a disk point's distance d to the hull is taken mostly across
// the flow: to the wetted hull surface within one propeller diameter ahead of
// the disk (the counter above it, the skeg and the stern tube ahead of the
// hub), with the distance s ahead counted at the rate dδ/dx at which the
// layer itself grows, d = min sqrt(d_⊥² + (s dδ/dx)²). A point straight
// behind the skeg's end thus sits where the layer has spread over the gap,
// not at the wall. At that distance the point sees the axial velocity of a
// turbulent boundary layer's power-law profile, u/U = (d/δ)^(1/n) inside the
// layer and U outside (Schlichting, Boundary-Layer Theory, 7th ed. 1979,
// ch. XXI: n = 7 on a smooth flat plate), so w(d) = 1 − min(d/δ, 1)^(1/n).
// The layer at a ship's stern is thicker than a flat plate's of the same
// length (the stern flow converges and decelerates), so δ is not taken from
// the flat-plate law: it is solved so that the disk's area-weighted mean wake
// equals the case's wake fraction. The flat-plate δ = 0.37 x Re_x^(−1/5) at
// x = Lpp (Schlichting ch. XXI) is reported beside it as a plausibility
// figure.
//
// The rule is seaprop's, not a published single-screw wake parameterisation
// (the one-diameter reach is its choice, stated here, not fitted): it puts
// the wake peaks in the shadow of the hull ahead of the disk, a free stream
// where that shadow is farther than δ, and it has no parameter besides n.
// It leaves out the stern's bilge vortices, the potential (displacement)
// part of the wake and the layer's spreading between the hull and the disk.
#pragma once

#include <cstddef>

#include "engine/common/status.h"
#include "engine/hull/stl_reader.h"
#include "engine/propeller/propeller_geometry.h"
#include "engine/propeller/wake_field.h"

namespace seaprop {

struct HullBoundaryLayerWakeOptions {
  double mean_wake_fraction = 0;  // the disk mean to reach, 0 < w < 1
  double profile_exponent = 7;    // n of u/U = (d/δ)^(1/n)
  // How far ahead of the disk the hull's shadow is taken, in diameters.
  double upstream_length_diameters = 1.0;
  // dδ/dx: the weight of the distance ahead against the distance across
  // (0: the pure shadow; the case model takes the flat plate's at Lpp).
  double spreading_rate = 0.0;
  // Polar grid of the resulting table, hub to tip and over a full turn; 90
  // angles resolve the wake's harmonics to the 22nd (a 5-bladed propeller's
  // blade rate is the 5th).
  int radial_points = 11;
  int angular_points = 90;
};

struct HullBoundaryLayerWake {
  NominalWakeField field;             // a table over (r/R, θ), its mean the wake fraction
  double thickness_m = 0;             // the solved δ
  double nearest_hull_distance_m = 0; // smallest d over the grid
  double farthest_hull_distance_m = 0;
  std::size_t wetted_triangles = 0;   // projected triangles of the wetted hull ahead of the disk
};

// hull_body_frame: the hull surface in the ship's body frame at rest (x
// forward from the AP, z up from the calm waterline), the frame of
// geometry.centre_body_m. Errors name propeller.wake.hull_boundary_layer:
// a wake fraction outside (0, 1), no wetted triangle, or a mean the layer
// cannot reach (grid points on the surface itself).
Result<HullBoundaryLayerWake> hull_boundary_layer_wake(const TriangleMesh& hull_body_frame,
                                                       const PropellerGeometry& geometry,
                                                       const HullBoundaryLayerWakeOptions& options);

// Flat-plate turbulent boundary-layer thickness δ = 0.37 x Re_x^(−1/5),
// Re_x = U x / ν (Schlichting ch. XXI, with the 1/7-power profile), and its
// growth rate dδ/dx = 0.8 δ/x.
double flat_plate_boundary_layer_thickness_m(double length_m, double speed_mps, double kinematic_viscosity_m2ps);
double flat_plate_boundary_layer_growth_rate(double length_m, double speed_mps, double kinematic_viscosity_m2ps);

}  // namespace seaprop
