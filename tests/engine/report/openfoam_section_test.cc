// The validation report's openfoam section (engine/report/openfoam_section.h)
// from a below-waves summary: one table row per compared quantity, the
// gauges as notes, clear errors for a summary of another kind.
#include "engine/report/openfoam_section.h"

#include <gtest/gtest.h>

namespace seaprop::report {
namespace {

constexpr const char* kSummary = R"({
  "engine": {"backend": "openfoam", "version": "1.2.3", "solver": "interFoam", "mesh": "coarse", "cells": 137984, "ranks": 2},
  "case": {"name": "dtc-propeller-below-waves"},
  "numerics": {"analysis_start_s": 3.48, "analysis_end_s": 6.3},
  "below_waves": {
    "stream_mps": 0.757,
    "wave": {"encounter_period_s": 0.918},
    "wave_gauges": [{"x_m": 0, "first_harmonic_over_input": 1.006, "period_error": 0.00007}],
    "comparison": {
      "KT_mean": {"openfoam": 0.2899, "builtin": 0.2916, "difference": -0.00583},
      "KT_first_harmonic": {"openfoam": 0.0621, "builtin": 0.0659, "difference": -0.0577}
    },
    "builtin_window_start_s": 1.84
  }
})";

TEST(OpenFoamSection, TabulatesTheComparison) {
  auto s = openfoam_below_waves_section(kSummary, "runs/bw");
  ASSERT_TRUE(s.is_ok()) << s.status().message();
  EXPECT_EQ(s->id, "openfoam-below-waves");
  EXPECT_NE(s->intro.find("137984 cells"), std::string::npos) << s->intro;
  EXPECT_NE(s->intro.find("runs/bw"), std::string::npos);
  EXPECT_NE(s->markdown.find("| KT_mean | 0.2899 | 0.2916 | -0.6 % |"), std::string::npos) << s->markdown;
  EXPECT_NE(s->markdown.find("| KT_first_harmonic | 0.0621 | 0.0659 | -5.8 % |"), std::string::npos) << s->markdown;
  ASSERT_EQ(s->notes.size(), 2u);
  EXPECT_NE(s->notes[0].find("first harmonic 1.006 of H/2"), std::string::npos) << s->notes[0];
}

TEST(OpenFoamSection, RefusesOtherSummaries) {
  auto open_water = openfoam_below_waves_section(R"({"engine": {}, "channels": {}})", "runs/ow");
  ASSERT_FALSE(open_water.is_ok());
  EXPECT_NE(open_water.status().message().find("runs/ow/summary.json: no below_waves.comparison"), std::string::npos);
  EXPECT_FALSE(openfoam_below_waves_section("{ not json", "runs/x").is_ok());
}

}  // namespace
}  // namespace seaprop::report
