// The plugin's header-only open-water table and Goldstein weights
// (openfoam/common/seapropPropellerCurves.H) give the built-in engine's
// values: same PCHIP, same linear continuation, same validation verdicts,
// same Eqs. 41-43. Compiled against the engine's own sources, so a change on
// either side that breaks the equality fails here.
#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/propeller/goldstein_distribution.h"
#include "engine/propeller/open_water_table.h"
#include "seapropPropellerCurves.H"

namespace {

int failures = 0;

void expect_equal(double engine, double plugin, const char* what, double at) {
  // Same operations in the same order: equal to the last bit but for the
  // compiler's freedom in contracting a*b+c (1 ulp-level).
  if (std::abs(engine - plugin) > 1e-14 * std::max(1.0, std::abs(engine))) {
    std::printf("FAIL %s at %g: engine %.17g plugin %.17g\n", what, at, engine, plugin);
    ++failures;
  }
}

}  // namespace

int main() {
  // The open-water case's table (openfoam/cases/open_water), B4-70-like.
  const std::vector<double> j{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  const std::vector<double> kt{0.45, 0.42, 0.385, 0.345, 0.30, 0.255, 0.205, 0.155, 0.10, 0.045, -0.01};
  const std::vector<double> kq{0.060, 0.0565, 0.0525, 0.048, 0.043, 0.0375, 0.0315, 0.025, 0.018, 0.0105, 0.0025};
  for (auto policy : {seaprop::OpenWaterTable::OutOfRange::kError, seaprop::OpenWaterTable::OutOfRange::kLinear}) {
    auto engine = seaprop::OpenWaterTable::create(j, kt, kq, policy);
    if (!engine.is_ok()) {
      std::printf("FAIL engine table: %s\n", engine.status().message().c_str());
      return 1;
    }
    const auto plugin_policy = policy == seaprop::OpenWaterTable::OutOfRange::kError
                                   ? seaprop::curves::OpenWaterTable::error
                                   : seaprop::curves::OpenWaterTable::linear;
    const seaprop::curves::OpenWaterTable plugin(j, kt, kq, plugin_policy);
    for (double x = -0.2; x <= 1.2; x += 0.0137) {
      auto e = (*engine)->at(x);
      if (e.is_ok() != plugin.inRange(x)) {
        std::printf("FAIL range verdict at J = %g\n", x);
        ++failures;
        continue;
      }
      if (!e.is_ok()) continue;
      const auto p = plugin.at(x);
      expect_equal(e->kt, p.kt, "KT", x);
      expect_equal(e->kq, p.kq, "KQ", x);
    }
  }

  // Validation verdicts agree on bad tables.
  const std::vector<std::vector<double>> bad_j{{0.0, 0.1, 0.1, 0.3}, {-0.1, 0.1, 0.2, 0.3}, {0.0, 0.1, 0.2}};
  for (const auto& bj : bad_j) {
    const std::vector<double> bkt(bj.size(), 0.3), bkq(bj.size(), 0.04);
    const bool engine_ok =
        seaprop::OpenWaterTable::create(bj, bkt, bkq, seaprop::OpenWaterTable::OutOfRange::kError).is_ok();
    const bool plugin_ok = seaprop::curves::OpenWaterTable::validate(bj, bkt, bkq).empty();
    if (engine_ok != plugin_ok) {
      std::printf("FAIL validation verdict differs\n");
      ++failures;
    }
  }

  for (double r = 0.0; r <= 0.08; r += 0.00091) {
    const auto e = seaprop::goldstein_weights(r, 0.07, 0.014);
    const auto p = seaprop::curves::goldsteinWeights(r, 0.07, 0.014);
    expect_equal(e.axial, p.axial, "Goldstein axial", r);
    expect_equal(e.tangential, p.tangential, "Goldstein tangential", r);
  }

  std::printf("%d passed, %d failed\n", failures == 0 ? 1 : 0, failures == 0 ? 0 : 1);
  return failures == 0 ? 0 : 1;
}
