// A study's verification over the openfoam mesh presets: coarse, medium and
// fine are cell sizes 1, 1/1.5 and 1/1.5² of the coarse one.
#include "server/service/study_verification.h"

#include <gtest/gtest.h>

#include <cmath>

namespace seaprop::server {
namespace {

std::string summary_with_thrust(double thrust) {
  return R"({"channels": {"thrust": {"mean": )" + std::to_string(thrust) + "}}}";
}

TEST(StudyVerification, AMeshPresetSweepIsARefinementStudyWithRatioOnePointFive) {
  // S(h) = 10 + h²: an exactly second-order output, h the relative cell size.
  auto s = [](double h) { return 10.0 + h * h; };
  const std::vector<StudyRunOutcome> runs = {
      {1, "coarse", true, summary_with_thrust(s(1.0))},
      {2, "medium", true, summary_with_thrust(s(1 / 1.5))},
      {3, "fine", true, summary_with_thrust(s(1 / 2.25))},
  };
  EXPECT_TRUE(is_discretisation_field("backend.mesh"));
  const auto verification = study_verification("backend.mesh", runs);
  ASSERT_FALSE(verification.empty());
  const v1::StudyVerification& thrust = verification.front();
  ASSERT_EQ(thrust.metric(), "channels.thrust.mean");
  EXPECT_EQ(thrust.run_ids(0), 3);  // finest first
  EXPECT_EQ(thrust.values(2), "coarse");
  EXPECT_NEAR(thrust.refinement_ratio(), 1.5, 1e-12);
  ASSERT_TRUE(thrust.has_observed_order()) << thrust.note();
  EXPECT_NEAR(thrust.observed_order(), 2.0, 1e-4);  // the summaries' six printed digits
  EXPECT_NEAR(thrust.extrapolated(), 10.0, 1e-4);
}

TEST(StudyVerification, AnUnknownPresetIsLeftOut) {
  const std::vector<StudyRunOutcome> runs = {
      {1, "coarse", true, summary_with_thrust(11)},
      {2, "medium", true, summary_with_thrust(10.5)},
      {3, "huge", true, summary_with_thrust(10.2)},
  };
  EXPECT_TRUE(study_verification("backend.mesh", runs).empty());  // two usable runs: no GCI
}

}  // namespace
}  // namespace seaprop::server
