#include "engine/openfoam/openfoam_dictionaries.h"

#include <cmath>
#include <fstream>

#include "engine/openfoam/below_waves_dictionaries.h"
#include "engine/openfoam/foam_text.h"
#include "engine/openfoam/number_text.h"
#include "engine/openfoam/wave_tank_dictionaries.h"

namespace seaprop {
namespace {

using foam_text::grading;
using foam_text::header;
using foam_text::total_cells;
using foam_text::total_length;
using foam_text::vertex;

std::string block_mesh_dict(const OpenFoamCasePlan& plan) {
  const BoxMesh& b = plan.box;
  const double x0 = b.x_min_m, x1 = x0 + total_length(b.x_segments);
  const double c0 = b.cross_min_m, c1 = c0 + total_length(b.cross_segments);
  const int nx = total_cells(b.x_segments), nc = total_cells(b.cross_segments);
  const std::string gx = grading(b.x_segments, x1 - x0), gc = grading(b.cross_segments, c1 - c0);
  return header("dictionary", "blockMeshDict") +
         "// The open-water box: x along the stream, the disk at the origin, " + mesh_preset_name(plan.mesh) +
         " preset (" + std::to_string(b.cell_count()) + " cells).\nscale 1;\n\nvertices\n(\n    " +
         vertex(x0, c0, c0) + " " + vertex(x1, c0, c0) + " " + vertex(x1, c1, c0) + " " + vertex(x0, c1, c0) + "\n    " +
         vertex(x0, c0, c1) + " " + vertex(x1, c0, c1) + " " + vertex(x1, c1, c1) + " " + vertex(x0, c1, c1) +
         "\n);\n\nblocks\n(\n    hex (0 1 2 3 4 5 6 7) (" + std::to_string(nx) + " " + std::to_string(nc) + " " +
         std::to_string(nc) + ")\n    simpleGrading\n    (\n        " + gx + "\n        " + gc + "\n        " + gc +
         "\n    )\n);\n\nboundary\n(\n    inlet  { type patch; faces ((0 4 7 3)); }\n"
         "    outlet { type patch; faces ((1 2 6 5)); }\n"
         "    sides  { type symmetry; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }\n);\n";
}

std::string control_dict(const OpenFoamCasePlan& plan) {
  const double rho = plan.water_density_kgpm3;
  return header("dictionary", "controlDict") + "libs            (\"" + plan.plugin_path + "\");\n" +
         "application     " + openfoam_solver(plan) + ";\nstartFrom       latestTime;\nstartTime       0;\n"
         "stopAt          endTime;\nendTime         " + number_text(plan.end_time_s) + ";\ndeltaT          " +
         number_text(plan.time_step_s) + ";\nwriteControl    runTime;\nwriteInterval   " + number_text(plan.end_time_s / 4.0) +
         ";\npurgeWrite      2;\nwriteFormat     binary;\nwritePrecision  10;\nwriteCompression off;\n"
         "timeFormat      general;\ntimePrecision   10;\nrunTimeModifiable true;\nadjustTimeStep  no;\n\n"
         "// The fvOptions and this file are re-read while the solver runs (a stop request edits stopAt).\n"
         "OptimisationSwitches { fileModificationSkew 0; fileModificationChecking timeStamp; }\n\n"
         "functions\n{\n"
         "    // The momentum balance of the disk's source (docs/openfoam_backend.md): the momentum flux\n"
         "    // through inlet and outlet and the pressure and viscous forces on them.\n"
         "    inletMomentumFlux\n    {\n        type            surfaceFieldValue;\n"
         "        libs            (\"libfieldFunctionObjects.so\");\n        regionType      patch;\n"
         "        name            inlet;\n        operation       weightedSum;\n        weightField     phi;\n"
         "        fields          (U);\n        writeFields     false;\n        log             false;\n    }\n"
         "    outletMomentumFlux\n    {\n        $inletMomentumFlux;\n        name            outlet;\n    }\n"
         "    boundaryForces\n    {\n        type            forces;\n        libs            (\"libforces.so\");\n"
         "        patches         (inlet outlet);\n        rho             rhoInf;\n        rhoInf          " +
         number_text(rho) + ";\n        CofR            (0 0 0);\n        log             false;\n    }\n}\n";
}

std::string fv_schemes() {
  return header("dictionary", "fvSchemes") +
         "ddtSchemes      { default Euler; }\ngradSchemes     { default Gauss linear; }\n"
         "divSchemes\n{\n    default                         none;\n"
         "    div(phi,U)                      Gauss linearUpwind grad(U);\n"
         "    div(phi,k)                      Gauss upwind;\n    div(phi,omega)                  Gauss upwind;\n"
         "    div((nuEff*dev2(T(grad(U)))))   Gauss linear;\n}\n"
         "laplacianSchemes { default Gauss linear corrected; }\ninterpolationSchemes { default linear; }\n"
         "snGradSchemes   { default corrected; }\nwallDist        { method meshWave; }\n";
}

std::string fv_solution() {
  return header("dictionary", "fvSolution") +
         "// Thesis chapter 2: PBiCGStab + DIC for the pressure (abs 1e-6, rel 1e-3), symmetric\n"
         "// Gauss-Seidel for U and turbulence, PIMPLE with 2 outer correctors.\n"
         "solvers\n{\n    p\n    {\n        solver          PBiCGStab;\n        preconditioner  DIC;\n"
         "        tolerance       1e-6;\n        relTol          1e-3;\n    }\n"
         "    pFinal\n    {\n        $p;\n        relTol          0;\n    }\n"
         "    \"(U|k|omega)\"\n    {\n        solver          smoothSolver;\n        smoother        symGaussSeidel;\n"
         "        tolerance       1e-8;\n        relTol          0.1;\n    }\n"
         "    \"(U|k|omega)Final\"\n    {\n        $U;\n        relTol          0;\n    }\n}\n\n"
         "PIMPLE\n{\n    momentumPredictor       yes;\n    nOuterCorrectors        2;\n    nCorrectors             2;\n"
         "    nNonOrthogonalCorrectors 0;\n}\n";
}

}  // namespace

std::string open_water_table(const OpenFoamCasePlan& plan) {
  std::string text = "openWaterTable\n(\n    // J KT KQ: " + plan.open_water_source + "\n";
  for (const auto& row : plan.open_water)
    text += "    (" + number_text(row.advance_ratio) + " " + number_text(row.kt) + " " + number_text(row.kq) + ")\n";
  return text + ");\n";
}

namespace {

}  // namespace

std::string disk_fv_option(const OpenFoamCasePlan& plan) {
  return "// The thesis's actuator disk (Section 3.1, Algorithm 1): openfoam/actuatorDiskPropeller.H.\n"
         "propeller\n{\n    type            actuatorDiskPropeller;\n    active          yes;\n"
         "    actuatorDiskPropellerCoeffs\n    {\n        fields          (U);\n        origin          " +
         vertex(plan.disk_origin_m[0], plan.disk_origin_m[1], plan.disk_origin_m[2]) + ";\n"
         "        axis            (-1 0 0);   // thrust upstream: the stream is along +x\n"
         "        diameter        " + number_text(plan.diameter_m) + ";\n        hubDiameter     " + number_text(plan.hub_diameter_m) +
         ";\n        thickness       " + number_text(plan.thickness_m) + ";\n        rhoInf          " +
         number_text(plan.water_density_kgpm3) + ";\n        rotation        " + (plan.right_handed ? "right" : "left") +
         ";\n        activationTime  " + number_text(plan.activation_time_s) + ";\n        rampTime        " +
         number_text(plan.load_ramp_s) + ";\n        rpmMode         fixed;\n        n               " + number_text(plan.rps) +
         ";\n        suctionCorrection " + (plan.suction_correction ? "yes" : "no") +
         ";\n        inflowSampling  " + plan.inflow_sampling +
         ";\n        correctionTolerance " + number_text(plan.corrector_tolerance) + ";\n        maxCorrectionIterations " +
         std::to_string(plan.max_corrector_iterations) + ";\n        outOfRange      " +
         (plan.extrapolate_out_of_range ? "linear" : "error") + ";\n        #include        \"openWaterTable\"\n    }\n}\n";
}

namespace {

std::string fv_options(const OpenFoamCasePlan& plan) { return header("dictionary", "fvOptions") + disk_fv_option(plan); }

struct Inlet {
  double k, omega;
};

// k = 1.5 (I U)², ω = √k / (Cμ^¼ ℓ) (the usual inlet estimate from an
// intensity I and a mixing length ℓ; Cμ = 0.09).
Inlet inlet_turbulence(const OpenFoamCasePlan& plan) {
  const double k = 1.5 * std::pow(plan.turbulence_intensity * plan.inflow_mps, 2);
  return {k, std::sqrt(k) / (std::pow(0.09, 0.25) * plan.turbulence_length_m)};
}

std::string scalar_field(const char* name, const char* dimensions, double value, bool fixed_inlet) {
  const std::string v = "uniform " + number_text(value);
  const std::string inlet = fixed_inlet ? "{ type fixedValue; value " + v + "; }" : "{ type zeroGradient; }";
  return header("volScalarField", name) + "dimensions      " + dimensions + ";\ninternalField   " + v +
         ";\nboundaryField\n{\n    inlet  " + inlet + "\n    outlet { type inletOutlet; inletValue " + v +
         "; value " + v + "; }\n    sides  { type symmetry; }\n}\n";
}

std::vector<CaseFile> initial_fields(const OpenFoamCasePlan& plan) {
  const Inlet inlet = inlet_turbulence(plan);
  const std::string u = "uniform (" + number_text(plan.inflow_mps) + " 0 0)";
  return {
      {"0/U", header("volVectorField", "U") +
                  "dimensions      [0 1 -1 0 0 0 0];\ninternalField   " + u +
                  ";   // a towing tank at speed: the disk starts in the uniform stream\nboundaryField\n{\n"
                  "    inlet  { type fixedValue; value " + u + "; }\n"
                  "    outlet { type inletOutlet; inletValue uniform (0 0 0); value " + u + "; }\n"
                  "    sides  { type symmetry; }\n}\n"},
      {"0/p", header("volScalarField", "p") +
                  "dimensions      [0 2 -2 0 0 0 0];\ninternalField   uniform 0;\nboundaryField\n{\n"
                  "    inlet  { type zeroGradient; }\n    outlet { type fixedValue; value uniform 0; }\n"
                  "    sides  { type symmetry; }\n}\n"},
      {"0/k", scalar_field("k", "[0 2 -2 0 0 0 0]", inlet.k, true)},
      {"0/omega", scalar_field("omega", "[0 0 -1 0 0 0 0]", inlet.omega, true)},
      {"0/nut", header("volScalarField", "nut") +
                    "dimensions      [0 2 -1 0 0 0 0];\ninternalField   uniform 0;\nboundaryField\n{\n"
                    "    inlet  { type calculated; value uniform 0; }\n"
                    "    outlet { type calculated; value uniform 0; }\n    sides  { type symmetry; }\n}\n"},
  };
}

std::string decompose_par_dict(const OpenFoamCasePlan& plan) {
  const auto n = hierarchical_split(plan.ranks, plan.box);
  return header("dictionary", "decomposeParDict") + "numberOfSubdomains " + std::to_string(plan.ranks) +
         ";\n// hierarchical: Debian's v1912 packages ship scotch and metis without a working decomposition\nmethod          hierarchical;\n"
         "coeffs\n{\n    n           (" + std::to_string(n[0]) + " " + std::to_string(n[1]) + " " +
         std::to_string(n[2]) + ");\n    order       xyz;\n}\n";
}

}  // namespace

const char* openfoam_solver(const OpenFoamCasePlan& plan) {
  return plan.domain == OpenFoamDomainKind::kPropellerOpenWater ? "pimpleFoam" : "interFoam";
}

std::string allrun_script(const OpenFoamCasePlan& plan, const std::vector<std::string>& preparation_tools) {
  const std::string solver = openfoam_solver(plan);
  std::string run = solver + " > log." + solver + " 2>&1\n";
  std::string tools;
  for (const auto& tool : preparation_tools) tools += tool + " > log." + tool + " 2>&1\n";
  if (plan.ranks > 1) {
    tools += "decomposePar -force > log.decomposePar 2>&1\n";
    run = "mpirun -np " + std::to_string(plan.ranks) + " $MPI_ROOT_FLAG " + solver + " -parallel > log." + solver +
          " 2>&1\n";
  }
  return "#!/bin/sh\n# What `seaprop run --backend openfoam` ran in this directory (" +
         std::string(mesh_preset_name(plan.mesh)) + " preset, " + std::to_string(plan.ranks) +
         " rank(s)).\n# Debian's OpenFOAM needs only WM_PROJECT_DIR; do not source its etc/bashrc.\nset -e\n"
         "cd \"$(dirname \"$0\")\"\nexport WM_PROJECT_DIR=\"${WM_PROJECT_DIR:-/usr/share/openfoam}\"\n"
         "MPI_ROOT_FLAG=\"\"; [ \"$(id -u)\" -eq 0 ] && MPI_ROOT_FLAG=--allow-run-as-root\n" + tools + run;
}

std::array<int, 3> hierarchical_split(int ranks, const BoxMesh& box) {
  std::array<double, 3> cells = {static_cast<double>(total_cells(box.x_segments)),
                                 static_cast<double>(total_cells(box.cross_segments)),
                                 static_cast<double>(total_cells(box.cross_segments))};
  std::vector<int> primes;
  for (int n = ranks, p = 2; n > 1;) {
    if (n % p == 0) {
      primes.push_back(p);
      n /= p;
    } else {
      p = p * p > n ? n : p + 1;
    }
  }
  std::array<int, 3> split = {1, 1, 1};
  for (auto it = primes.rbegin(); it != primes.rend(); ++it) {
    std::size_t most = 0;
    for (std::size_t d = 1; d < 3; ++d)
      if (cells[d] / split[d] > cells[most] / split[most]) most = d;
    split[most] *= *it;
  }
  return split;
}

std::vector<CaseFile> openfoam_case_files(const OpenFoamCasePlan& plan) {
  if (plan.domain == OpenFoamDomainKind::kWaveTank) return wave_tank_case_files(plan);
  if (plan.domain == OpenFoamDomainKind::kPropellerBelowWaves) return below_waves_case_files(plan);
  std::vector<CaseFile> files = {
      {"system/blockMeshDict", block_mesh_dict(plan)},
      {"system/controlDict", control_dict(plan)},
      {"system/fvSchemes", fv_schemes()},
      {"system/fvSolution", fv_solution()},
      {"system/decomposeParDict", decompose_par_dict(plan)},
      {"constant/fvOptions", fv_options(plan)},
      {"constant/openWaterTable", open_water_table(plan)},
      {"constant/transportProperties", header("dictionary", "transportProperties") +
                                           "transportModel  Newtonian;\nnu              " +
                                           number_text(plan.kinematic_viscosity_m2ps) + ";\n"},
      {"constant/turbulenceProperties", header("dictionary", "turbulenceProperties") +
                                            "simulationType  RAS;\nRAS\n{\n    RASModel        kOmegaSST;\n"
                                            "    turbulence      on;\n    printCoeffs     off;\n}\n"},
      {"Allrun", allrun_script(plan, {"blockMesh"})},
      {"case.foam", ""},  // ParaView opens the case through this file
  };
  for (auto& field : initial_fields(plan)) files.push_back(std::move(field));
  return files;
}

Status write_case_files(const std::filesystem::path& directory, const std::vector<CaseFile>& files) {
  for (const auto& file : files) {
    const std::filesystem::path path = directory / file.path;
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) return Status::internal("cannot create " + path.parent_path().string() + ": " + ec.message());
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << file.text;
    if (!out) return Status::internal("cannot write " + path.string());
    if (file.path == "Allrun")
      std::filesystem::permissions(path, std::filesystem::perms::owner_exec | std::filesystem::perms::group_exec,
                                   std::filesystem::perm_options::add, ec);
  }
  return Status::ok();
}

}  // namespace seaprop
