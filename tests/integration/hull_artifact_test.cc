// A case whose hull STL is a local file: `seaprop case create` uploads it as
// a content-addressed artifact and stores the case with its sha256, so that
// workers on other machines can fetch it (docs/architecture.md, artifacts).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/integration/service_harness.h"

namespace seaprop::testing {
namespace {

TEST(HullArtifact, CaseCreateUploadsTheLocalStlOnceAndStoresItsSha) {
  ServiceHarness service;
  const std::string stl = service.dir() + "/wigley.stl.gz";
  std::filesystem::copy_file(std::string(SEAPROP_DATA_DIR) + "/geometry/wigley.stl.gz", stl);
  const std::string case_file = service.dir() + "/with_hull.yaml";
  // The example's own motions block (the DTC's STL) is replaced by this one.
  std::string base = read_file(source_path("examples/dtc_calm.yaml"));
  const auto from = base.find("\nmotions:\n"), to = base.find("\nnumerics:", from);
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  base.erase(from, to - from);
  std::ofstream(case_file) << base
                           << "\nmotions:\n  mode: MOTIONS_STRIP_THEORY\n  geometry:\n    stl:\n"
                              "      path: wigley.stl.gz\n      scale_ratio: 1\n";
  std::string out, err;
  ASSERT_EQ(service.run_cli({"case", "create", case_file, "--json"}, &out, &err), 0) << err;
  EXPECT_NE(err.find("artifact"), std::string::npos) << err;

  v1::ListCasesResponse cases;
  ASSERT_TRUE(service.client().list_cases({}, &cases).ok());
  ASSERT_EQ(cases.cases_size(), 1);
  v1::GetCaseRequest request;
  request.set_case_id(cases.cases(0).id());
  v1::Case stored;
  ASSERT_TRUE(service.client().get_case(request, &stored).ok());
  const v1::StlHull& hull = stored.spec().motions().geometry().stl();
  ASSERT_EQ(hull.file_case(), v1::StlHull::kArtifactSha256);
  EXPECT_EQ(hull.artifact_sha256().size(), 64u);

  v1::GetArtifactResponse artifact;
  ASSERT_TRUE(service.client().get_artifact(hull.artifact_sha256(), &artifact).ok());
  EXPECT_EQ(artifact.content(), read_file(stl));

  // A second revision with the same file reuses the stored artifact.
  ASSERT_EQ(service.run_cli({"case", "update", std::to_string(stored.id()), case_file}, &out, &err), 0) << err;
  EXPECT_NE(err.find("already stored"), std::string::npos) << err;
}

}  // namespace
}  // namespace seaprop::testing
