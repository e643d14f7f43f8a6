// `seaprop hydrostatics` as a user calls it (the binary of this build,
// as run_command_test.cc): --json fields against the engine's
// case_hydrostatics(), the table, and exit codes and messages for bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/seakeeping/frequency_domain_analysis.h"
#include "tests/support/cli_process.h"
#include "tests/support/test_cases.h"

namespace seaprop {
namespace {

namespace fs = std::filesystem;

using Outcome = testing::CliOutcome;
// stderr goes to the output only when asked, so that --json parses.
Outcome seaprop(const std::string& arguments, bool with_stderr = false) {
  return testing::run_seaprop(arguments, with_stderr);
}

const std::string kExamples = std::string(SEAPROP_SOURCE_DIR) + "/examples/";

TEST(CliHydrostatics, JsonHoldsTheEngineFiguresAndTheEquilibrium) {
  const std::string set = "--set hull.mass_kg=706.23";
  const Outcome out = seaprop("hydrostatics " + kExamples + "dtc_waves_case1.yaml " + set + " --equilibrium --json");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const nlohmann::json doc = nlohmann::json::parse(out.output);

  ShipResponseContext context;
  context.case_directory = kExamples;  // the STL path is relative to the case file
  Result<CaseHydrostatics> engine =
      case_hydrostatics(testing::load_example("dtc_waves_case1.yaml", {"hull.mass_kg=706.23"}), context, true);
  ASSERT_TRUE(engine.is_ok()) << engine.status().message();

  EXPECT_EQ(doc["case"], "dtc-waves-case1");
  EXPECT_DOUBLE_EQ(double(doc["mass_kg"]), 706.23);
  EXPECT_DOUBLE_EQ(double(doc["lpp_m"]), 5.577);
  const auto& at_case = doc["at_case_draughts"];
  EXPECT_DOUBLE_EQ(double(at_case["draught_aft_m"]), 0.228);
  EXPECT_DOUBLE_EQ(double(at_case["displacement_kg"]), engine->hydrostatics.displacement_kg);
  EXPECT_DOUBLE_EQ(double(at_case["lcb_m"]), engine->hydrostatics.centre_of_buoyancy_m.x());
  EXPECT_DOUBLE_EQ(double(at_case["c55_nm"]), engine->hydrostatics.c55_nm);
  EXPECT_DOUBLE_EQ(double(at_case["check"]["imbalance_kg"]), engine->check.imbalance_kg);
  EXPECT_LT(double(at_case["check"]["imbalance_fraction"]), -0.04);  // 5 % heavier than it displaces
  for (const char* key : {"volume_m3", "vcb_m", "waterplane_area_m2", "lcf_m", "bm_longitudinal_m",
                          "gm_longitudinal_m", "wetted_surface_m2", "c33_npm", "c35_n"})
    EXPECT_TRUE(at_case.contains(key)) << key;

  const auto& eq = doc["equilibrium"];
  ASSERT_TRUE(eq.is_object()) << out.output;
  EXPECT_DOUBLE_EQ(double(eq["draught_aft_m"]), engine->equilibrium->draughts.aft_m);
  EXPECT_DOUBLE_EQ(double(eq["draught_fore_m"]), engine->equilibrium->draughts.fore_m);
  EXPECT_GT(double(eq["sinkage_m"]), 0.0);
  EXPECT_NEAR(double(eq["displacement_kg"]) / 706.23, 1.0, 1e-6);
  EXPECT_TRUE(eq.contains("trim_change_rad"));
  EXPECT_FALSE(doc["notes"].empty());
}

TEST(CliHydrostatics, TableHasUnitsAndNoEquilibriumUnlessAsked) {
  const Outcome out = seaprop("hydrostatics " + kExamples + "dtc_waves_case1.yaml");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  EXPECT_NE(out.output.find("displacement ρ∇"), std::string::npos) << out.output;
  EXPECT_NE(out.output.find("kg"), std::string::npos);
  EXPECT_NE(out.output.find("lever LCB − LCG"), std::string::npos);
  EXPECT_EQ(out.output.find("equilibrium"), std::string::npos) << out.output;
  const Outcome json = seaprop("hydrostatics " + kExamples + "dtc_waves_case1.yaml --json");
  ASSERT_EQ(json.exit_code, 0);
  EXPECT_FALSE(nlohmann::json::parse(json.output).contains("equilibrium"));
}

TEST(CliHydrostatics, BadInputExitsWithAMessageNamingTheField) {
  const Outcome bad_value = seaprop("hydrostatics " + kExamples + "dtc_waves_case1.yaml --set hull.mass_kg=-1", true);
  EXPECT_EQ(bad_value.exit_code, 3) << bad_value.output;
  EXPECT_NE(bad_value.output.find("hull.mass_kg"), std::string::npos) << bad_value.output;

  // A relative STL path is resolved against the case file's directory: a
  // copy of the case elsewhere no longer finds its hull.
  const fs::path dir = fs::temp_directory_path() / ("seaprop_hydrostatics_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::copy_file(kExamples + "dtc_waves_case1.yaml", dir / "case.yaml");
  const Outcome missing = seaprop("hydrostatics " + (dir / "case.yaml").string(), true);
  fs::remove_all(dir);
  EXPECT_NE(missing.exit_code, 0) << missing.output;
  EXPECT_NE(missing.output.find("motions.geometry.stl.path"), std::string::npos) << missing.output;

  // The parametric hull has no hull above its deck at the mean draught.
  const Outcome sinking = seaprop("hydrostatics " + kExamples +
                                      "teu14000_sea_trial.yaml --set hull.displacement_volume_m3=101795 --equilibrium",
                                  true);
  EXPECT_EQ(sinking.exit_code, 1) << sinking.output;
  EXPECT_NE(sinking.output.find("it cannot sink"), std::string::npos) << sinking.output;

  const Outcome no_case = seaprop("hydrostatics", true);
  EXPECT_EQ(no_case.exit_code, 2) << no_case.output;
}

}  // namespace
}  // namespace seaprop
