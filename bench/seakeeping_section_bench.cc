// Cost of the Frank close-fit heave solve for strip theory: 40 DTC sections ×
// 100 frequencies, the budget being well under 2 s on one core in total.
//
// Sections are cut from data/geometry/DTC-scaled.stl.gz
// (1:59.407, T = 0.244 m; as tests/engine/hull/data_geometry_test.cc) at 40
// cosine stations, each resampled to 30 panels equally spaced in arc length;
// 100 frequencies ω = 1…10 rad/s (ω²B/2g up to ≈ 4.4, through the sections'
// irregular frequencies). Prints the wall and CPU time of the best of three
// repetitions (the machine is shared: CPU time is the steadier figure), the
// mesh load and cut, and the 30-panel semicircle solve for comparison.
//
// Build and run:
//   cmake --build build-h1 -j2 --target seakeeping_section_bench && build-h1/bench/seakeeping_section_bench
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "engine/common/constants.h"
#include "engine/hull/hull_mesh.h"
#include "engine/hull/sections.h"
#include "engine/seakeeping/frank_close_fit.h"

namespace {

using namespace seaprop;

constexpr int kPanels = 30;
constexpr int kFrequencies = 100;

// kPanels + 1 points equally spaced in arc length along the cut polyline.
SectionContour resample(const HullSection& section) {
  std::vector<double> s(section.contour.size(), 0.0);
  for (std::size_t k = 1; k < s.size(); ++k) s[k] = s[k - 1] + (section.contour[k] - section.contour[k - 1]).norm();
  SectionContour c;
  std::size_t seg = 1;
  for (int p = 0; p <= kPanels; ++p) {
    const double target = s.back() * p / kPanels;
    while (seg + 1 < s.size() && s[seg] < target) ++seg;
    const double t = (s[seg] > s[seg - 1]) ? (target - s[seg - 1]) / (s[seg] - s[seg - 1]) : 0.0;
    const Eigen::Vector2d q =
        section.contour[seg - 1] + std::clamp(t, 0.0, 1.0) * (section.contour[seg] - section.contour[seg - 1]);
    c.points.push_back({q.x(), std::min(q.y(), 0.0)});
  }
  c.points.front().y_m = 0.0;
  c.points.back().z_m = 0.0;
  return c;
}

struct Timing {
  double wall_ms = 0.0, cpu_ms = 0.0;
};

template <typename F>
Timing best_of_three(F&& work) {
  Timing best{1e300, 1e300};
  for (int rep = 0; rep < 3; ++rep) {
    const std::clock_t c0 = std::clock();
    const auto t0 = std::chrono::steady_clock::now();
    work();
    const auto t1 = std::chrono::steady_clock::now();
    best.wall_ms = std::min(best.wall_ms, std::chrono::duration<double, std::milli>(t1 - t0).count());
    best.cpu_ms = std::min(best.cpu_ms, 1e3 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
  }
  return best;
}

}  // namespace

int main() {
  const auto t0 = std::chrono::steady_clock::now();
  Result<HullSurface> hull = load_hull_surface(std::string(SEAPROP_DATA_DIR) + "/geometry/DTC-scaled.stl.gz");
  if (!hull.is_ok()) {
    std::fprintf(stderr, "%s\n", hull.status().message().c_str());
    return 1;
  }
  const WaterlinePlacement placement{5.976, {0.244, 0.244}};
  Result<HullSections> cut = cut_sections(to_waterline_frame(hull->mesh, placement), {.stations = 40});
  const auto t1 = std::chrono::steady_clock::now();
  if (!cut.is_ok()) {
    std::fprintf(stderr, "%s\n", cut.status().message().c_str());
    return 1;
  }
  std::vector<SectionContour> contours;
  for (const HullSection& section : cut->sections) {
    if (section.pierces_waterline && section.beam_m > 0.0 && section.contour.size() >= 2)
      contours.push_back(resample(section));
  }
  std::printf("DTC 1:59.407, T = 0.244 m: %zu of %zu sections pierce the waterline; load + cut %.1f ms wall\n",
              contours.size(), cut->sections.size(), std::chrono::duration<double, std::milli>(t1 - t0).count());

  int solves = 0, suppressed = 0, suspected = 0, failed = 0, lid_panels = 0;
  double sink = 0.0;
  const Timing all = best_of_three([&] {
    solves = suppressed = suspected = failed = lid_panels = 0;
    for (const SectionContour& contour : contours) {
      Result<FrankCloseFit> fit = FrankCloseFit::create(contour, {});
      if (!fit.is_ok()) {
        ++failed;
        continue;
      }
      lid_panels += fit->lid_panel_count();
      for (int k = 0; k < kFrequencies; ++k) {
        const Result<SectionHeaveCoefficients> c = fit->heave(1.0 + 9.0 * k / (kFrequencies - 1));
        if (!c.is_ok()) {
          ++failed;
          continue;
        }
        ++solves;
        sink += c->added_mass_kgpm;
        suppressed += c->irregular_frequency_suppressed;
        suspected += c->irregular_frequency_suspected;
      }
    }
  });
  std::printf("%zu sections x %d frequencies, %d panels + %.1f lid panels on average: %d solves (%d failed)\n",
              contours.size(), kFrequencies, kPanels, contours.empty() ? 0.0 : double(lid_panels) / contours.size(),
              solves, failed);
  std::printf("  total (create + solves) %.1f ms wall, %.1f ms CPU; per solve %.4f ms wall, %.4f ms CPU\n", all.wall_ms,
              all.cpu_ms, all.wall_ms / std::max(solves, 1), all.cpu_ms / std::max(solves, 1));
  std::printf("  irregular frequency suppressed by the lid in %d solves, still suspected in %d\n", suppressed,
              suspected);

  SectionContour semicircle;
  for (int k = 0; k <= kPanels; ++k) {
    const double t = 0.5 * kPi * k / kPanels;
    semicircle.points.push_back({std::sin(t), -std::cos(t)});
  }
  semicircle.points.back().z_m = 0.0;
  for (bool lid : {true, false}) {
    FrankCloseFitOptions options;
    options.remove_irregular_frequencies = lid;
    const Result<FrankCloseFit> fit = FrankCloseFit::create(semicircle, options);
    const Timing t = best_of_three([&] {
      for (int k = 0; k < 1000; ++k) sink += fit->heave(0.5 + 0.004 * k)->added_mass_kgpm;
    });
    std::printf("semicircle, %d panels %s: %.4f ms wall, %.4f ms CPU per solve\n", kPanels,
                lid ? "+ lid (default)" : "without lid", t.wall_ms / 1000, t.cpu_ms / 1000);
  }
  return sink > 0.0 ? 0 : 1;
}
