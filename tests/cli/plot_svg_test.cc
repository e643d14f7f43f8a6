// The CLI's SVG plots: axis ticks, one path per line, escaping.
#include <gtest/gtest.h>

#include "cli/plot_svg.h"

namespace seaprop {
namespace {

TEST(PlotSvg, NiceTicksAreRoundStepsCoveringTheRange) {
  EXPECT_EQ(cli::nice_ticks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(cli::nice_ticks(-0.3, 0.3, 3), (std::vector<double>{-0.2, 0, 0.2}));
  EXPECT_TRUE(cli::nice_ticks(1, 1, 5).empty());
}

TEST(PlotSvg, OnePathPerLineEscapedTitlesAndNoDataNote) {
  cli::PlotPanel panel{"thrust <T>", "t [s]", "N", {{"a", {0, 1, 2}, {1, 2, 3}}, {"b", {0, 1}, {3, 1}}}, false};
  cli::PlotPanel empty{"torque", "t [s]", "Nm", {}, false};
  const std::string svg = cli::render_svg({panel, empty}, {});
  std::size_t paths = 0;
  for (std::size_t at = svg.find("<path"); at != std::string::npos; at = svg.find("<path", at + 1)) ++paths;
  EXPECT_EQ(paths, 2u);
  EXPECT_NE(svg.find("thrust &lt;T&gt;"), std::string::npos);
  EXPECT_NE(svg.find("no data"), std::string::npos);
}

}  // namespace
}  // namespace seaprop
