#include "engine/openfoam/wave_tank_dictionaries.h"

#include "engine/openfoam/foam_text.h"

namespace seaprop {
namespace {

using foam_text::header;
using foam_text::vertex;

// Air of the ISA standard atmosphere at sea level (15 °C): the tank's second phase.
constexpr double kAirDensity = 1.225, kAirKinematicViscosity = 1.46e-5;
constexpr double kSurfaceTension = 0.07;

std::string block_mesh_dict(const OpenFoamCasePlan& plan) {
  const WaveTankPlan& t = plan.wave_tank;
  const double l = t.length_m, w = t.width_m;
  std::string vertices, blocks;
  double z = 0;
  for (std::size_t level = 0; level <= t.z_segments.size(); ++level) {
    vertices += "    " + vertex(0, 0, z) + " " + vertex(l, 0, z) + " " + vertex(l, w, z) + " " + vertex(0, w, z) + "\n";
    if (level < t.z_segments.size()) z += t.z_segments[level].length_m;
  }
  std::string inlet, outlet, sides;
  for (std::size_t b = 0; b < t.z_segments.size(); ++b) {
    const auto v = [&](int i) { return std::to_string(4 * b + i); };
    const GradedSegment& s = t.z_segments[b];
    blocks += "    hex (" + v(0) + " " + v(1) + " " + v(2) + " " + v(3) + " " + v(4) + " " + v(5) + " " + v(6) + " " +
              v(7) + ") (" + std::to_string(t.x_cells) + " 1 " + std::to_string(s.cells) + ") simpleGrading (1 1 " +
              number_text(s.expansion) + ")\n";
    inlet += " (" + v(0) + " " + v(4) + " " + v(7) + " " + v(3) + ")";
    outlet += " (" + v(1) + " " + v(2) + " " + v(6) + " " + v(5) + ")";
    sides += " (" + v(0) + " " + v(1) + " " + v(5) + " " + v(4) + ") (" + v(3) + " " + v(7) + " " + v(6) + " " + v(2) + ")";
  }
  const auto top_v = [&](int i) { return std::to_string(4 * t.z_segments.size() + i); };
  return header("dictionary", "blockMeshDict") + "// The 2-D wave tank: x from the wave-making inlet to the wall, z up from the bottom,\n"
         "// the still water level z = " + number_text(t.depth_m) + " m on a face of the uniform band, " +
         mesh_preset_name(plan.mesh) + " preset (" + std::to_string(t.cell_count()) + " cells).\nscale 1;\n\nvertices\n(\n" +
         vertices + ");\n\nblocks\n(\n" + blocks + ");\n\nboundary\n(\n    inlet  { type patch; faces (" + inlet +
         "); }\n    outlet { type wall;  faces (" + outlet + "); }\n    ground { type wall;  faces ((0 3 2 1)); }\n"
         "    top    { type patch; faces ((" + top_v(0) + " " + top_v(1) + " " + top_v(2) + " " + top_v(3) + ")); }\n"
         "    sides  { type empty; faces (" + sides + "); }\n);\n";
}

std::string gauge_list(const WaveTankPlan& t) {
  std::string text = "(";
  for (double x : t.gauge_x_m) text += " " + number_text(x);
  return text + " )";
}

std::string control_dict(const OpenFoamCasePlan& plan) {
  const WaveTankPlan& t = plan.wave_tank;
  const std::string co = number_text(plan.max_courant);
  return header("dictionary", "controlDict") + "libs            (\"" + plan.plugin_path + "\");\n" +
         "application     interFoam;\nstartFrom       latestTime;\nstartTime       0;\nstopAt          endTime;\n"
         "endTime         " + number_text(plan.end_time_s) + ";\ndeltaT          " + number_text(plan.time_step_s) +
         ";\nwriteControl    adjustableRunTime;\nwriteInterval   " + number_text(plan.end_time_s / 4.0) +
         ";\npurgeWrite      2;\nwriteFormat     binary;\nwritePrecision  10;\nwriteCompression off;\n"
         "timeFormat      general;\ntimePrecision   10;\nrunTimeModifiable true;\n"
         "adjustTimeStep  yes;\nmaxCo           " + co + ";\nmaxAlphaCo      " + co + ";\nmaxDeltaT       " +
         number_text(t.max_time_step_s) + ";\n\n"
         "// This file is re-read while the solver runs (a stop request edits stopAt).\n"
         "OptimisationSwitches { fileModificationSkew 0; fileModificationChecking timeStamp; }\n\n"
         "functions\n{\n"
         "    // The sponge's reference velocity (at rest), for acousticDampingSource.\n"
         "    readURef\n    {\n        type            readFields;\n        libs            (\"libfieldFunctionObjects.so\");\n"
         "        fields          (URef);\n    }\n"
         "    // Elevation every lambda/8 (seaprop's plugin library: openfoam/waveGauges/waveGauges.H).\n"
         "    waveGauges\n    {\n        type            waveGauges;\n        libs            (\"" + plan.plugin_path +
         "\");\n        alpha           alpha.water;\n        stillWaterLevel " + number_text(t.depth_m) +
         ";\n        gaugeX          " + gauge_list(t) + ";\n    }\n}\n";
}

std::string wave_properties(const OpenFoamCasePlan& plan) {
  const WaveTankPlan& t = plan.wave_tank;
  return header("dictionary", "waveProperties") + "inlet\n{\n    alpha           alpha.water;\n    waveModel       " +
         t.wave_model + ";\n    nPaddle         1;\n    waveHeight      " + number_text(t.wave_height_m) +
         ";\n    waveAngle       0;\n    rampTime        " + number_text(t.ramp_time_s) +
         ";\n    activeAbsorption yes;\n    wavePeriod      " + number_text(t.wave_period_s) + ";\n}\n";
}

// acousticDampingSource's blend (1 − cos(π (d − r1)/(r2 − r1)))/2 over the
// distance d from a centre: a centre 1000 m upstream makes it a ramp in x
// from the sponge's start (0) to the wall (~1), relaxing U to URef = 0 at
// up to sponge_rate_per_s.
std::string fv_options(const OpenFoamCasePlan& plan) {
  const WaveTankPlan& t = plan.wave_tank;
  constexpr double kFarCentre = 1000.0;
  return header("dictionary", "fvOptions") +
         "sponge\n{\n    type            acousticDampingSource;\n    active          yes;\n"
         "    acousticDampingSourceCoeffs\n    {\n        selectionMode   all;\n        UName           U;\n"
         "        URef            URef;\n        centre          " +
         vertex(-kFarCentre, 0.5 * t.width_m, t.depth_m) + ";\n        radius1         " +
         number_text(kFarCentre + t.sponge_start_m) + ";\n        radius2         " +
         number_text(kFarCentre + t.length_m) + ";\n        frequency       " + number_text(t.sponge_rate_per_s) +
         ";\n        w               1;\n    }\n}\n";
}

std::vector<CaseFile> initial_fields() {
  const char* velocity = "[0 1 -1 0 0 0 0]";
  return {
      {"0/U", vof_field_file("volVectorField", "U", velocity, "uniform (0 0 0)",
                    "    inlet  { type waveVelocity; value uniform (0 0 0); }\n"
                    "    outlet { type fixedValue; value uniform (0 0 0); }\n"
                    "    ground { type fixedValue; value uniform (0 0 0); }\n"
                    "    top    { type pressureInletOutletVelocity; value uniform (0 0 0); }\n")},
      {"0/URef", vof_field_file("volVectorField", "URef", velocity, "uniform (0 0 0)",
                       "    \"(inlet|outlet|ground|top)\" { type calculated; value uniform (0 0 0); }\n")},
      {"0/alpha.water", vof_field_file("volScalarField", "alpha.water", "[0 0 0 0 0 0 0]", "uniform 0",
                              "    inlet  { type waveAlpha; value uniform 0; }\n"
                              "    outlet { type zeroGradient; }\n    ground { type zeroGradient; }\n"
                              "    top    { type inletOutlet; inletValue uniform 0; value uniform 0; }\n")},
      {"0/p_rgh", vof_field_file("volScalarField", "p_rgh", "[1 -1 -2 0 0 0 0]", "uniform 0",
                        "    \"(inlet|outlet|ground)\" { type fixedFluxPressure; value uniform 0; }\n"
                        "    top    { type totalPressure; p0 uniform 0; value uniform 0; }\n")},
  };
}

std::string set_fields_dict(const OpenFoamCasePlan& plan) {
  const WaveTankPlan& t = plan.wave_tank;
  return header("dictionary", "setFieldsDict") + "defaultFieldValues ( volScalarFieldValue alpha.water 0 );\n"
         "regions\n(\n    boxToCell\n    {\n        box " + vertex(-1, -1, -1) + " " +
         vertex(t.length_m + 1, t.width_m + 1, t.depth_m) +
         ";\n        fieldValues ( volScalarFieldValue alpha.water 1 );\n    }\n);\n";
}

// Along the tank only: each subdomain is a stretch of whole columns, so a
// gauge's column is on one processor (the waveGauges sums reduce anyway).
std::string decompose_par_dict(const OpenFoamCasePlan& plan) {
  return header("dictionary", "decomposeParDict") + "numberOfSubdomains " + std::to_string(plan.ranks) +
         ";\nmethod          simple;\ncoeffs\n{\n    n           (" + std::to_string(plan.ranks) +
         " 1 1);\n    delta       0.001;\n}\n";
}

}  // namespace

// Crank–Nicolson 0.9 keeps the first harmonic within 3 % of H/2 at mid-tank
// where Euler loses 15 % on the same mesh (the study's v14 vs v11).
std::string vof_fv_schemes() {
  return header("dictionary", "fvSchemes") +
         "ddtSchemes      { default CrankNicolson 0.9; }\ngradSchemes     { default Gauss linear; }\n"
         "divSchemes\n{\n    div(rhoPhi,U)   Gauss linearUpwind grad(U);\n    div(phi,alpha)  Gauss vanLeer;\n"
         "    div(phirb,alpha) Gauss linear;\n    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;\n}\n"
         "laplacianSchemes { default Gauss linear corrected; }\ninterpolationSchemes { default linear; }\n"
         "snGradSchemes   { default corrected; }\n";
}

// interFoam refuses Crank–Nicolson with alpha sub-cycles: nAlphaSubCycles 1.
std::string vof_fv_solution() {
  return header("dictionary", "fvSolution") +
         "solvers\n{\n    \"alpha.water.*\"\n    {\n        nAlphaCorr      1;\n        nAlphaSubCycles 1;\n"
         "        cAlpha          1;\n        MULESCorr       no;\n        nLimiterIter    5;\n"
         "        solver          smoothSolver;\n        smoother        symGaussSeidel;\n"
         "        tolerance       1e-8;\n        relTol          0;\n    }\n"
         "    \"pcorr.*\"    { solver PCG; preconditioner DIC; tolerance 1e-6; relTol 0; }\n"
         "    p_rgh        { solver PCG; preconditioner DIC; tolerance 1e-7; relTol 0.05; }\n"
         "    p_rghFinal   { solver PCG; preconditioner DIC; tolerance 1e-7; relTol 0; }\n"
         "    \"(U|UFinal)\" { solver PBiCGStab; preconditioner DILU; tolerance 1e-7; relTol 0; }\n}\n\n"
         "PIMPLE\n{\n    momentumPredictor no;\n    nOuterCorrectors 1;\n    nCorrectors     2;\n"
         "    nNonOrthogonalCorrectors 0;\n}\n\nrelaxationFactors { equations { \".*\" 1; } }\n";
}

std::string vof_transport_properties(const OpenFoamCasePlan& plan) {
  return header("dictionary", "transportProperties") + "phases (water air);\nwater\n{\n    transportModel  Newtonian;\n"
         "    nu              " + number_text(plan.kinematic_viscosity_m2ps) + ";\n    rho             " +
         number_text(plan.water_density_kgpm3) + ";\n}\nair\n{\n    transportModel  Newtonian;\n    nu              " +
         number_text(kAirKinematicViscosity) + ";\n    rho             " + number_text(kAirDensity) +
         ";\n}\nsigma           " + number_text(kSurfaceTension) + ";\n";
}

std::string vof_field_file(const char* cls, const char* name, const char* dimensions, const std::string& internal,
                           const std::string& boundary, const char* sides_type) {
  return header(cls, name) + "dimensions      " + dimensions + ";\ninternalField   " + internal +
         ";\nboundaryField\n{\n" + boundary + "    sides  { type " + sides_type + "; }\n}\n";
}

std::vector<CaseFile> wave_tank_case_files(const OpenFoamCasePlan& plan) {
  std::vector<CaseFile> files = {
      {"system/blockMeshDict", block_mesh_dict(plan)},
      {"system/controlDict", control_dict(plan)},
      {"system/fvSchemes", vof_fv_schemes()},
      {"system/fvSolution", vof_fv_solution()},
      {"system/setFieldsDict", set_fields_dict(plan)},
      {"system/decomposeParDict", decompose_par_dict(plan)},
      {"constant/waveProperties", wave_properties(plan)},
      {"constant/fvOptions", fv_options(plan)},
      {"constant/g", header("uniformDimensionedVectorField", "g") + "dimensions      [0 1 -2 0 0 0 0];\nvalue           (0 0 " +
                         number_text(-plan.gravity_mps2) + ");\n"},
      {"constant/transportProperties", vof_transport_properties(plan)},
      {"constant/turbulenceProperties", header("dictionary", "turbulenceProperties") + "simulationType  laminar;\n"},
      {"Allrun", allrun_script(plan, {"blockMesh", "setFields"})},
      {"case.foam", ""},  // ParaView opens the case through this file
  };
  for (auto& f : initial_fields()) files.push_back(std::move(f));
  return files;
}

}  // namespace seaprop
