// A submission's backend choice: defaults, and the rule each refusal names.
#include "server/service/run_submission.h"

#include <gtest/gtest.h>

namespace seaprop::server {
namespace {

v1::BackendChoice choice(const std::string& name, const std::string& mesh = "", int ranks = 0) {
  v1::BackendChoice c;
  c.set_name(name);
  c.set_mesh(mesh);
  c.set_ranks(ranks);
  return c;
}

v1::CaseSpec cfd_case() {
  v1::CaseSpec spec;
  spec.mutable_openfoam()->set_domain(v1::PROPELLER_OPEN_WATER);
  return spec;
}

TEST(ResolveBackend, UnsetIsTheBuiltinEngineOnOneRank) {
  auto backend = resolve_backend({}, v1::MODEL_KIND_BLADE_RESOLVED, {});
  ASSERT_TRUE(backend.is_ok()) << backend.status().message();
  EXPECT_EQ(*backend, (RunBackend{"builtin", "", 1}));
}

TEST(ResolveBackend, OpenFoamDefaultsToTheCoarseMeshOnOneRank) {
  auto backend = resolve_backend(choice("openfoam"), v1::MODEL_KIND_UNSPECIFIED, cfd_case());
  ASSERT_TRUE(backend.is_ok()) << backend.status().message();
  EXPECT_EQ(*backend, (RunBackend{"openfoam", "coarse", 1}));
  auto fine = resolve_backend(choice("openfoam", "fine", 64), v1::MODEL_KIND_ACTUATOR_DISK, cfd_case());
  ASSERT_TRUE(fine.is_ok());
  EXPECT_EQ(*fine, (RunBackend{"openfoam", "fine", 64}));
}

TEST(ResolveBackend, RefusalsNameTheFieldAndTheRule) {
  struct Case {
    v1::BackendChoice choice;
    v1::ModelKind model;
    v1::CaseSpec spec;
    std::string message;
  };
  const std::vector<Case> cases = {
      {choice("fluent"), v1::MODEL_KIND_ACTUATOR_DISK, cfd_case(), "backend.name: must be builtin or openfoam, got 'fluent'"},
      {choice("builtin", "fine"), v1::MODEL_KIND_ACTUATOR_DISK, {}, "backend.mesh: the builtin backend has no mesh"},
      {choice("builtin", "", 2), v1::MODEL_KIND_ACTUATOR_DISK, {}, "backend.ranks: the builtin backend runs on one rank, got 2"},
      {choice("openfoam", "", -1), v1::MODEL_KIND_ACTUATOR_DISK, cfd_case(), "backend.ranks: must be >= 0"},
      {choice("openfoam", "", 5000), v1::MODEL_KIND_ACTUATOR_DISK, cfd_case(), "backend.ranks: must be 1..1024, got 5000"},
      {choice("openfoam", "huge"), v1::MODEL_KIND_ACTUATOR_DISK, cfd_case(), "backend.mesh: must be coarse, medium or fine, got 'huge'"},
      {choice("openfoam"), v1::MODEL_KIND_BLADE_RESOLVED, cfd_case(), "the openfoam backend runs the actuator disk only"},
      {choice("openfoam"), v1::MODEL_KIND_ACTUATOR_DISK, {}, "openfoam.domain: required by the openfoam backend"},
  };
  for (const auto& c : cases) {
    auto backend = resolve_backend(c.choice, c.model, c.spec);
    ASSERT_FALSE(backend.is_ok()) << c.message;
    EXPECT_EQ(backend.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(backend.status().message().find(c.message), std::string::npos) << backend.status().message();
  }
}

}  // namespace
}  // namespace seaprop::server
