// --set field.path=value overrides: they set what they name, create the
// messages on the way, switch oneof members, and name the path on error
// without touching the case.
#include "engine/case/case_overrides.h"

#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include "engine/case/case_loader.h"
#include "engine/case/case_validation.h"

namespace seaprop {
namespace {

using google::protobuf::util::MessageDifferencer;

v1::CaseSpec minimal() {
  v1::CaseSpec spec;
  const Status s =
      load_case_file(std::string(SEAPROP_SOURCE_DIR) + "/tests/data/cases/minimal_valid.yaml", &spec, nullptr);
  EXPECT_TRUE(s.is_ok()) << s.message();
  return spec;
}

TEST(CaseOverrides, SetsScalarsEnumsAndBoolsThroughNestedPaths) {
  v1::CaseSpec spec = minimal();
  ASSERT_TRUE(apply_override(&spec, "propeller.diameter_m=0.15").is_ok());
  ASSERT_TRUE(apply_override(&spec, "propeller.blade_count=4").is_ok());
  ASSERT_TRUE(apply_override(&spec, "model.kind=blade").is_ok());
  ASSERT_TRUE(apply_override(&spec, "operation.surge = free").is_ok());
  ASSERT_TRUE(apply_override(&spec, "hull.resistance.table.extrapolate_low_speed=false").is_ok());
  EXPECT_DOUBLE_EQ(spec.propeller().diameter_m(), 0.15);
  EXPECT_EQ(spec.propeller().blade_count(), 4);
  EXPECT_EQ(spec.model().kind(), v1::MODEL_KIND_BLADE_RESOLVED);
  EXPECT_EQ(spec.operation().surge(), v1::SURGE_FREE);
  EXPECT_TRUE(spec.hull().resistance().table().has_extrapolate_low_speed());
  EXPECT_FALSE(spec.hull().resistance().table().extrapolate_low_speed());
  ASSERT_TRUE(apply_override(&spec, "model.kind=ad").is_ok());
  EXPECT_EQ(spec.model().kind(), v1::MODEL_KIND_ACTUATOR_DISK);
}

TEST(CaseOverrides, SelectingAOneofMemberCreatesItAndClearsTheOthers) {
  v1::CaseSpec spec = minimal();
  // A study sweep over λ/Lpp (docs/validation/cases.md B2, case 1).
  ASSERT_TRUE(apply_override(&spec, "environment.regular.wavelength_over_lpp=0.187").is_ok());
  ASSERT_TRUE(apply_override(&spec, "environment.regular.height_m=0.06").is_ok());
  EXPECT_FALSE(spec.environment().has_calm());
  EXPECT_DOUBLE_EQ(spec.environment().regular().wavelength_over_lpp(), 0.187);
  ASSERT_TRUE(apply_override(&spec, "operation.speed_mps=1.028").is_ok());
  EXPECT_FALSE(spec.operation().has_froude_number());
  EXPECT_TRUE(validate_case(spec).empty()) << join_errors(validate_case(spec));
  ASSERT_TRUE(apply_override(&spec, "environment.calm={}").is_ok());
  EXPECT_TRUE(spec.environment().has_calm());
  EXPECT_FALSE(spec.environment().has_regular());
}

TEST(CaseOverrides, RepeatedFieldsTakeACommaSeparatedList) {
  v1::CaseSpec spec = minimal();
  ASSERT_TRUE(apply_override(&spec, "hull.resistance.table.speed_mps=1, 2,3").is_ok());
  ASSERT_EQ(spec.hull().resistance().table().speed_mps_size(), 3);
  EXPECT_DOUBLE_EQ(spec.hull().resistance().table().speed_mps(1), 2.0);
  ASSERT_TRUE(apply_override(&spec, "hull.resistance.table.speed_mps=").is_ok());
  EXPECT_EQ(spec.hull().resistance().table().speed_mps_size(), 0);
}

TEST(CaseOverrides, EmptyValueClearsAnOptionalField) {
  v1::CaseSpec spec = minimal();
  ASSERT_TRUE(spec.numerics().has_time_step_s());
  ASSERT_TRUE(apply_override(&spec, "numerics.time_step_s=").is_ok());
  EXPECT_FALSE(spec.numerics().has_time_step_s());
}

TEST(CaseOverrides, AcceptsJsonNames) {
  v1::CaseSpec spec = minimal();
  ASSERT_TRUE(apply_override(&spec, "propeller.hubDiameterRatio=0.2").is_ok());
  EXPECT_DOUBLE_EQ(spec.propeller().hub_diameter_ratio(), 0.2);
}

TEST(CaseOverrides, OverridesRoundTripThroughTheCaseWriters) {
  v1::CaseSpec spec = minimal();
  ASSERT_TRUE(apply_override(&spec, "environment.irregular.seed=42").is_ok());
  ASSERT_TRUE(apply_override(&spec, "environment.irregular.spectrum.jonswap.peak_period_s=1.2").is_ok());
  v1::CaseSpec reloaded;
  ASSERT_TRUE(load_case_text(case_to_yaml(spec), &reloaded, nullptr).is_ok());
  EXPECT_TRUE(MessageDifferencer::Equals(reloaded, spec));
  EXPECT_EQ(reloaded.environment().irregular().seed(), 42u);
}

TEST(CaseOverrides, ErrorsNameThePathAndLeaveTheCaseUnchanged) {
  const v1::CaseSpec original = minimal();
  struct Bad {
    const char* assignment;
    const char* message;
  };
  const Bad bad[] = {
      {"environment.regular.wavelenght_over_lpp=0.3",
       "environment.regular.wavelenght_over_lpp: unknown field; did you mean wavelength_over_lpp?"},
      {"propeller.blade_count=2.5", "propeller.blade_count: must be an integer (no fractional part), got 2.5"},
      {"propeller.diameter_m=.nan", "propeller.diameter_m: must be a finite number, got .nan"},
      {"model.kind=propeller", "model.kind: must be one of MODEL_KIND_ACTUATOR_DISK, MODEL_KIND_BLADE_RESOLVED (or ad, blade, csm; the MODEL_KIND_ prefix may be left out), got propeller"},
      {"hull.resistance.table.speed_mps=1,x,3", "hull.resistance.table.speed_mps[1]: must be a number, got x"},
      {"hull.lpp_m.value=3", "hull.lpp_m: is not a message, so it has no field 'value'"},
      {"environment.regular=3", "environment.regular: is a message; only '{}' (select it) can be assigned, got 3"},
      {"hull..lpp_m=3", "hull..lpp_m: empty field name in override path"},
      {"propeller.diameter_m", "override 'propeller.diameter_m': expected field.path=value"},
      {"operation.surge=sideways", "operation.surge: must be one of SURGE_FIXED, SURGE_FREE (or fixed, free), got sideways"},
  };
  for (const Bad& b : bad) {
    v1::CaseSpec spec = original;
    const Status s = apply_override(&spec, b.assignment);
    EXPECT_EQ(s.code(), StatusCode::kInvalidArgument) << b.assignment;
    EXPECT_EQ(s.message(), b.message);
    EXPECT_TRUE(MessageDifferencer::Equals(spec, original)) << b.assignment;
  }
}

// Found by fuzz/case_overrides_fuzzer.cc (fuzz/corpus/case_overrides/
// regression-name-not-utf8): `name=` with two 0xff bytes was set, and the
// case then serialized to bytes that do not parse (a proto3 string must be
// UTF-8; a case file's text was already checked, an override was not).
TEST(CaseOverrides, StringThatIsNotUtf8IsRefusedAndTheCaseStillRoundTrips) {
  const v1::CaseSpec original = minimal();
  v1::CaseSpec spec = original;
  const Status s = apply_override(&spec, "name=ab\xff\xff");
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message().rfind("name: must be UTF-8 text (byte 2 is not), got ab", 0), 0u) << s.message();
  EXPECT_TRUE(MessageDifferencer::Equals(spec, original));
  ASSERT_TRUE(apply_override(&spec, "name=b\xc3\xa5t \xe6\xb5\xb7").is_ok());  // "båt 海"
  v1::CaseSpec parsed;
  ASSERT_TRUE(parsed.ParseFromString(spec.SerializeAsString()));
  EXPECT_EQ(parsed.name(), "b\xc3\xa5t \xe6\xb5\xb7");
}

}  // namespace
}  // namespace seaprop
