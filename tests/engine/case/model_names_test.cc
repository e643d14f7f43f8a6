// The one mapping between the models' short names and ModelKind.
#include <gtest/gtest.h>

#include "engine/case/model_names.h"

namespace seaprop {
namespace {

TEST(ModelNames, EveryNameMapsToItsKindAndBack) {
  EXPECT_EQ(model_kind_from_name("ad"), v1::MODEL_KIND_ACTUATOR_DISK);
  EXPECT_EQ(model_kind_from_name("blade"), v1::MODEL_KIND_BLADE_RESOLVED);
  for (std::string_view name : kModelNames) EXPECT_EQ(model_name(*model_kind_from_name(name)), name);
  EXPECT_EQ(model_name(v1::MODEL_KIND_UNSPECIFIED), "ad") << "case.proto: unspecified is the actuator disk";
}

TEST(ModelNames, UnknownNamesAreRefusedWithTheRule) {
  EXPECT_FALSE(model_kind_from_name("csm"));  // a case-file alias, not a run's model name
  EXPECT_FALSE(model_kind_from_name("AD"));
  EXPECT_FALSE(model_kind_from_name(""));
  EXPECT_EQ(model_name_rule("model", "cfd"), "model: must be \"ad\" or \"blade\", got \"cfd\"");
}

}  // namespace
}  // namespace seaprop
