// Case files → CaseSpec: the fixtures load, YAML and JSON agree, the canonical
// writers round-trip, and the loader's shape errors name the field.
#include "engine/case/case_loader.h"

#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <future>
#include <memory>
#include <sstream>
#include <thread>

#include "engine/case/case_validation.h"

namespace seaprop {
namespace {

using google::protobuf::util::MessageDifferencer;

std::string fixture_path(const std::string& name) {
  return std::string(SEAPROP_SOURCE_DIR) + "/tests/data/cases/" + name;
}

v1::CaseSpec load_ok(std::string_view text) {
  v1::CaseSpec spec;
  std::vector<FieldError> errors;
  const Status s = load_case_text(text, &spec, &errors);
  EXPECT_TRUE(s.is_ok()) << s.message();
  EXPECT_TRUE(errors.empty());
  return spec;
}

std::vector<FieldError> load_errors(std::string_view text, const CaseLoadLimits& limits = {}) {
  v1::CaseSpec spec;
  std::vector<FieldError> errors;
  const Status s = load_case_text(text, &spec, &errors, limits);
  EXPECT_FALSE(s.is_ok());
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message(), join_errors(errors));
  return errors;
}

TEST(CaseLoader, MinimalYamlFixtureLoadsWithTheThesisDtcParticulars) {
  v1::CaseSpec spec;
  std::vector<FieldError> errors;
  ASSERT_TRUE(load_case_file(fixture_path("minimal_valid.yaml"), &spec, &errors).is_ok()) << join_errors(errors);
  // docs/validation/cases.md B, Table 9.
  EXPECT_DOUBLE_EQ(spec.hull().lpp_m(), 5.577);
  EXPECT_DOUBLE_EQ(spec.hull().beam_m(), 0.801);
  EXPECT_DOUBLE_EQ(spec.hull().block_coefficient(), 0.661);
  EXPECT_DOUBLE_EQ(spec.hull().scale_ratio(), 63.65);
  EXPECT_EQ(spec.propeller().blade_count(), 5);
  EXPECT_EQ(spec.propeller().rotation(), v1::RIGHT_HANDED);
  EXPECT_DOUBLE_EQ(spec.operation().froude_number(), 0.139);
  EXPECT_DOUBLE_EQ(spec.operation().propeller_speed().fixed_rps(), 11.5);
  EXPECT_TRUE(spec.environment().has_calm());
  ASSERT_EQ(spec.hull().resistance().table().speed_mps_size(), 6);
  EXPECT_DOUBLE_EQ(spec.hull().resistance().table().speed_mps(5), 1.668);
  EXPECT_TRUE(spec.hull().resistance().table().extrapolate_low_speed());
  EXPECT_TRUE(validate_case(spec).empty()) << join_errors(validate_case(spec));
}

TEST(CaseLoader, JsonFixtureGivesTheSameCaseAsTheYamlFixture) {
  v1::CaseSpec from_yaml;
  v1::CaseSpec from_json;
  ASSERT_TRUE(load_case_file(fixture_path("minimal_valid.yaml"), &from_yaml, nullptr).is_ok());
  const Status s = load_case_file(fixture_path("minimal_valid.json"), &from_json, nullptr);
  ASSERT_TRUE(s.is_ok()) << s.message();
  EXPECT_TRUE(MessageDifferencer::Equals(from_yaml, from_json));
}

TEST(CaseLoader, MissingFileIsNotFoundNamingThePath) {
  v1::CaseSpec spec;
  std::vector<FieldError> errors;
  const Status s = load_case_file("/nonexistent/dir/case.yaml", &spec, &errors);
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_NE(s.message().find("/nonexistent/dir/case.yaml"), std::string::npos);
  ASSERT_EQ(errors.size(), 1u);
}

// A case that sets every kind of field: nested messages, oneofs, optional
// presence, repeated doubles, enums, bools, int32, uint64 and awkward text.
v1::CaseSpec rich_case() {
  return load_ok(R"(
name: "rich: case # with 'quotes' and \"double\" ones"
hull:
  lpp_m: 5.577
  beam_m: 0.801
  draught_aft_m: 0.228
  draught_fore_m: 0.228
  block_coefficient: 0.661
  scale_ratio: 1
  lcb_percent_lpp: 0.0
  resistance: {ittc57: {form_factor: 0.094, wave_resistance_coefficient: 1.932e-4}}
propeller:
  diameter_m: 0.14
  blade_count: 5
  hub_diameter_ratio: 0.176
  pitch_ratio: 0.959
  expanded_area_ratio: 0.8
  rotation: left
  centre_x_m: 0.1
  centre_z_m: -0.13
  open_water: {bseries: {reynolds_correction: false}}
  wake: {single_screw: {cosine_harmonics: [0.3, -0.1, 0.05]}}
model: {kind: blade, actuator_disk: {radial_cells: 20}}
operation:
  speed_kn: 3.0
  surge: free
  propeller_speed: {self_propulsion: {}}
environment:
  irregular:
    spectrum: {jonswap: {significant_height_m: 0.05, peak_period_s: 1.2, gamma: 3.3}}
    component_count: 200
    spacing: EQUAL_ENERGY
    seed: 18446744073709551615
numerics: {angle_increment_deg: 2, duration_s: 30, output_rate_hz: 100}
)");
}

TEST(CaseLoader, YamlWriterRoundTripsEveryFieldKind) {
  const v1::CaseSpec spec = rich_case();
  EXPECT_EQ(spec.environment().irregular().seed(), 18446744073709551615ull);
  EXPECT_EQ(spec.model().kind(), v1::MODEL_KIND_BLADE_RESOLVED);
  EXPECT_TRUE(spec.propeller().open_water().bseries().has_reynolds_correction());
  EXPECT_TRUE(spec.hull().has_lcb_percent_lpp());  // presence of an explicit 0
  const std::string yaml = case_to_yaml(spec);
  EXPECT_TRUE(MessageDifferencer::Equals(load_ok(yaml), spec)) << yaml;
  const v1::CaseSpec minimal = [] {
    v1::CaseSpec s;
    EXPECT_TRUE(load_case_file(fixture_path("minimal_valid.yaml"), &s, nullptr).is_ok());
    return s;
  }();
  EXPECT_TRUE(MessageDifferencer::Equals(load_ok(case_to_yaml(minimal)), minimal));
}

TEST(CaseLoader, JsonWriterRoundTripsEveryFieldKind) {
  const v1::CaseSpec spec = rich_case();
  const std::string json = case_to_json(spec);
  EXPECT_NE(json.find("\"block_coefficient\""), std::string::npos);  // proto names, not camelCase
  EXPECT_TRUE(MessageDifferencer::Equals(load_ok(json), spec)) << json;
}

TEST(CaseLoader, AcceptsJsonCamelCaseNamesAndCaseInsensitiveEnumsAndAliases) {
  const v1::CaseSpec spec = load_ok(R"({"hull": {"lppM": 5.5, "blockCoefficient": 0.6},
      "model": {"kind": "ad"}, "operation": {"surge": "Surge_Free", "propellerSpeed": {"fixedRpm": 600}},
      "environment": {"calm": null}})");
  EXPECT_DOUBLE_EQ(spec.hull().lpp_m(), 5.5);
  EXPECT_DOUBLE_EQ(spec.hull().block_coefficient(), 0.6);
  EXPECT_EQ(spec.model().kind(), v1::MODEL_KIND_ACTUATOR_DISK);
  EXPECT_EQ(spec.operation().surge(), v1::SURGE_FREE);
  EXPECT_DOUBLE_EQ(spec.operation().propeller_speed().fixed_rpm(), 600.0);
  EXPECT_TRUE(spec.environment().has_calm());  // an empty value selects the member
}

// ModelKind's values gained the MODEL_KIND_ prefix after case files had been
// written with ACTUATOR_DISK / BLADE_RESOLVED: both spellings load.
TEST(CaseLoader, EnumValuesLoadWithOrWithoutTheirEnumsPrefix) {
  for (const char* kind : {"MODEL_KIND_BLADE_RESOLVED", "BLADE_RESOLVED", "blade_resolved", "blade", "2"}) {
    const v1::CaseSpec spec = load_ok(std::string(R"({"hull": {"lppM": 5.5}, "model": {"kind": ")") + kind +
                                      R"("}, "environment": {"calm": null}})");
    EXPECT_EQ(spec.model().kind(), v1::MODEL_KIND_BLADE_RESOLVED) << kind;
  }
  v1::CaseSpec spec;
  std::vector<FieldError> errors;
  EXPECT_FALSE(load_case_text(R"({"model": {"kind": "KIND_BLADE_RESOLVED"}})", &spec, &errors).is_ok());
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].to_string().find("the MODEL_KIND_ prefix may be left out"), std::string::npos)
      << errors[0].to_string();
}

TEST(CaseLoader, IntegralFloatingTextIsAnIntegerButFractionalIsNot) {
  EXPECT_EQ(load_ok("propeller: {blade_count: 5.0}").propeller().blade_count(), 5);
  EXPECT_EQ(load_ok("environment: {irregular: {component_count: 1e3}}").environment().irregular().component_count(),
            1000);
  const auto errors = load_errors("propeller: {blade_count: 2.5}");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].to_string(), "propeller.blade_count: must be an integer (no fractional part), got 2.5");
  const auto too_big = load_errors("environment: {irregular: {component_count: 3000000000}}");
  ASSERT_EQ(too_big.size(), 1u);
  EXPECT_NE(too_big[0].rule.find("-2147483648..2147483647"), std::string::npos);
}

TEST(CaseLoader, CollectsEveryErrorInsteadOfStoppingAtTheFirst) {
  const auto errors = load_errors(R"(
hull: {lpp_m: -.inf, beam_m: abc, blok_coefficient: 0.6}
propeller: {diameter_m: [1], blade_count: x}
colour: red
)");
  ASSERT_EQ(errors.size(), 6u) << join_errors(errors);
  EXPECT_EQ(errors[0].path, "hull.lpp_m");
  EXPECT_EQ(errors[1].path, "hull.beam_m");
  EXPECT_EQ(errors[2].to_string(), "hull.blok_coefficient: unknown field; did you mean block_coefficient?");
  EXPECT_EQ(errors[3].to_string(), "propeller.diameter_m: must be a number, got a sequence");
  EXPECT_EQ(errors[4].to_string(), "propeller.blade_count: must be an integer, got x");
  EXPECT_EQ(errors[5].to_string(), "colour: unknown field");
}

TEST(CaseLoader, CustomLimitsApply) {
  CaseLoadLimits limits;
  limits.max_sequence_length = 3;
  const auto errors = load_errors("hull: {resistance: {table: {speed_mps: [1, 2, 3, 4]}}}", limits);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].to_string(), "hull.resistance.table.speed_mps: must have at most 3 elements, got 4 elements");
  limits.max_text_bytes = 10;
  EXPECT_EQ(load_errors("name: longer than ten bytes", limits)[0].rule, "case text must be at most 10 bytes");
}

// Binary files are named as such with the offset of the first byte that is
// not UTF-8 text (before, bytes yaml-cpp read as UTF-16 or as nothing were
// reported as "case file is empty").
TEST(CaseLoader, BinaryBytesAreReportedAsNotTextWithTheirOffset) {
  const std::pair<std::string, std::string> cases[] = {
      {std::string("\xff\xfe\x80\x81\x90\xa0", 6), "byte 0xff at offset 0"},          // high bytes (UTF-16 BOM)
      {std::string("\x1f\x8b\x08\x00", 4), "byte 0x1f at offset 0"},                     // gzip header
      {std::string("name: x\n\xc3\x28", 10), "byte 0xc3 at offset 8"},                    // broken 2-byte sequence
      {std::string("name: \xed\xa0\x80", 9), "byte 0xed at offset 6"},                    // UTF-16 surrogate
      {std::string("name: \xc0\xaf", 8), "byte 0xc0 at offset 6"},                         // overlong '/'
  };
  for (const auto& [text, where] : cases) {
    const auto errors = load_errors(text);
    ASSERT_EQ(errors.size(), 1u) << where;
    EXPECT_EQ(errors[0].value, where);
    EXPECT_NE(errors[0].rule.find("must be text"), std::string::npos) << errors[0].rule;
    EXPECT_EQ(errors[0].rule.find("empty"), std::string::npos) << errors[0].rule;
  }
  EXPECT_NE(load_errors(std::string("\xff\xfe\x80", 3))[0].rule.find("not UTF-8"), std::string::npos);
  // A file of random high bytes, through load_case_file.
  const std::string path = ::testing::TempDir() + "/binary_case.yaml";
  {
    std::ofstream out(path, std::ios::binary);
    for (int i = 0; i < 256; ++i) out.put(static_cast<char>(0x80 + (i * 37) % 128));
  }
  v1::CaseSpec spec;
  std::vector<FieldError> errors;
  EXPECT_FALSE(load_case_file(path, &spec, &errors).is_ok());
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].value, "byte 0x80 at offset 0");
  // Well-formed UTF-8 text (2-, 3- and 4-byte sequences) still loads.
  EXPECT_EQ(load_ok("name: \"Modell \xc3\xa4 \xe2\x80\x94 \xf0\x9f\x9a\xa2\"\n").name(),
            "Modell \xc3\xa4 \xe2\x80\x94 \xf0\x9f\x9a\xa2");
}

// load_case_text on a thread, waited for with a deadline: the bug below was
// an endless loop, which must fail the test rather than hang it.
std::vector<FieldError> load_errors_within(const std::string& text, std::chrono::seconds deadline) {
  auto done = std::make_shared<std::promise<std::vector<FieldError>>>();
  std::future<std::vector<FieldError>> result = done->get_future();
  std::thread([text, done] {
    v1::CaseSpec spec;
    std::vector<FieldError> errors;
    (void)load_case_text(text, &spec, &errors);
    done->set_value(std::move(errors));
  }).detach();
  if (result.wait_for(deadline) != std::future_status::ready) {
    ADD_FAILURE() << "load_case_text did not return within " << deadline.count() << " s: '" << text << "'";
    std::_Exit(1);  // the thread cannot be stopped
  }
  return result.get();
}

// Found by fuzz/case_loader_fuzzer.cc (a 5 s timeout on "- a\n-\n,\n\n",
// fuzz/corpus/case_loader/regression-stray-comma): yaml-cpp 0.7's LoadAll()
// loops forever, collecting empty documents, on a ',' outside a flow
// collection (jbeder/yaml-cpp#1319), so `seaprop case create` hung and
// grew without bound on such a file.
TEST(CaseLoader, StrayCommaIsASyntaxErrorNamingItsLineNotAnEndlessLoop) {
  const struct {
    std::string text;
    std::string line;
  } cases[] = {{"- a\n-\n,\n\n", "line 3"}, {",\n", "line 1"}, {"name: x\nhull: {lpp_m: 1}\n,\n", "line 3"}};
  for (const auto& c : cases) {
    const std::vector<FieldError> errors = load_errors_within(c.text, std::chrono::seconds(20));
    ASSERT_EQ(errors.size(), 1u) << c.text;
    EXPECT_NE(errors[0].rule.find("YAML syntax error at " + c.line), std::string::npos) << errors[0].to_string();
  }
}

TEST(CaseLoader, SecondDocumentIsStillRefusedAsOneTooMany) {
  const std::vector<FieldError> errors = load_errors("name: a\n---\nname: b\n---\nname: c\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rule, "a case file holds one YAML document");
}

}  // namespace
}  // namespace seaprop
