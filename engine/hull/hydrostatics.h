// Hydrostatics of a hull surface at given draughts and trim.
//
// Each triangle is clipped exactly against the (inclined) calm waterplane;
// the volume integrals follow from the divergence theorem over the wetted
// surface closed by the waterplane, with fields chosen to vanish on the
// waterplane (e.g. ∇ = ∫ z n_z dS in the waterline frame), and the
// waterplane integrals from the closure identity ∫_wp f dA = −∫_wet f n_z dS
// for f(x, y). Only the wetted part of the surface enters, so an open deck
// or an open transom above the water does not matter. The surface must be
// closed below the water: this is verified by computing the waterplane area
// also from the clipped waterline contour (Green's theorem); disagreement is
// a kFailedPrecondition naming both values. Triangle orientation may be
// outward or inward (detected from the sign of the volume) but must be
// consistent.
//
// Usage:
//   HydrostaticsInput in;
//   in.placement = {.lpp_m = 5.976, .draughts = {0.244, 0.244}};
//   in.reference_point_m = {lcg, 0, vcg};   // keel frame
//   Result<Hydrostatics> h = compute_hydrostatics(mesh, in);
#pragma once

#include <Eigen/Core>

#include "engine/common/constants.h"
#include "engine/common/status.h"
#include "engine/hull/hull_mesh.h"
#include "engine/hull/stl_reader.h"

namespace seaprop {

struct HydrostaticsInput {
  WaterlinePlacement placement;
  double density_kgpm3 = 1025.0;
  double gravity_mps2 = kStandardGravity_mps2;
  // Point the restoring coefficients refer to (the CG), keel frame.
  Eigen::Vector3d reference_point_m = Eigen::Vector3d::Zero();
};

// Lengths in the keel frame unless noted; second moments of the waterplane
// about its centroid (LCF), measured in the waterplane.
struct Hydrostatics {
  double volume_m3 = 0;
  double displacement_kg = 0;
  Eigen::Vector3d centre_of_buoyancy_m = Eigen::Vector3d::Zero();  // (LCB, TCB, KB)
  double waterplane_area_m2 = 0;
  double lcf_m = 0;
  double waterplane_inertia_transverse_m4 = 0;
  double waterplane_inertia_longitudinal_m4 = 0;
  double bm_transverse_m = 0;
  double bm_longitudinal_m = 0;
  double gm_transverse_m = 0;    // KB + BM_T − KG, KG = reference z
  double gm_longitudinal_m = 0;  // KB + BM_L − KG
  double wetted_surface_m2 = 0;
  double waterline_x_min_m = 0, waterline_x_max_m = 0;  // waterline frame
  double waterline_beam_m = 0;
  double submerged_x_min_m = 0, submerged_x_max_m = 0;  // waterline frame
  // Restoring coefficients about the reference point (Faltinsen 1990, Sea
  // Loads on Ships and Offshore Structures, Eq. 2.104 ff.):
  // C33 = ρg Awp, C35 = C53 = −ρg ∫ (x − xr) dA,
  // C55 = ρg [∫ (x − xr)² dA + ∇ (zB − zr)] (= ρg ∇ GM_L when xr = LCF).
  double c33_npm = 0;
  double c35_n = 0;
  double c55_nm = 0;
};

Result<Hydrostatics> compute_hydrostatics(const TriangleMesh& keel_frame_mesh, const HydrostaticsInput& input);

// Check mode: the computed displacement and LCB against a case's mass and CG.
struct EquilibriumCheck {
  double displacement_kg = 0;
  double mass_kg = 0;
  double imbalance_kg = 0;        // displacement − mass (+: the hull would rise)
  double imbalance_fraction = 0;  // imbalance / mass
  double lcb_m = 0;               // keel frame
  double lcg_m = 0;
  double lever_m = 0;             // x_B − x_G, horizontal (waterline frame)
  double trimming_moment_nm = 0;  // −ρg∇·lever, about +y (+: bow down)
};

EquilibriumCheck check_equilibrium(const Hydrostatics& h, const HydrostaticsInput& input, double mass_kg);

struct EquilibriumOptions {
  double tolerance_fraction = 1e-9;  // on |ρ∇/m − 1| and |lever|/Lpp
  int max_iterations = 40;
};

// Free sinkage and trim at rest: draughts with ρ∇ = m and the centre of
// buoyancy vertically below the CG (input.reference_point_m), by Newton
// iteration with a finite-difference Jacobian starting from
// input.placement.draughts. kFailedPrecondition when it does not converge.
Result<Draughts> solve_equilibrium_draughts(const TriangleMesh& keel_frame_mesh, const HydrostaticsInput& input,
                                            double mass_kg, const EquilibriumOptions& options = {});

}  // namespace seaprop
