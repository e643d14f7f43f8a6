// The openfoam backend's PROPELLER_BELOW_WAVES plan and case files
// (engine/openfoam/below_waves_plan.h, below_waves_dictionaries.h): the
// stream and the encounter frequency, the disk below the still water, the
// mesh rules, and what the domain refuses. No OpenFOAM needed.
#include "engine/openfoam/below_waves_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "engine/common/constants.h"
#include "engine/openfoam/below_waves_dictionaries.h"
#include "engine/openfoam/number_text.h"
#include "tests/support/test_cases.h"

namespace seaprop {
namespace {

Result<OpenFoamCasePlan> try_plan(const std::vector<std::string>& overrides, MeshPreset mesh = MeshPreset::kCoarse) {
  auto model = build_case_model(testing::load_example("propeller_below_waves.yaml", overrides));
  EXPECT_TRUE(model.is_ok()) << model.status().message();
  if (!model.is_ok()) return model.status();
  return plan_openfoam_case(**model, {mesh, 2, "/plugin.so"});
}

OpenFoamCasePlan plan_of(const std::vector<std::string>& overrides = {}, MeshPreset mesh = MeshPreset::kCoarse) {
  auto plan = try_plan(overrides, mesh);
  EXPECT_TRUE(plan.is_ok()) << plan.status().message();
  return plan.is_ok() ? *plan : OpenFoamCasePlan{};
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(BelowWavesPlan, StreamWaveAndDisk) {
  const OpenFoamCasePlan plan = plan_of();
  ASSERT_EQ(plan.domain, OpenFoamDomainKind::kPropellerBelowWaves);
  const BelowWavesPlan& w = plan.below_waves;
  EXPECT_DOUBLE_EQ(w.current_mps, 0.757);
  EXPECT_DOUBLE_EQ(plan.rps, 11.5);
  EXPECT_DOUBLE_EQ(w.wavelength_m, 2.515);
  EXPECT_DOUBLE_EQ(w.disk_depth_m, 0.144);
  EXPECT_DOUBLE_EQ(plan.disk_origin_m[2], -0.144);
  // ω_e = ω0 + k U, ω0 from the finite-depth dispersion relation.
  const double k = kTwoPi / 2.515, omega0 = std::sqrt(9.81 * k * std::tanh(k * w.depth_m));
  EXPECT_NEAR(kTwoPi / w.intrinsic_period_s, omega0, 1e-12);
  EXPECT_NEAR(kTwoPi / w.encounter_period_s, omega0 + k * 0.757, 1e-12);
  EXPECT_NEAR(w.encounter_period_s, 0.918, 1e-3);  // independent: 2π/(4.952 + 2.498·0.757)
  EXPECT_NEAR(w.ramp_time_s, 2 * w.encounter_period_s, 1e-12);
  // The window starts after the wave reaches the disk at full height, and the example holds 2+ periods of it.
  EXPECT_GT(plan.analysis_start_s, w.ramp_time_s + 0.5 * 2.515 / (0.99 + 0.757));
  EXPECT_GE((plan.end_time_s - plan.analysis_start_s) / w.encounter_period_s, 2.0);
}

TEST(BelowWavesPlan, MeshRules) {
  const OpenFoamCasePlan plan = plan_of();
  const BelowWavesPlan& w = plan.below_waves;
  double length = 0, width = 0, height = 0;
  for (const auto& s : w.x_segments) length += s.length_m;
  for (const auto& s : w.y_segments) width += s.length_m;
  for (const auto& s : w.z_segments) height += s.length_m;
  EXPECT_NEAR(w.x_min_m, -0.5 * 2.515, 1e-12);
  EXPECT_NEAR(length, 2 * 2.515, 1e-9);
  EXPECT_NEAR(width, 4 * 0.14, 1e-9);
  EXPECT_NEAR(w.z_min_m + height, 3.4 * 0.119, 1e-9);
  // Far cells λ/42 along the stream; the disk block's cell at most min(D/8, thickness/2).
  EXPECT_LE(w.x_segments.front().length_m / w.x_segments.front().cells, 2.515 / 42 + 1e-12);
  const double block_cell = w.x_segments[2].length_m / w.x_segments[2].cells;
  EXPECT_LE(block_cell, 0.15 * 0.14 / 2 + 1e-12);
  EXPECT_GT(block_cell, 0.9 * 0.15 * 0.14 / 2);
  // The band about the still water: uniform, no coarser than H/8, from below the disk's core.
  const GradedSegment& band = w.z_segments[1];
  EXPECT_DOUBLE_EQ(band.expansion, 1.0);
  EXPECT_LE(band.length_m / band.cells, 0.119 / 8 + 1e-12);
  EXPECT_LE(w.z_min_m + w.z_segments[0].length_m, -0.144 - 0.6 * 0.14 + 1e-12);
  const OpenFoamCasePlan medium = plan_of({}, MeshPreset::kMedium);
  EXPECT_EQ(medium.below_waves.z_segments[1].cells, std::lround(1.5 * band.cells));
}

TEST(BelowWavesPlan, CaseFilesCarryTheWaveTheStreamAndTheDisk) {
  const OpenFoamCasePlan plan = plan_of();
  std::map<std::string, std::string> files;
  for (auto& f : below_waves_case_files(plan)) files[f.path] = f.text;
  const std::string& u = files.at("0/U");
  for (const std::string& part : {std::string("type            waveCurrentInletVelocity;"),
                                  std::string("current         0.757;"), std::string("waveLength      2.515;"),
                                  std::string("type outletPhaseMeanVelocity"), std::string("uniform (0.757 0 0)")})
    EXPECT_TRUE(has(u, part)) << part << "\n" << u;
  EXPECT_TRUE(has(files.at("0/alpha.water"), "type            waveCurrentInletAlpha;"));
  EXPECT_TRUE(has(files.at("0/alpha.water"), "variableHeightFlowRate"));
  EXPECT_TRUE(has(files.at("constant/fvOptions"), "origin          (0 0 -0.144);"));
  EXPECT_TRUE(has(files.at("constant/fvOptions"), "type            acousticDampingSource;"));
  EXPECT_TRUE(has(files.at("0/URef"), "uniform (0.757 0 0)"));
  EXPECT_TRUE(has(files.at("system/controlDict"), "application     interFoam;"));
  EXPECT_TRUE(has(files.at("system/controlDict"), "gaugeY          " + number_text(1.6 * 0.14) + ";"));
  EXPECT_TRUE(has(files.at("system/blockMeshDict"), std::to_string(plan.cell_count()) + " cells"));
  EXPECT_EQ(files.count("constant/openWaterTable"), 1u);
}

TEST(BelowWavesPlan, RefusesWhatTheDomainCannotHonour) {
  auto plan = try_plan({"hull.interaction.wake_fraction=0.2", "operation.surge=SURGE_FREE", "numerics.time_step_s=0.001"});
  ASSERT_FALSE(plan.is_ok());
  for (const char* field : {"hull.interaction.wake_fraction: not supported", "operation.surge: not supported",
                            "numerics.time_step_s: not supported"})
    EXPECT_TRUE(has(plan.status().message(), field)) << plan.status().message();
  auto shallow_disk = try_plan({"propeller.centre_z_m=-0.1"});  // tip at −0.03 m, above the trough at −0.0595 m
  ASSERT_FALSE(shallow_disk.is_ok());
  EXPECT_TRUE(has(shallow_disk.status().message(), "propeller.centre_z_m: not supported by the openfoam backend (the "
                                                   "disk's tip at z = -0.03 m rises above the wave's trough"))
      << shallow_disk.status().message();
  auto short_run = try_plan({"numerics.duration_s=3"});
  ASSERT_FALSE(short_run.is_ok());
  EXPECT_TRUE(has(short_run.status().message(), "numerics.duration_s: 3 s ends before 2 encounter periods"))
      << short_run.status().message();
}

}  // namespace
}  // namespace seaprop
