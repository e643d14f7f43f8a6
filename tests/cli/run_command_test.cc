// The local `seaprop run` and `seaprop analyze` commands as a user calls
// them: files written, exit codes, errors on stderr naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/io/series_csv.h"
#include "tests/support/cli_process.h"
#include "tests/support/test_cases.h"

namespace seaprop {
namespace {

namespace fs = std::filesystem;

using Outcome = testing::CliOutcome;
Outcome seaprop(const std::string& arguments) { return testing::run_seaprop(arguments); }

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CliFixture : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("seaprop_cli_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(CliFixture, RunWritesSummaryAndSeriesThatMatchTheEngine) {
  const auto out = seaprop("run " + std::string(SEAPROP_SOURCE_DIR) + "/examples/dtc_calm.yaml --quiet --out " +
                           (dir / "calm").string());
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const std::string csv = slurp(dir / "calm" / "series.csv");
  EXPECT_EQ(csv.rfind("t_s,thrust_N,torque_Nm,n_rps,J,KT,KQ,VA_mps,VAD_mps,power_W,speed_mps,", 0), 0u);
  // The same bytes as the engine's own samples for the same case.
  auto sim = testing::make_simulation(testing::load_example("dtc_calm.yaml"));
  testing::CsvCollector collector;
  testing::run_to_end(*sim, collector);
  EXPECT_EQ(csv.substr(csv.find('\n') + 1), collector.csv());
  auto series = read_series_csv(csv);
  ASSERT_TRUE(series.is_ok()) << series.status().message();
  EXPECT_EQ(series->channels[0].name, "thrust");
  EXPECT_EQ(series->channels[0].unit, "N");
  const auto summary = nlohmann::json::parse(slurp(dir / "calm" / "summary.json"));
  for (const char* key : {"mean", "std", "min", "max", "p2p", "unit"}) EXPECT_TRUE(summary["channels"]["thrust"].contains(key)) << key;
  for (const char* key : {"t", "w", "eta0", "etaH", "etaR", "etaD"}) EXPECT_TRUE(summary["propulsive_factors"].contains(key)) << key;
}

TEST_F(CliFixture, InvalidCaseExitsThreeAndNamesTheField) {
  std::string text = slurp(std::string(SEAPROP_SOURCE_DIR) + "/examples/dtc_calm.yaml");
  text.replace(text.find("diameter_m: 0.140"), 17, "diameter_m: -0.14");
  std::ofstream(dir / "bad.yaml") << text;
  const auto out = seaprop("run " + (dir / "bad.yaml").string() + " --out " + (dir / "bad").string());
  EXPECT_EQ(out.exit_code, 3) << out.output;
  EXPECT_NE(out.output.find("propeller.diameter_m"), std::string::npos) << out.output;
  EXPECT_FALSE(fs::exists(dir / "bad" / "summary.json"));
  const auto bad_set = seaprop("run " + std::string(SEAPROP_SOURCE_DIR) + "/examples/dtc_calm.yaml --set hull.nonsense=1");
  EXPECT_EQ(bad_set.exit_code, 3) << bad_set.output;
  EXPECT_NE(bad_set.output.find("hull.nonsense"), std::string::npos) << bad_set.output;
}

TEST_F(CliFixture, AnalyzeReportsTheFirstHarmonicAndTheGci) {
  const std::string run = (dir / "waves").string();
  ASSERT_EQ(seaprop("run " + std::string(SEAPROP_SOURCE_DIR) + "/examples/dtc_waves_case1.yaml --quiet --out " + run).exit_code, 0);
  const auto out = seaprop("analyze " + run + " --channels wave_cg --harmonics 2 --psd");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const auto j = nlohmann::json::parse(out.output.substr(out.output.find('{')));
  // The elevation at the CG is the regular wave itself: amplitude H/2.
  EXPECT_NEAR(double(j["channels"]["wave_cg"]["harmonics"]["components"][0]["amplitude"]), 0.03, 1e-6);
  EXPECT_TRUE(fs::exists(dir / "waves" / "psd_wave_cg.csv"));
  // Thesis Table 2 KT (fine, medium, coarse), r = √2: Eq. 54 ratio 0.979.
  const auto gci = seaprop("analyze --gci 0.1708,0.1743,0.18257 --ratio 1.4142135623730951");
  ASSERT_EQ(gci.exit_code, 0) << gci.output;
  EXPECT_NEAR(double(nlohmann::json::parse(gci.output)["asymptotic_ratio_eq54"]), 0.979, 0.005);
}

TEST_F(CliFixture, AnalyzeResamplesAnUnevenlySampledSeries) {
  // A series as an adjustable-step solver writes it (the openfoam backend's
  // interFoam domains): Δt wandering between 2 and 3 ms, a gauge channel
  // only. analyze takes every channel, says it resampled, and finds the
  // 0.06 m first harmonic at the summary's 5 rad/s.
  const fs::path run = dir / "uneven";
  fs::create_directories(run);
  std::ofstream csv(run / "series.csv");
  csv << "t_s,eta_01_m\n";
  for (double t = 0; t < 12.0; t += 0.0025 + 0.0005 * std::sin(3.0 * t)) csv << t << "," << 0.06 * std::cos(5.0 * t) << "\n";
  csv.close();
  std::ofstream(run / "summary.json") << R"({"environment": {"omega_e_radps": 5.0}, "numerics": {"analysis_start_s": 2.0}})";
  const auto out = seaprop("analyze " + run.string());
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const auto j = nlohmann::json::parse(out.output.substr(out.output.find('{')));
  const auto& eta = j["channels"]["eta_01"];
  EXPECT_TRUE(eta.contains("resampled_uniform_dt_s")) << eta.dump();
  EXPECT_NEAR(double(eta["harmonics"]["components"][0]["amplitude"]), 0.06, 1e-4) << eta.dump();
}

}  // namespace
}  // namespace seaprop
