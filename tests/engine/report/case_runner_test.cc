// The report's case runner (engine/report/case_runner.h): runs on a thread
// pool sharing one ShipResponseCache give the same bytes as the same runs one
// after the other, each computing its own strip theory. The report's numbers
// must not depend on how it was scheduled.
#include "engine/report/case_runner.h"

#include <gtest/gtest.h>

#include <cstring>

namespace seaprop::report {
namespace {

// Short runs of the report's kinds: DTC waves with strip-theory motions (both
// models, surge fixed and free), calm water, and the TEU sea state (200
// components, parametric hull).
std::vector<CaseRunRequest> requests() {
  const std::string dir = std::string(SEAPROP_SOURCE_DIR) + "/examples";
  struct Plan {
    const char* label;
    const char* file;
    std::vector<std::string> overrides;
  };
  const std::vector<Plan> plans = {
      {"case3 fixed ad", "dtc_waves_case3.yaml", {"model.kind=ad", "numerics.duration_s=9"}},
      {"case3 fixed blade", "dtc_waves_case3.yaml", {"model.kind=blade", "numerics.duration_s=7"}},
      {"case3 free ad",
       "dtc_waves_case3.yaml",
       {"model.kind=ad", "operation.surge=SURGE_FREE", "numerics.duration_s=12", "numerics.analysis_start_s=8"}},
      {"case1 fixed ad", "dtc_waves_case1.yaml", {"model.kind=ad", "numerics.duration_s=9"}},
      {"calm ad", "dtc_calm.yaml", {"model.kind=ad"}},
      {"sea state ad",
       "teu14000_sea_state.yaml",
       {"model.kind=ad", "numerics.duration_s=100", "numerics.analysis_start_s=90"}},
  };
  std::vector<CaseRunRequest> out;
  for (const auto& p : plans) {
    auto spec = load_example_case(dir, p.file, p.overrides);
    EXPECT_TRUE(spec.is_ok()) << p.label << ": " << spec.status().message();
    if (!spec.is_ok()) continue;
    spec->mutable_numerics()->clear_output_rate_hz();  // every step, as the report's wave runs
    out.push_back({p.label, *spec, {"thrust", "torque", "speed", "heave", "pitch"}});
  }
  return out;
}

bool same_bytes(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), 8 * a.size()) == 0);
}

TEST(CaseRunner, PoolWithSharedSeakeepingGivesTheSerialRunsBytes) {
  const auto plan = requests();
  ASSERT_EQ(plan.size(), 6u);
  auto serial = run_cases(plan, 1, /*share_seakeeping=*/false);
  ASSERT_TRUE(serial.is_ok()) << serial.status().message();
  auto pooled = run_cases(plan, 3, /*share_seakeeping=*/true);
  ASSERT_TRUE(pooled.is_ok()) << pooled.status().message();
  ASSERT_EQ(serial->size(), pooled->size());
  for (std::size_t i = 0; i < serial->size(); ++i) {
    const CaseRunResult& a = (*serial)[i];
    const CaseRunResult& b = (*pooled)[i];
    EXPECT_EQ(a.label, b.label);
    // dump() prints every double in its shortest round-trip form: equal text, equal bits.
    EXPECT_EQ(a.summary.dump(), b.summary.dump()) << a.label;
    EXPECT_FALSE(a.series.times_s.empty()) << a.label;
    EXPECT_TRUE(same_bytes(a.series.times_s, b.series.times_s)) << a.label;
    EXPECT_TRUE(same_bytes(a.series.values, b.series.values)) << a.label;
    EXPECT_GT(b.cpu_seconds, 0) << a.label;
  }
}

}  // namespace
}  // namespace seaprop::report
