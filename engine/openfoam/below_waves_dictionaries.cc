#include "engine/openfoam/below_waves_dictionaries.h"

#include "engine/openfoam/foam_text.h"
#include "engine/openfoam/wave_tank_dictionaries.h"

namespace seaprop {
namespace {

using foam_text::grading;
using foam_text::header;
using foam_text::total_cells;
using foam_text::total_length;
using foam_text::vertex;

std::string block_mesh_dict(const OpenFoamCasePlan& plan) {
  const BelowWavesPlan& w = plan.below_waves;
  const double x0 = w.x_min_m, x1 = x0 + total_length(w.x_segments);
  const double y0 = w.y_min_m, y1 = y0 + total_length(w.y_segments);
  const double z0 = w.z_min_m, z1 = z0 + total_length(w.z_segments);
  return header("dictionary", "blockMeshDict") +
         "// The disk below the wave: x along the stream (the disk at x = 0), z up (still water at z = 0), " +
         mesh_preset_name(plan.mesh) + " preset (" + std::to_string(w.cell_count()) + " cells).\nscale 1;\n\nvertices\n(\n    " +
         vertex(x0, y0, z0) + " " + vertex(x1, y0, z0) + " " + vertex(x1, y1, z0) + " " + vertex(x0, y1, z0) + "\n    " +
         vertex(x0, y0, z1) + " " + vertex(x1, y0, z1) + " " + vertex(x1, y1, z1) + " " + vertex(x0, y1, z1) +
         "\n);\n\nblocks\n(\n    hex (0 1 2 3 4 5 6 7) (" + std::to_string(total_cells(w.x_segments)) + " " +
         std::to_string(total_cells(w.y_segments)) + " " + std::to_string(total_cells(w.z_segments)) +
         ")\n    simpleGrading\n    (\n        " + grading(w.x_segments, x1 - x0) + "\n        " +
         grading(w.y_segments, y1 - y0) + "\n        " + grading(w.z_segments, z1 - z0) +
         "\n    )\n);\n\nboundary\n(\n    inlet  { type patch; faces ((0 4 7 3)); }\n"
         "    outlet { type patch; faces ((1 2 6 5)); }\n    bottom { type wall;  faces ((0 3 2 1)); }\n"
         "    top    { type patch; faces ((4 5 6 7)); }\n"
         "    sides  { type symmetry; faces ((0 1 5 4) (3 7 6 2)); }\n);\n";
}

std::string list_of(const std::vector<double>& values) {
  std::string text = "(";
  for (double v : values) text += " " + number_text(v);
  return text + " )";
}

std::string control_dict(const OpenFoamCasePlan& plan) {
  const BelowWavesPlan& w = plan.below_waves;
  const std::string co = number_text(plan.max_courant);
  return header("dictionary", "controlDict") + "libs            (\"" + plan.plugin_path + "\");\n" +
         "application     interFoam;\nstartFrom       latestTime;\nstartTime       0;\nstopAt          endTime;\n"
         "endTime         " + number_text(plan.end_time_s) + ";\ndeltaT          " + number_text(plan.time_step_s) +
         ";\nwriteControl    adjustableRunTime;\nwriteInterval   " + number_text(plan.end_time_s / 4.0) +
         ";\npurgeWrite      2;\nwriteFormat     binary;\nwritePrecision  10;\nwriteCompression off;\n"
         "timeFormat      general;\ntimePrecision   10;\nrunTimeModifiable true;\n"
         "adjustTimeStep  yes;\nmaxCo           " + co + ";\nmaxAlphaCo      " + co + ";\nmaxDeltaT       " +
         number_text(w.max_time_step_s) + ";\n\n"
         "// The fvOptions and this file are re-read while the solver runs (a stop request edits stopAt).\n"
         "OptimisationSwitches { fileModificationSkew 0; fileModificationChecking timeStamp; }\n\n"
         "functions\n{\n"
         "    // The sponge's reference velocity (the stream), for acousticDampingSource.\n"
         "    readURef\n    {\n        type            readFields;\n        libs            (\"libfieldFunctionObjects.so\");\n"
         "        fields          (URef);\n    }\n"
         "    // The wave beside the disk, outside its slipstream: upstream, in the disk's plane, downstream.\n"
         "    waveGauges\n    {\n        type            waveGauges;\n        libs            (\"" + plan.plugin_path +
         "\");\n        alpha           alpha.water;\n        stillWaterLevel 0;\n        gaugeX          " +
         list_of(w.gauge_x_m) + ";\n        gaugeY          " + number_text(w.gauge_y_m) + ";\n    }\n}\n";
}

std::string wave_entries(const OpenFoamCasePlan& plan) {
  const BelowWavesPlan& w = plan.below_waves;
  return "        waveHeight      " + number_text(w.wave_height_m) + ";\n        waveLength      " +
         number_text(w.wavelength_m) + ";\n        depth           " + number_text(w.depth_m) +
         ";\n        current         " + number_text(w.current_mps) + ";\n        stillWaterLevel 0;\n"
         "        rampTime        " + number_text(w.ramp_time_s) + ";\n        order           " +
         std::to_string(w.wave_order) + ";\n";
}

// The disk and, over the last 1.5 λ to the outlet, a sponge relaxing U to
// the stream (URef) at up to ω_e (acousticDampingSource's (1 − cos)/2 blend
// from a centre far upstream: a ramp in x).
std::string fv_options(const OpenFoamCasePlan& plan) {
  const BelowWavesPlan& w = plan.below_waves;
  constexpr double kFarCentre = 1000.0;
  const double outlet = w.x_min_m + total_length(w.x_segments);
  return header("dictionary", "fvOptions") + disk_fv_option(plan) +
         "\nsponge\n{\n    type            acousticDampingSource;\n    active          yes;\n"
         "    acousticDampingSourceCoeffs\n    {\n        selectionMode   all;\n        UName           U;\n"
         "        URef            URef;\n        centre          " + vertex(-kFarCentre, 0, 0) +
         ";\n        radius1         " + number_text(kFarCentre + w.sponge_start_m) + ";\n        radius2         " +
         number_text(kFarCentre + outlet) + ";\n        frequency       " + number_text(w.sponge_rate_per_s) +
         ";\n        w               1;\n    }\n}\n";
}

std::vector<CaseFile> initial_fields(const OpenFoamCasePlan& plan) {
  const char* velocity = "[0 1 -1 0 0 0 0]";
  const std::string stream = "uniform " + vertex(plan.below_waves.current_mps, 0, 0);
  return {
      {"0/U", vof_field_file("volVectorField", "U", velocity, stream,
                             "    inlet\n    {\n        type            waveCurrentInletVelocity;\n" + wave_entries(plan) +
                                 "        value           " + stream + ";\n    }\n"
                                 "    outlet { type outletPhaseMeanVelocity; alpha alpha.water; Umean " +
                                 number_text(plan.below_waves.current_mps) + "; value " + stream + "; }\n"
                                 "    bottom { type slip; }\n"
                                 "    top    { type pressureInletOutletVelocity; value uniform (0 0 0); }\n",
                             "symmetry")},
      {"0/URef", vof_field_file("volVectorField", "URef", velocity, stream,
                                "    \"(inlet|outlet|bottom|top)\" { type calculated; value " + stream + "; }\n",
                                "symmetry")},
      {"0/alpha.water", vof_field_file("volScalarField", "alpha.water", "[0 0 0 0 0 0 0]", "uniform 0",
                                       "    inlet\n    {\n        type            waveCurrentInletAlpha;\n" +
                                           wave_entries(plan) + "        value           uniform 0;\n    }\n"
                                           "    outlet { type variableHeightFlowRate; lowerBound 0; upperBound 1; value uniform 0; }\n"
                                           "    bottom { type zeroGradient; }\n"
                                           "    top    { type inletOutlet; inletValue uniform 0; value uniform 0; }\n",
                                       "symmetry")},
      {"0/p_rgh", vof_field_file("volScalarField", "p_rgh", "[1 -1 -2 0 0 0 0]", "uniform 0",
                                 "    \"(inlet|bottom)\" { type fixedFluxPressure; value uniform 0; }\n"
                                 "    outlet { type zeroGradient; }\n"
                                 "    top    { type totalPressure; p0 uniform 0; value uniform 0; }\n",
                                 "symmetry")},
  };
}

std::string set_fields_dict(const OpenFoamCasePlan& plan) {
  const BelowWavesPlan& w = plan.below_waves;
  return header("dictionary", "setFieldsDict") + "defaultFieldValues ( volScalarFieldValue alpha.water 0 );\n"
         "regions\n(\n    boxToCell\n    {\n        box " + vertex(w.x_min_m - 1, w.y_min_m - 1, w.z_min_m - 1) + " " +
         vertex(-w.x_min_m + 100, -w.y_min_m + 1, 0) +
         ";\n        fieldValues ( volScalarFieldValue alpha.water 1 );\n    }\n);\n";
}

// Along the stream only: the disk's cells and the gauges' columns stay whole.
std::string decompose_par_dict(const OpenFoamCasePlan& plan) {
  return header("dictionary", "decomposeParDict") + "numberOfSubdomains " + std::to_string(plan.ranks) +
         ";\nmethod          simple;\ncoeffs\n{\n    n           (" + std::to_string(plan.ranks) +
         " 1 1);\n    delta       0.001;\n}\n";
}

}  // namespace

std::vector<CaseFile> below_waves_case_files(const OpenFoamCasePlan& plan) {
  std::vector<CaseFile> files = {
      {"system/blockMeshDict", block_mesh_dict(plan)},
      {"system/controlDict", control_dict(plan)},
      {"system/fvSchemes", vof_fv_schemes()},
      {"system/fvSolution", vof_fv_solution()},
      {"system/setFieldsDict", set_fields_dict(plan)},
      {"system/decomposeParDict", decompose_par_dict(plan)},
      {"constant/fvOptions", fv_options(plan)},
      {"constant/openWaterTable", open_water_table(plan)},
      {"constant/g", header("uniformDimensionedVectorField", "g") + "dimensions      [0 1 -2 0 0 0 0];\nvalue           (0 0 " +
                         number_text(-plan.gravity_mps2) + ");\n"},
      {"constant/transportProperties", vof_transport_properties(plan)},
      {"constant/turbulenceProperties", header("dictionary", "turbulenceProperties") + "simulationType  laminar;\n"},
      {"Allrun", allrun_script(plan, {"blockMesh", "setFields"})},
      {"case.foam", ""},  // ParaView opens the case through this file
  };
  for (auto& f : initial_fields(plan)) files.push_back(std::move(f));
  return files;
}

}  // namespace seaprop
