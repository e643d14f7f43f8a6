// The worker's artifact cache: a case's hull STL named by sha256 is fetched
// once, checked against its name, and the case then points at the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "worker/case_artifacts.h"

namespace seaprop::worker {
namespace {

v1::CaseSpec case_with_artifact(const std::string& sha256) {
  v1::CaseSpec spec;
  spec.mutable_motions()->mutable_geometry()->mutable_stl()->set_artifact_sha256(sha256);
  return spec;
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class CaseArtifacts : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("seaprop-artifacts-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::filesystem::path directory_;
};

TEST(Sha256, MatchesTheStandardTestVector) {
  // FIPS 180-2 example "abc".
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST_F(CaseArtifacts, FetchesOnceAndPointsTheCaseAtTheCachedFile) {
  const std::string content = "solid hull\nendsolid hull\n";
  const std::string sha = sha256_hex(content);
  int fetches = 0;
  auto fetch = [&](const std::string& requested) -> Result<std::string> {
    ++fetches;
    EXPECT_EQ(requested, sha);
    return content;
  };
  for (int attempt = 0; attempt < 2; ++attempt) {
    auto localised = localise_case_artifacts(case_with_artifact(sha), directory_.string(), fetch);
    ASSERT_TRUE(localised.is_ok()) << localised.status().message();
    const v1::StlHull& stl = localised->motions().geometry().stl();
    ASSERT_EQ(stl.file_case(), v1::StlHull::kPath);
    EXPECT_TRUE(std::filesystem::path(stl.path()).is_absolute());
    EXPECT_EQ(read(stl.path()), content);
  }
  EXPECT_EQ(fetches, 1);
}

TEST_F(CaseArtifacts, ContentThatDoesNotMatchItsShaIsRefusedAndNotCached) {
  const std::string sha = sha256_hex("the real hull");
  auto localised = localise_case_artifacts(case_with_artifact(sha), directory_.string(),
                                           [](const std::string&) -> Result<std::string> { return std::string("x"); });
  ASSERT_FALSE(localised.is_ok());
  EXPECT_EQ(localised.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(localised.status().message().find("motions.geometry.stl.artifact_sha256"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(directory_ / sha));
}

TEST_F(CaseArtifacts, ACorruptedCachedCopyIsFetchedAgain) {
  const std::string content = "hull bytes";
  const std::string sha = sha256_hex(content);
  std::filesystem::create_directories(directory_);
  std::ofstream(directory_ / sha) << "damaged";
  int fetches = 0;
  auto localised = localise_case_artifacts(case_with_artifact(sha), directory_.string(),
                                           [&](const std::string&) -> Result<std::string> {
                                             ++fetches;
                                             return content;
                                           });
  ASSERT_TRUE(localised.is_ok());
  EXPECT_EQ(fetches, 1);
  EXPECT_EQ(read(localised->motions().geometry().stl().path()), content);
}

TEST_F(CaseArtifacts, AFetchFailureNamesTheFieldAndCasesWithoutArtifactsAreUnchanged) {
  auto failed = localise_case_artifacts(case_with_artifact(std::string(64, 'a')), directory_.string(),
                                        [](const std::string&) -> Result<std::string> {
                                          return Status::not_found("GetArtifact: not found");
                                        });
  ASSERT_FALSE(failed.is_ok());
  EXPECT_NE(failed.status().message().find("motions.geometry.stl.artifact_sha256"), std::string::npos);

  v1::CaseSpec plain;
  plain.set_name("no motions");
  auto unchanged = localise_case_artifacts(plain, directory_.string(), [](const std::string&) -> Result<std::string> {
    ADD_FAILURE() << "nothing to fetch";
    return std::string();
  });
  ASSERT_TRUE(unchanged.is_ok());
  EXPECT_EQ(unchanged->SerializeAsString(), plain.SerializeAsString());
}
}  // namespace
}  // namespace seaprop::worker
