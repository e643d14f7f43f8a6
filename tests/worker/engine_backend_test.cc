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
  EXPECT_NE(missing.status().message().find("builtin (ad, blade); synthetic (synthetic)"), std::string::npos)
      << missing.status().message();
}

TEST(EngineBackendRegistry, AnotherBackendIsNotStoodInFor) {
  worker::register_builtin_backends();
  worker::BackendJob job;
  job.backend = "cfd-of-the-future";
  job.model = "ad";
  auto missing = worker::EngineBackendRegistry::create(job);
  ASSERT_FALSE(missing.is_ok());
  EXPECT_NE(missing.status().message().find("no backend \"cfd-of-the-future\" running model \"ad\""), std::string::npos)
      << missing.status().message();
}

TEST(EngineBackendRegistry, ABuiltinRunGoesToAStandInNamedByItsModel) {
  // run_model_as ad=synthetic: the job's backend stays builtin, its model is synthetic's.
  worker::register_builtin_backends();
  worker::BackendJob job;
  job.model = "synthetic";
  job.spec.mutable_numerics()->set_duration_s(1);
  auto created = worker::EngineBackendRegistry::create(job);
  ASSERT_TRUE(created.is_ok()) << created.status().message();
  EXPECT_FALSE((*created)->channels().empty());
}

}  // namespace
}  // namespace seaprop
