// The openfoam backend's plan of a CFD case: every number its dictionaries
// need, derived from a CaseSpec (through the built-in engine's CaseModel, so
// that defaults, estimates and the open-water curve are the same), or the list
// of the case's fields that the backend cannot honour.
//
// The mapping of every CaseSpec field is the table in docs/openfoam_backend.md;
// plan_openfoam_case() is its implementation: what maps is copied into the
// plan, what cannot be honoured is refused by field path ("not supported by
// the openfoam backend: ..."), and what the domain has no use for (the hull,
// in an open-water domain) is listed in the plan's notes.
//
// Usage:
//   ASSIGN_OR_RETURN(auto model, build_case_model(spec));
//   OpenFoamRunOptions options{MeshPreset::kCoarse, /*ranks=*/1, plugin};
//   ASSIGN_OR_RETURN(OpenFoamCasePlan plan, plan_openfoam_case(*model, options));
//   auto files = openfoam_case_files(plan);   // engine/openfoam/openfoam_dictionaries.h
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "engine/common/status.h"
#include "engine/simulation/case_model.h"

namespace seaprop {

// Mesh resolution presets: each multiplies every block's cell count of the
// coarser one by kMeshRefinementRatio in each direction (blockMesh's
// expansion ratios kept), so a study over the three is a systematic
// refinement with a constant ratio, as a GCI needs (thesis Section 2.3).
enum class MeshPreset { kCoarse, kMedium, kFine };
inline constexpr double kMeshRefinementRatio = 1.5;
Result<MeshPreset> parse_mesh_preset(std::string_view name);
const char* mesh_preset_name(MeshPreset preset);

struct OpenFoamRunOptions {
  MeshPreset mesh = MeshPreset::kCoarse;
  int ranks = 1;            // MPI ranks: 1 = serial; 2..kMaxOpenFoamRanks = decomposePar + mpirun
  std::string plugin_path;  // libseapropActuatorDiskPropeller.so, absolute
};
inline constexpr int kMaxOpenFoamRanks = 1024;

// One blockMesh edge segment: `cells` cells over `length_m`, the last cell
// `expansion` times the first (blockMesh's simpleGrading ratio).
struct GradedSegment {
  double length_m = 0;
  int cells = 0;
  double expansion = 1;
};

// The mesh of the open-water box: x along the stream (the disk at x = 0),
// y and z across it with the same segments (the section is square).
struct BoxMesh {
  double x_min_m = 0;
  std::vector<GradedSegment> x_segments;
  double cross_min_m = 0;
  std::vector<GradedSegment> cross_segments;
  double smallest_cell_m = 0;  // along x through the disk: sets the time step
  long long cell_count() const;
};

// The 2-D numerical wave tank (domain WAVE_TANK): x along the tank from the
// wave-making inlet (x = 0) to a wall at x = length, z up from the bottom
// (the still water surface at z = depth), one cell across in y. The settings
// are the measured study's best (docs/openfoam_backend.md, "The wave tank").
struct WaveTankPlan {
  std::string wave_model;           // OpenFOAM's waveModel: StokesI, StokesII, StokesV
  double wave_height_m = 0;
  double wave_period_s = 0;         // the period at the inlet (the tank's own dispersion)
  double wavelength_m = 0;
  double depth_m = 0;
  double group_velocity_mps = 0;    // c_g = ω/(2k) (1 + 2kh / sinh 2kh)
  double ramp_time_s = 0;           // waveProperties rampTime
  double length_m = 0;              // 4 λ
  double sponge_start_m = 0;        // 2.5 λ: the acousticDampingSource layer to the wall
  double sponge_rate_per_s = 0;     // its damping rate at the wall: ω
  double width_m = 0;               // the one cell across (empty sides)
  int x_cells = 0;
  // z segments, bottom to top: below the band, the band (uniform, the still
  // water level on a face), above it to the top.
  std::vector<GradedSegment> z_segments;
  double band_half_height_m = 0;    // the uniform band spans depth ± this
  std::vector<double> gauge_x_m;    // every λ/8, each at the centre of the column holding it
  int mid_gauge = 0;                // index of the gauge at 2 λ (mid-tank)
  double max_time_step_s = 0;       // maxDeltaT
  // Analysis windows (whole periods are taken inside them):
  // the incident wave alone at mid-tank: after the ramp and the front's
  // arrival, before the wall's first reflection returns;
  double incident_window_start_s = 0, incident_window_end_s = 0;
  // the reflection: gauges 1.5 λ .. 2.5 λ, after the reflected front has
  // passed all of them, to the end of the run.
  int reflection_first_gauge = 0, reflection_last_gauge = 0;
  double reflection_window_start_s = 0;
  long long cell_count() const;
};

// The disk below a regular head wave, no hull (domain PROPELLER_BELOW_WAVES),
// in the propeller's frame: x along the stream (inlet at −λ/2, the disk at
// x = 0, the outlet 1.5 λ behind it), y across (symmetry sides), z up with
// the still water at z = 0. The wave enters at the encounter frequency with
// the stream (openfoam/waveCurrentInlet).
struct BelowWavesPlan {
  int wave_order = 2;                // Stokes order of the inlet (1 or 2)
  double wave_height_m = 0;
  double wavelength_m = 0;
  double depth_m = 0;
  double intrinsic_period_s = 0;     // relative to the water, the tank's dispersion
  double encounter_period_s = 0;     // 2π / (ω0 + k U_c)
  double current_mps = 0;            // U_c: the stream past the disk
  double ramp_time_s = 0;
  double disk_depth_m = 0;           // the disk's centre below the still water
  double x_min_m = 0, y_min_m = 0, z_min_m = 0;
  std::vector<GradedSegment> x_segments, y_segments, z_segments;
  double sponge_start_m = 0;         // λ/2 behind the disk, to the outlet
  double sponge_rate_per_s = 0;      // at the outlet: ω_e
  std::vector<double> gauge_x_m;     // −λ/4, 0 (the disk's plane), +λ/4
  double gauge_y_m = 0;              // beside the disk, outside its slipstream
  int disk_gauge = 1;
  double max_time_step_s = 0;
  long long cell_count() const;
};

struct OpenWaterRow {
  double advance_ratio = 0, kt = 0, kq = 0;
};

enum class OpenFoamDomainKind { kPropellerOpenWater, kWaveTank, kPropellerBelowWaves };

struct OpenFoamCasePlan {
  OpenFoamDomainKind domain = OpenFoamDomainKind::kPropellerOpenWater;
  std::string case_name;
  MeshPreset mesh = MeshPreset::kCoarse;
  int ranks = 1;
  std::string plugin_path;

  // Fluid and inflow
  double water_density_kgpm3 = 0;
  double kinematic_viscosity_m2ps = 0;
  double gravity_mps2 = 0;
  double inflow_mps = 0;             // V (1 − w): the disk's undisturbed advance velocity
  double ship_speed_mps = 0;         // V: the series' speed channel
  double turbulence_intensity = 0;   // inlet k = 1.5 (I U)²
  double turbulence_length_m = 0;    // inlet ω = √k / (Cμ^¼ ℓ)

  // Propeller (the plugin's dictionary)
  std::array<double, 3> disk_origin_m = {0, 0, 0};  // the disk's centre in the CFD frame
  double diameter_m = 0;
  double hub_diameter_m = 0;
  double thickness_m = 0;
  bool right_handed = true;
  double rps = 0;
  bool suction_correction = true;
  std::string inflow_sampling = "flux";  // the plugin's inflowSampling: flux, cells or plane
  double activation_time_s = 0;
  double load_ramp_s = 0;
  int max_corrector_iterations = 50;
  double corrector_tolerance = 1e-10;
  std::vector<OpenWaterRow> open_water;
  bool extrapolate_out_of_range = false;
  std::string open_water_source;

  // Mesh and time
  BoxMesh box;
  double time_step_s = 0;
  double end_time_s = 0;
  double max_courant = 0;
  double courant_velocity_mps = 0;   // the speed the time step was set for
  double analysis_start_s = 0;
  std::int64_t output_every_steps = 1;

  // WAVE_TANK only (the propeller fields above are unused there)
  WaveTankPlan wave_tank;
  // PROPELLER_BELOW_WAVES only (with the propeller fields; box unused)
  BelowWavesPlan below_waves;

  // What the domain leaves out of the case, for the summary's notes.
  std::vector<std::string> notes;

  long long cell_count() const;
};

// The plan for `model`'s case, or InvalidArgument listing every field the
// backend cannot honour, one per line: "<field path>: not supported by the
// openfoam backend (<reason>)".
Result<OpenFoamCasePlan> plan_openfoam_case(const CaseModel& model, const OpenFoamRunOptions& options);

// A blockMesh segment of `length_m` whose cells grow geometrically from
// `fine_cell_m` at one end by at most `max_growth` per cell (the fewest such
// cells), the expansion solved so that the cells fill the length exactly.
GradedSegment graded_segment(double length_m, double fine_cell_m, double max_growth);

}  // namespace seaprop
