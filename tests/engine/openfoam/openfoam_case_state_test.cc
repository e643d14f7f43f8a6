// A case's restart state: which written time is the latest complete one, and
// the archive of it unpacked into a fresh case.
#include "engine/openfoam/openfoam_case_state.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>
#include <iterator>

namespace seaprop {
namespace {

namespace fs = std::filesystem;

class CaseStateTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/seaprop_case_state_XXXXXX";
    root_ = mkdtemp(tmpl);
  }
  void TearDown() override { fs::remove_all(root_); }
  void write(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
  }
  static std::string read(const fs::path& file) {
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  fs::path root_;
};

TEST_F(CaseStateTest, TheLatestTimeIsTheLargestNumberNotTheLastName) {
  const fs::path c = root_ / "case";
  for (const char* t : {"0", "0.25", "1e-05", "0.5", "2"}) fs::create_directories(c / t);
  fs::create_directories(c / "constant");
  fs::create_directories(c / "postProcessing");
  auto latest = latest_written_time(c, 1);
  ASSERT_TRUE(latest);
  EXPECT_EQ(latest->name, "2");
  EXPECT_DOUBLE_EQ(latest->time_s, 2.0);
  EXPECT_FALSE(latest_written_time(root_ / "empty", 1));
}

TEST_F(CaseStateTest, DecomposedTheLatestTimeIsOneEveryProcessorHas) {
  const fs::path c = root_ / "case";
  for (const char* p : {"processor0", "processor1"}) fs::create_directories(c / p / "0.25");
  fs::create_directories(c / "processor0" / "0.5");  // processor1 still writing
  auto latest = latest_written_time(c, 2);
  ASSERT_TRUE(latest);
  EXPECT_EQ(latest->name, "0.25");
}

TEST_F(CaseStateTest, AnArchiveUnpacksIntoAFreshCaseWithTheTimeTheMeshAndThePluginFilesNotTheSettings) {
  const fs::path c = root_ / "case", fresh = root_ / "fresh";
  write(c / "system" / "controlDict", "stopAt writeNow;\n");  // how the solver was stopped
  write(c / "constant" / "polyMesh" / "points", "points of the mesh\n");
  write(c / "0.5" / "U", "U at 0.5\n");
  write(c / "0.5" / "uniform" / "time", "deltaT 0.001;\n");
  write(c / "0.25" / "U", "U at 0.25 (not packed)\n");
  write(c / "postProcessing" / "propeller" / "0" / "actuatorDiskPropeller.dat", "# time n\n0.001 11.5\n");
  auto archive = pack_case_state(c, {"0.5", 0.5}, 1);
  ASSERT_TRUE(archive.is_ok()) << archive.status().message();
  EXPECT_GT(archive->size(), 0u);
  write(fresh / "system" / "controlDict", "as written by the plan\n");
  ASSERT_TRUE(unpack_case_state(fresh, *archive).is_ok());
  EXPECT_EQ(read(fresh / "0.5" / "U"), "U at 0.5\n");
  EXPECT_EQ(read(fresh / "0.5" / "uniform" / "time"), "deltaT 0.001;\n");
  EXPECT_EQ(read(fresh / "constant" / "polyMesh" / "points"), "points of the mesh\n");
  EXPECT_EQ(read(fresh / "postProcessing" / "propeller" / "0" / "actuatorDiskPropeller.dat"), "# time n\n0.001 11.5\n");
  EXPECT_EQ(read(fresh / "system" / "controlDict"), "as written by the plan\n");  // system/ is the plan's
  EXPECT_FALSE(fs::exists(fresh / "0.25"));
}

TEST_F(CaseStateTest, AGarbledArchiveIsAnError) {
  fs::create_directories(root_ / "fresh");
  EXPECT_FALSE(unpack_case_state(root_ / "fresh", "not a tar.gz").is_ok());
}

}  // namespace
}  // namespace seaprop
