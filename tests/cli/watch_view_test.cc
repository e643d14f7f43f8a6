// `seaprop watch`'s view: the ETA and the text charts.
#include <gtest/gtest.h>

#include "cli/watch_view.h"

namespace seaprop {
namespace {

TEST(WatchView, EtaExtrapolatesTheObservedSimulatedTimeRate) {
  cli::WatchView view({});
  view.set_channels({"thrust", "torque"}, {"N", "Nm"});
  view.set_duration(10.0);
  view.set_state("RUNNING", 1);
  view.add_samples(0, {0.0}, {1, 2}, 100.0);
  view.add_samples(1, {2.0}, {1, 2}, 101.0);  // 2 s simulated per wall second
  EXPECT_DOUBLE_EQ(view.eta_s(101.0), 4.0);   // 8 s left at 2 s/s
  EXPECT_EQ(view.next_step(), 2);
  view.set_run(7, "dtc-calm-fn0139 r2", "ad");
  const std::string line = view.plain_line(101.0);
  EXPECT_NE(line.find("thrust=1 torque=2"), std::string::npos) << line;
  EXPECT_EQ(line.find("run=7 case=\"dtc-calm-fn0139 r2\" state=RUNNING"), 0u) << line;
  EXPECT_NE(view.render_frame(101.0).find("case dtc-calm-fn0139 r2"), std::string::npos);
  EXPECT_EQ(view.render_frame(101.0).find('\033'), std::string::npos);  // no colour unless asked
}

TEST(WatchView, TheStoredHistoryArrivingInABurstDoesNotSetTheRate) {
  // Watching a CFD run that has been going for a while: 120 steps to t = 1.2 s
  // stored, then one step of 0.01 s every 2 wall seconds.
  cli::WatchView view({});
  view.set_channels({"thrust"}, {"N"});
  view.set_duration(2.0);
  view.set_state("RUNNING", 1);
  view.set_history_end(1.2);
  std::vector<double> times, values;
  for (int i = 1; i <= 120; ++i) {
    times.push_back(0.01 * i);
    values.push_back(1.0);
  }
  view.add_samples(0, times, values, 500.0);            // the history, at once
  EXPECT_LT(view.eta_s(500.0), 0);                      // no live rate yet
  view.add_samples(120, {1.21}, {1.0}, 502.0);
  view.add_samples(121, {1.22}, {1.0}, 504.0);
  view.add_samples(122, {1.23}, {1.0}, 506.0);
  EXPECT_DOUBLE_EQ(view.seconds_per_step(), 2.0);
  EXPECT_NEAR(view.eta_s(506.0), (2.0 - 1.23) / 0.01 * 2.0, 1e-9);  // 77 steps left at 2 s each
  EXPECT_NE(view.render_frame(506.0).find("2 s/step"), std::string::npos) << view.render_frame(506.0);
}

TEST(WatchView, ChartOfARampRisesFromTheLowestToTheFullBlock) {
  const std::deque<double> ramp = {0, 1, 2, 3, 4, 5, 6, 7};
  EXPECT_EQ(cli::render_chart(ramp, 8, 1, true), "▁▂▃▄▅▆▇█\n");
  EXPECT_EQ(cli::render_chart(ramp, 4, 1, false), "  ##\n");
}

}  // namespace
}  // namespace seaprop
