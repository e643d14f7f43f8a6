// `seaprop analyze RUN_ID` on a stored run gives the same analysis as
// `seaprop analyze DIR` on the directory a local `seaprop run` of the same
// case writes (the engine is deterministic and the stored samples are the
// same bytes, submit_watch_series_test.cc).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/integration/service_harness.h"

namespace seaprop::testing {
namespace {

// The analysis JSON without the fields that name where the input and
// files came from.
nlohmann::json without_paths(nlohmann::json j) {
  j.erase("run_dir");
  for (auto& [name, channel] : j["channels"].items())
    if (channel.contains("psd")) channel["psd"].erase("file");
  return j;
}

TEST(AnalyzeStoredRun, StoredRunAnalysisEqualsTheLocalDirectoryAnalysis) {
  ServiceHarness service;
  const std::string case_path = source_path("examples/dtc_calm.yaml");
  run_locally(case_path, service.dir());
  service.start_worker("w1");
  const std::int64_t case_id = service.create_case(case_path);
  const std::int64_t run_id = service.submit(case_id);
  ASSERT_EQ(service.wait_final(run_id, std::chrono::seconds(60)).state(), v1::SUCCEEDED);

  const std::vector<std::string> options = {"--channels", "thrust,torque", "--omega", "6.2832", "--harmonics", "2", "--psd"};
  std::string local_out, stored_out, err;
  auto args = [&](const std::string& what, const std::string& files) {
    std::vector<std::string> a = {"analyze", what};
    a.insert(a.end(), options.begin(), options.end());
    a.insert(a.end(), {"--out", files});
    return a;
  };
  ASSERT_EQ(service.run_cli(args(service.dir() + "/local", service.dir() + "/psd_local"), &local_out, &err), 0) << err;
  ASSERT_EQ(service.run_cli(args(std::to_string(run_id), service.dir() + "/psd_stored"), &stored_out, &err), 0) << err;

  const auto local = nlohmann::json::parse(local_out), stored = nlohmann::json::parse(stored_out);
  EXPECT_EQ(stored["run_dir"], std::to_string(run_id));
  EXPECT_TRUE(stored["channels"]["thrust"].contains("harmonics"));
  EXPECT_EQ(without_paths(stored), without_paths(local));
  const std::string psd = read_file(service.dir() + "/psd_stored/psd_thrust.csv");
  EXPECT_FALSE(psd.empty());
  EXPECT_EQ(psd, read_file(service.dir() + "/psd_local/psd_thrust.csv"));

  // An unknown run is NOT_FOUND (exit code 6).
  EXPECT_EQ(service.run_cli({"analyze", "999999"}, nullptr, &err), 6) << err;
}

}  // namespace
}  // namespace seaprop::testing
