// validate_case() and the loader together on malformed cases: every case gets
// an error naming the field and the rule, and none crashes. The table of
// messages is printed so that a reviewer can read what users will see.
#include "engine/case/case_validation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <sstream>

#include "engine/case/case_loader.h"
#include "engine/case/case_overrides.h"

namespace seaprop {
namespace {

std::string minimal_text() {
  std::ifstream in(std::string(SEAPROP_SOURCE_DIR) + "/tests/data/cases/minimal_valid.yaml");
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

// Loads and, when the text has the right shape, validates: the errors a user
// of the CLI would see.
std::vector<FieldError> errors_of(std::string_view text) {
  v1::CaseSpec spec;
  std::vector<FieldError> errors;
  if (!load_case_text(text, &spec, &errors).is_ok()) return errors;
  return validate_case(spec);
}

struct Malformed {
  std::string what;
  std::string text;  // full case text
  std::string path;  // expected error path
  std::string rule;  // expected substring of the rule
};

// The minimal case with `from` replaced by `to`; `from` must occur.
std::string patched(std::string_view from, std::string_view to) {
  std::string text = minimal_text();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "patch target not in fixture: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

const std::string kCalm = "environment:\n  calm: {}\n";

// The minimal case with strip-theory motions on a 3-station × 2-waterline
// box given as offsets at the hull's scale (case.proto "OffsetsHull"); each
// replacement is a whole line, put in place of the line with its key.
std::string offsets_case(std::initializer_list<std::string> replacements) {
  std::string lines[] = {"station_x_m: [0, 2.8, 5.577]", "waterline_z_m: [0, 0.4]",
                         "half_breadth_m: [0.4, 0.4, 0.4, 0.4, 0.4, 0.4]", "scale_ratio: 63.65"};
  for (const std::string& to : replacements) {
    for (std::string& line : lines) {
      if (line.starts_with(to.substr(0, to.find(':') + 1))) line = to;
    }
  }
  std::string text = minimal_text() + "motions:\n  mode: MOTIONS_STRIP_THEORY\n  geometry:\n    offsets:\n";
  for (const std::string& line : lines) text += "      " + line + "\n";
  return text;
}

std::string many_stations(int n) {
  std::string list = "station_x_m: [";
  for (int i = 0; i < n; ++i) list += (i ? ", " : "") + std::to_string(i);
  return list + "]";
}

std::vector<Malformed> malformed_cases() {
  std::string nested = "garbage: ";
  for (int i = 0; i < 100; ++i) nested += "[";
  for (int i = 0; i < 100; ++i) nested += "]";
  std::string very_deep(4096, '[');
  std::string long_list = "speed_mps: [";
  for (int i = 0; i < 100'001; ++i) long_list += "1,";
  long_list += "2]";
  return {
      {"negative diameter", patched("diameter_m: 0.140", "diameter_m: -0.14"), "propeller.diameter_m", "must be > 0"},
      {"NaN length", patched("lpp_m: 5.577", "lpp_m: .nan"), "hull.lpp_m", "finite"},
      {"infinite rate", patched("fixed_rps: 11.5", "fixed_rps: .inf"), "operation.propeller_speed.fixed_rps", "finite"},
      {"unsorted resistance speeds", patched("[1.335, 1.401, 1.469", "[1.335, 1.469, 1.401"),
       "hull.resistance.table.speed_mps[2]", "strictly increasing"},
      {"mismatched table lengths", patched("resistance_n: [20.34, ", "resistance_n: ["),
       "hull.resistance.table.resistance_n", "as many values as speed_mps"},
      {"too-short open-water table",
       patched("advance_ratio: [0.0, 0.2, 0.4, 0.6, 0.8, 1.0]", "advance_ratio: [0.0, 0.5, 1.0]"),
       "propeller.open_water.table.advance_ratio", "at least 4 points"},
      {"advance ratio above 2", patched("0.8, 1.0]", "0.8, 2.5]"), "propeller.open_water.table.advance_ratio[5]",
       "<= 2"},
      {"hull wake without a hull surface",
       patched("  rotation: RIGHT_HANDED\n", "  rotation: RIGHT_HANDED\n  wake:\n    hull_boundary_layer: {}\n"),
       "propeller.wake.hull_boundary_layer", "needs motions.geometry.stl or motions.geometry.offsets"},
      {"hull wake profile exponent 2",
       patched("  rotation: RIGHT_HANDED\n",
               "  rotation: RIGHT_HANDED\n  wake:\n    hull_boundary_layer:\n      profile_exponent: 2\n"),
       "propeller.wake.hull_boundary_layer.profile_exponent", "must be within 4"},
      {"unknown top-level key", minimal_text() + "colour: red\n", "colour", "unknown field"},
      {"misspelt nested key", patched("diameter_m:", "diamter_m:"), "propeller.diamter_m", "did you mean diameter_m?"},
      {"string for a number", patched("beam_m: 0.801", "beam_m: wide"), "hull.beam_m", "must be a number"},
      {"list for a message", patched(kCalm, "environment: [calm]\n"), "environment", "must be a mapping"},
      {"map for a list", patched("speed_mps: [1.335", "speed_mps: {a: 1}\n      x: [1.335"),
       "hull.resistance.table.speed_mps", "must be a sequence"},
      {"fractional blade count", patched("blade_count: 5", "blade_count: 2.5"), "propeller.blade_count",
       "must be an integer"},
      {"40 blades", patched("blade_count: 5", "blade_count: 40"), "propeller.blade_count", "must be within 2..8"},
      {"two members of a oneof", patched(kCalm, kCalm + "  regular: {height_m: 0.06, period_s: 0.82}\n"),
       "environment", "only one of calm, regular, irregular may be set"},
      {"missing speed", patched("  froude_number: 0.139\n", ""), "operation.speed",
       "one of speed_mps, speed_kn, froude_number is required"},
      {"missing environment", patched(kCalm, ""), "environment", "is required"},
      {"10^7 wave components",
       patched(kCalm, "environment:\n  irregular:\n    spectrum: {jonswap: {significant_height_m: 0.05, "
                      "peak_period_s: 1.2}}\n    component_count: 10000000\n"),
       "environment.irregular.component_count", "1..5000"},
      {"duration 1e9 s", patched("duration_s: 10.0", "duration_s: 1e9"), "numerics.duration_s", "<= 100000"},
      {"steepness 1/5", patched(kCalm, "environment:\n  regular: {height_m: 0.2, wavelength_m: 1.0}\n"),
       "environment.regular.height_m", "must be < 1/7"},
      {"beam seas", patched(kCalm, kCalm + "  heading_deg: 90\n"), "environment.heading_deg",
       "only head seas (180) are supported"},
      {"10 strip-theory stations", minimal_text() + "motions: {mode: MOTIONS_STRIP_THEORY, station_count: 10}\n",
       "motions.station_count", "must be within 20..200"},
      {"STL hull without a file", minimal_text() + "motions: {geometry: {stl: {scale_ratio: 59.407}}}\n",
       "motions.geometry.stl.file", "one of path, artifact_sha256 is required"},
      {"STL scale below 1", minimal_text() + "motions: {geometry: {stl: {path: dtc.stl, scale_ratio: 0.5}}}\n",
       "motions.geometry.stl.scale_ratio", "must be >= 1"},
      {"artifact digest not hex", minimal_text() + "motions: {geometry: {stl: {artifact_sha256: ABC, scale_ratio: 1}}}\n",
       "motions.geometry.stl.artifact_sha256", "64 lower-case hex digits"},
      {"empty geometry", minimal_text() + "motions: {geometry: {}}\n", "motions.geometry.source",
       "one of stl, parametric, offsets is required"},
      {"offsets: too few half-breadths", offsets_case({"half_breadth_m: [0.4, 0.4, 0.4]"}),
       "motions.geometry.offsets.half_breadth_m", "must have station_x_m × waterline_z_m = 3 × 2 = 6 values"},
      {"offsets: negative half-breadth", offsets_case({"half_breadth_m: [0.4, 0.4, 0.4, -0.4, 0.4, 0.4]"}),
       "motions.geometry.offsets.half_breadth_m[3]", "must be >= 0 (station 1, waterline 1), got -0.4"},
      {"offsets: all half-breadths zero", offsets_case({"half_breadth_m: [0, 0, 0, 0, 0, 0]"}),
       "motions.geometry.offsets.half_breadth_m", "must have at least one value > 0, got all zero"},
      {"offsets: stations out of order", offsets_case({"station_x_m: [0, 5.577, 2.8]"}),
       "motions.geometry.offsets.station_x_m[2]", "must be strictly increasing"},
      {"offsets: two stations", offsets_case({"station_x_m: [0, 5.577]"}), "motions.geometry.offsets.station_x_m",
       "must have at least 3 points"},
      {"offsets: 401 stations", offsets_case({many_stations(401)}), "motions.geometry.offsets.station_x_m",
       "must have at most 400 values"},
      {"offsets: waterline below the keel", offsets_case({"waterline_z_m: [-0.1, 0.4]"}),
       "motions.geometry.offsets.waterline_z_m[0]", "must be >= 0"},
      {"offsets: deck below the draught", offsets_case({"waterline_z_m: [0, 0.2]"}),
       "motions.geometry.offsets.waterline_z_m[1]", "top waterline must be above the largest draught"},
      {"offsets: no scale", offsets_case({"scale_ratio: 0"}),
       "motions.geometry.offsets.scale_ratio", "must be >= 1"},
      {"Gerritsma-Beukelman with motions held",
       minimal_text() + "motions: {mode: MOTIONS_HELD, added_resistance: GERRITSMA_BEUKELMAN_FALTINSEN}\n",
       "motions.added_resistance", "needs motions.mode MOTIONS_STRIP_THEORY"},
      {"slowly varying drift in calm water", minimal_text() + "motions: {slowly_varying_drift: true}\n",
       "motions.slowly_varying_drift", "irregular seas only"},
      {"wrong enum name", patched("kind: ACTUATOR_DISK", "kind: PROPELLER_MAGIC"), "model.kind",
       "must be one of MODEL_KIND_ACTUATOR_DISK, MODEL_KIND_BLADE_RESOLVED"},
      {"huge text", minimal_text() + "# " + std::string(1 << 20, 'x') + "\n", "", "at most 1048576 bytes"},
      {"deeply nested garbage", minimal_text() + nested + "\n", "", "nesting must be at most 32 levels"},
      {"recursion bomb", very_deep, "", "nesting is deeper than the YAML parser allows"},
      {"empty file", "", "", "empty"},
      {"binary garbage", std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10) + "\xff\xfe", "", "must be text"},
      {"YAML syntax error", "name: x\nhull:\n  lpp_m: [1, 2\n  beam_m: 3\n", "", "line 4"},
      {"sequence over the limit", patched("speed_mps: [1.335, 1.401, 1.469, 1.535, 1.602, 1.668]", long_list),
       "hull.resistance.table.speed_mps", "at most 100000 elements"},
      {"duplicate key", patched("beam_m: 0.801", "beam_m: 0.801\n  beam_m: 0.9"), "hull.beam_m", "given twice"},
      {"negative seed",
       patched(kCalm, "environment:\n  irregular: {spectrum: {jonswap: {significant_height_m: 0.05, "
                      "peak_period_s: 1.2}}, component_count: 100, seed: -1}\n"),
       "environment.irregular.seed", "must be an integer within 0..18446744073709551615"},
      {"time step longer than the run", patched("time_step_s: 0.005", "time_step_s: 20"), "numerics.time_step_s",
       "must be < duration_s"},
      {"5e8 time steps", patched("time_step_s: 0.005", "time_step_s: 2e-8"), "numerics.time_step_s",
       "at most 50000000 steps"},
      {"propeller above the waterline", patched("centre_z_m: -0.134", "centre_z_m: 0.05"), "propeller.centre_z_m",
       "must be < 0"},
      {"propeller forward of 0.2 L", patched("centre_x_m: 0.08", "centre_x_m: 3.0"), "propeller.centre_x_m",
       "(-0.1 lpp_m, 0.2 lpp_m)"},
      {"draught over twice the beam", patched("draught_aft_m: 0.228", "draught_aft_m: 1.7"), "hull.draught_aft_m",
       "must be < 2 × beam_m"},
      {"block coefficient 1.2", patched("block_coefficient: 0.661", "block_coefficient: 1.2"),
       "hull.block_coefficient", "0.3..0.95"},
      {"two documents", minimal_text() + "---\nname: second\n", "", "one YAML document"},
  };
}

TEST(CaseValidation, MinimalFixtureIsValid) {
  const auto errors = errors_of(minimal_text());
  EXPECT_TRUE(errors.empty()) << join_errors(errors);
}

TEST(CaseValidation, EveryMalformedCaseGetsAnErrorNamingItsFieldAndRule) {
  auto cases = malformed_cases();
  // B-series without pitch ratio: two patches (source and pitch ratio).
  std::string bseries = patched("  pitch_ratio: 0.959\n", "");
  const size_t table = bseries.find("    table:\n      advance_ratio");
  ASSERT_NE(table, std::string::npos);
  bseries = bseries.substr(0, table) + "    bseries: {}\n" + bseries.substr(bseries.find("model:"));
  cases.push_back({"B-series without pitch ratio", bseries, "propeller.pitch_ratio",
                   "is required for the B-series open-water source"});
  ASSERT_GE(cases.size(), 20u);

  std::cout << "\n  malformed case                   | first matching error\n";
  for (const Malformed& m : cases) {
    const std::vector<FieldError> errors = errors_of(m.text);
    const auto hit = std::find_if(errors.begin(), errors.end(), [&](const FieldError& e) {
      return e.path == m.path && e.to_string().find(m.rule) != std::string::npos;
    });
    EXPECT_NE(hit, errors.end()) << m.what << ": expected '" << m.path << "' with '" << m.rule << "', got:\n"
                                 << join_errors(errors);
    std::string shown = hit != errors.end() ? hit->to_string() : "(missing)";
    if (shown.size() > 110) shown = shown.substr(0, 107) + "...";
    std::printf("  %-32s | %s\n", m.what.c_str(), shown.c_str());
  }
}

TEST(CaseValidation, FieldErrorReadsAsArchitectureMdSays) {
  const auto errors = errors_of(patched("diameter_m: 0.140", "diameter_m: -0.14"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].to_string(), "propeller.diameter_m: must be > 0, got -0.14");  // docs/architecture.md
}

TEST(CaseValidation, ValidatorCollectsIndependentErrorsTogether) {
  v1::CaseSpec spec;
  ASSERT_TRUE(load_case_text(minimal_text(), &spec, nullptr).is_ok());
  spec.mutable_propeller()->set_diameter_m(0.0);
  spec.mutable_hull()->mutable_resistance()->mutable_table()->set_resistance_n(2, -1.0);
  spec.mutable_numerics()->set_calm_run_in_s(12.0);
  spec.mutable_hull()->mutable_resistance()->mutable_table()->set_speed_mps(0, std::nan(""));
  const auto errors = validate_case(spec);
  ASSERT_EQ(errors.size(), 4u) << join_errors(errors);
  EXPECT_EQ(errors[0].to_string(), "hull.resistance.table.speed_mps[0]: must be a finite number, got nan");
  EXPECT_EQ(errors[1].to_string(), "hull.resistance.table.resistance_n[2]: must be > 0, got -1");
  EXPECT_EQ(errors[2].to_string(), "propeller.diameter_m: must be > 0, got 0");
  EXPECT_EQ(errors[3].to_string(), "numerics.calm_run_in_s: must be < duration_s (10), got 12");
}

// Deep-water dispersion λ = g T² / (2π) (Airy): T = 1 s gives λ = 1.56077 m,
// so the breaking limit H/λ < 1/7 (Michell 1893) admits H up to 0.22297 m.
TEST(CaseValidation, SteepnessLimitFromThePeriodUsesDeepWaterDispersion) {
  v1::CaseSpec spec;
  ASSERT_TRUE(load_case_text(minimal_text(), &spec, nullptr).is_ok());
  v1::RegularWave* wave = spec.mutable_environment()->mutable_regular();
  wave->set_period_s(1.0);
  wave->set_height_m(0.222);
  EXPECT_TRUE(validate_case(spec).empty()) << join_errors(validate_case(spec));
  wave->set_height_m(0.224);
  const auto errors = validate_case(spec);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].rule.find("λ = 1.56077"), std::string::npos) << errors[0].to_string();
}

// docs/validation/cases.md B2-B4 (Table 10): the thesis's three regular waves are valid.
TEST(CaseValidation, ThesisRegularWavesAreValid) {
  for (const auto& [height_m, lambda_over_lpp] : {std::pair{0.060, 0.187}, {0.087, 0.303}, {0.119, 0.451}}) {
    v1::CaseSpec spec;
    ASSERT_TRUE(load_case_text(minimal_text(), &spec, nullptr).is_ok());
    v1::RegularWave* wave = spec.mutable_environment()->mutable_regular();
    wave->set_height_m(height_m);
    wave->set_wavelength_over_lpp(lambda_over_lpp);
    EXPECT_TRUE(validate_case(spec).empty()) << join_errors(validate_case(spec));
  }
}

// The motions block of examples/dtc_waves_case*.yaml and the parametric
// default are valid (case.proto "Motions").
TEST(CaseValidation, StripTheoryMotionsWithAnStlOrParametricHullAreValid) {
  for (const std::string motions :
       {"motions:\n  mode: MOTIONS_STRIP_THEORY\n  geometry: {stl: {path: DTC-scaled.stl.gz, scale_ratio: 59.407}}\n"
        "  station_count: 40\n  added_resistance: GERRITSMA_BEUKELMAN_FALTINSEN\n",
        "motions: {mode: MOTIONS_STRIP_THEORY, geometry: {parametric: {}}, section_method: LEWIS_URSELL_TASAI}\n",
        "motions: {added_resistance: LIU_PAPANIKOLAOU}\n"}) {
    const auto errors = errors_of(minimal_text() + motions);
    EXPECT_TRUE(errors.empty()) << motions << join_errors(errors);
  }
}

// An offsets box at the hull's scale is valid; the same table declared at
// full scale (1:1) is 63.65 times too small to reach the draught and says
// so; with full-scale waterlines (0.4 m × 63.65) it is valid again.
TEST(CaseValidation, OffsetsHullAtTheHullsScaleOrAtFullScale) {
  const auto model_scale = errors_of(offsets_case({}));
  EXPECT_TRUE(model_scale.empty()) << join_errors(model_scale);
  const auto too_small = errors_of(offsets_case({"scale_ratio: 1"}));
  ASSERT_EQ(too_small.size(), 1u) << join_errors(too_small);
  EXPECT_EQ(too_small[0].to_string(),
            "motions.geometry.offsets.waterline_z_m[1]: the top waterline must be above the largest draught "
            "(0.00628437 m at the hull's scale, draught 0.228 m), got 0.4");
  const auto full_scale = errors_of(offsets_case({"scale_ratio: 1", "waterline_z_m: [0, 25.46]"}));
  EXPECT_TRUE(full_scale.empty()) << join_errors(full_scale);
}

TEST(CaseValidation, AngleIncrementStepCountUsesThePropellerRate) {
  v1::CaseSpec spec;
  ASSERT_TRUE(load_case_text(minimal_text(), &spec, nullptr).is_ok());
  spec.mutable_numerics()->clear_time_step_s();
  spec.mutable_numerics()->set_angle_increment_deg(0.1);
  spec.mutable_numerics()->set_duration_s(1e5);
  // Δt = 0.1° / (360° × 11.5 rev/s) = 2.4155e-5 s → 4.14e9 steps > 5e7.
  const auto errors = validate_case(spec);
  ASSERT_EQ(errors.size(), 1u) << join_errors(errors);
  EXPECT_EQ(errors[0].path, "numerics.angle_increment_deg");
  spec.mutable_numerics()->set_duration_s(100.0);  // 4.14e6 steps
  EXPECT_TRUE(validate_case(spec).empty()) << join_errors(validate_case(spec));
}

TEST(CaseValidation, EmptyCaseReportsEveryRequiredSection) {
  const auto errors = validate_case(v1::CaseSpec());
  std::vector<std::string> paths;
  for (const auto& e : errors) paths.push_back(e.path);
  for (const char* p : {"name", "hull", "propeller", "operation", "environment", "numerics"}) {
    EXPECT_NE(std::find(paths.begin(), paths.end(), p), paths.end()) << p << " not reported:\n" << join_errors(errors);
  }
}

}  // namespace
}  // namespace seaprop
