// The WAVE_TANK case files (engine/openfoam/wave_tank_dictionaries.h): each
// dictionary carries the plan's numbers; checked as text, without OpenFOAM
// (tests/openfoam/wave_tank_backend_test.sh runs the written case).
#include "engine/openfoam/wave_tank_dictionaries.h"

#include <gtest/gtest.h>

#include <map>

#include "engine/openfoam/number_text.h"
#include "tests/support/test_cases.h"

namespace seaprop {
namespace {

OpenFoamCasePlan plan_of(int ranks = 1) {
  auto model = build_case_model(testing::load_example("wave_tank.yaml"));
  EXPECT_TRUE(model.is_ok()) << model.status().message();
  auto plan = plan_openfoam_case(**model, {MeshPreset::kCoarse, ranks, "/opt/lib/plugin.so"});
  EXPECT_TRUE(plan.is_ok()) << plan.status().message();
  return *plan;
}

std::map<std::string, std::string> files_of(const OpenFoamCasePlan& plan) {
  std::map<std::string, std::string> files;
  for (auto& f : openfoam_case_files(plan)) files[f.path] = f.text;
  return files;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(WaveTankDictionaries, WritesEveryFileOfTheTank) {
  const auto files = files_of(plan_of());
  for (const char* path : {"system/blockMeshDict", "system/controlDict", "system/fvSchemes", "system/fvSolution",
                           "system/setFieldsDict", "system/decomposeParDict", "constant/waveProperties",
                           "constant/fvOptions", "constant/g", "constant/transportProperties",
                           "constant/turbulenceProperties", "0/U", "0/URef", "0/alpha.water", "0/p_rgh", "Allrun",
                           "case.foam"})
    EXPECT_EQ(files.count(path), 1u) << path;
  EXPECT_EQ(files.count("constant/openWaterTable"), 0u);  // no propeller in the tank
}

TEST(WaveTankDictionaries, TheWaveAndItsGauges) {
  const OpenFoamCasePlan plan = plan_of();
  const auto files = files_of(plan);
  const std::string& waves = files.at("constant/waveProperties");
  for (const std::string& part : {std::string("waveModel       StokesII;"), std::string("waveHeight      0.119;"),
                                 "wavePeriod      " + number_text(plan.wave_tank.wave_period_s) + ";",
                                 "rampTime        " + number_text(plan.wave_tank.ramp_time_s) + ";",
                                 std::string("activeAbsorption yes;")})
    EXPECT_TRUE(has(waves, part)) << part << "\n" << waves;
  const std::string& control = files.at("system/controlDict");
  for (const std::string& part : {std::string("application     interFoam;"), std::string("adjustTimeStep  yes;"),
                                 std::string("maxCo           0.5;"), std::string("maxAlphaCo      0.5;"),
                                 std::string("maxDeltaT       0.005;"), std::string("type            waveGauges;"),
                                 "stillWaterLevel " + number_text(plan.wave_tank.depth_m) + ";",
                                 std::string("libs            (\"/opt/lib/plugin.so\");"),
                                 std::string("endTime         23;")})
    EXPECT_TRUE(has(control, part)) << part;
  for (double x : plan.wave_tank.gauge_x_m) EXPECT_TRUE(has(control, " " + number_text(x) + " ")) << x;
  EXPECT_TRUE(has(files.at("constant/fvOptions"), "type            acousticDampingSource;"));
  EXPECT_TRUE(has(files.at("constant/fvOptions"), "radius1         " + number_text(1000 + 2.5 * 2.515) + ";"));
  EXPECT_TRUE(has(files.at("system/fvSchemes"), "CrankNicolson 0.9"));
  EXPECT_TRUE(has(files.at("system/fvSolution"), "nAlphaSubCycles 1;"));
  EXPECT_TRUE(has(files.at("constant/g"), "(0 0 -9.81)"));
  EXPECT_TRUE(has(files.at("system/setFieldsDict"), number_text(plan.wave_tank.depth_m) + ")"));
}

TEST(WaveTankDictionaries, MeshBlocksAndDecomposition) {
  const OpenFoamCasePlan plan = plan_of(2);
  const auto files = files_of(plan);
  const std::string& mesh = files.at("system/blockMeshDict");
  for (const auto& s : plan.wave_tank.z_segments)
    EXPECT_TRUE(has(mesh, "(336 1 " + std::to_string(s.cells) + ") simpleGrading (1 1 " + number_text(s.expansion) + ")"))
        << mesh;
  EXPECT_TRUE(has(mesh, std::to_string(plan.cell_count()) + " cells"));
  EXPECT_TRUE(has(mesh, "outlet { type wall;"));
  EXPECT_TRUE(has(files.at("system/decomposeParDict"), "n           (2 1 1);"));
  const std::string& allrun = files.at("Allrun");
  const auto set_fields = allrun.find("setFields"), decompose = allrun.find("decomposePar"),
             solver = allrun.find("interFoam -parallel");
  ASSERT_NE(set_fields, std::string::npos);
  ASSERT_NE(decompose, std::string::npos);
  ASSERT_NE(solver, std::string::npos);
  EXPECT_LT(allrun.find("blockMesh"), set_fields);
  EXPECT_LT(set_fields, decompose);  // the water is set before the fields are split
  EXPECT_LT(decompose, solver);
}

}  // namespace
}  // namespace seaprop
