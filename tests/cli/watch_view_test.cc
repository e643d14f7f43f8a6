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
  const std::string line = view.plain_line(101.0);
  EXPECT_NE(line.find("thrust=1 torque=2"), std::string::npos) << line;
  EXPECT_EQ(view.render_frame(101.0).find('\033'), std::string::npos);  // no colour unless asked
}

TEST(WatchView, ChartOfARampRisesFromTheLowestToTheFullBlock) {
  const std::deque<double> ramp = {0, 1, 2, 3, 4, 5, 6, 7};
  EXPECT_EQ(cli::render_chart(ramp, 8, 1, true), "▁▂▃▄▅▆▇█\n");
  EXPECT_EQ(cli::render_chart(ramp, 4, 1, false), "  ##\n");
}

}  // namespace
}  // namespace seaprop
