// The worker's backend registry.
#include <gtest/gtest.h>

#include "worker/engine_backend.h"

namespace seaprop {
namespace {

TEST(EngineBackendRegistry, UnknownModelIsNotFoundNamingTheKnownOnes) {
  worker::register_builtin_backends();
  auto missing = worker::EngineBackendRegistry::create_for_model("openfoam", {});
  ASSERT_FALSE(missing.is_ok());
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
  EXPECT_NE(missing.status().message().find("ad, blade, synthetic"), std::string::npos) << missing.status().message();
}

}  // namespace
}  // namespace seaprop
