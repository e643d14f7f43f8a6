// ShipResponseCache (engine/simulation/ship_response_cache.h): one hull at one
// speed is built once and its responses solved once, whatever else differs
// between the runs; another speed or hull is another entry; the cached
// responses are the uncached model's, to the bit.
#include "engine/simulation/ship_response_cache.h"

#include <gtest/gtest.h>

#include <thread>

#include "engine/seakeeping/case_hull_surface.h"
#include "tests/support/test_cases.h"

namespace seaprop {
namespace {

using testing::load_example;

v1::CaseSpec case3(const std::vector<std::string>& overrides = {}) {
  v1::CaseSpec spec = load_example("dtc_waves_case3.yaml", overrides);
  // The STL path is relative to the examples directory.
  spec.mutable_motions()->mutable_geometry()->mutable_stl()->set_path(std::string(SEAPROP_SOURCE_DIR) + "/examples/" +
                                                                      spec.motions().geometry().stl().path());
  return spec;
}

TEST(ShipResponseCache, OneHullAtOneSpeedIsBuiltOnceAndAnswersAsTheUncachedModel) {
  ShipResponseCache cache;
  const std::vector<double> omegas = {4.0, 6.5};
  // Surge, propeller model and numerics do not enter the seakeeping.
  const v1::CaseSpec fixed = case3({"model.kind=ad"});
  const v1::CaseSpec free = case3({"model.kind=blade", "operation.surge=SURGE_FREE", "numerics.duration_s=160"});
  auto a = cache.model(fixed, {});
  auto b = cache.model(free, {});
  ASSERT_TRUE(a.is_ok() && b.is_ok()) << a.status().message() << b.status().message();
  ASSERT_NE(*a, nullptr);
  ASSERT_NE(*b, nullptr);
  auto ra = (*a)->response(omegas);
  auto rb = (*b)->response(omegas);
  ASSERT_TRUE(ra.is_ok() && rb.is_ok());
  const auto counts = cache.counts();
  EXPECT_EQ(counts.models_built, 1);
  EXPECT_EQ(counts.models_reused, 1);
  EXPECT_EQ(counts.responses_solved, 1);
  EXPECT_EQ(counts.responses_reused, 1);

  auto plain = build_ship_response_model(fixed, {});
  ASSERT_TRUE(plain.is_ok());
  auto rp = (*plain)->response(omegas);
  ASSERT_TRUE(rp.is_ok());
  ASSERT_EQ(rp->size(), rb->size());
  for (std::size_t i = 0; i < rp->size(); ++i) {
    EXPECT_EQ((*rp)[i].heave_per_amplitude, (*rb)[i].heave_per_amplitude) << i;
    EXPECT_EQ((*rp)[i].pitch_per_amplitude, (*rb)[i].pitch_per_amplitude) << i;
    EXPECT_EQ((*rp)[i].added_resistance_n_per_m2, (*rb)[i].added_resistance_n_per_m2) << i;
    EXPECT_EQ((*rp)[i].encounter_frequency_radps, (*rb)[i].encounter_frequency_radps) << i;
  }
  EXPECT_EQ((*plain)->centre_of_gravity_m(), (*b)->centre_of_gravity_m());
  EXPECT_EQ((*plain)->notes(), (*b)->notes());
}

TEST(ShipResponseCache, AnotherSpeedOrHullIsAnotherEntry) {
  ShipResponseCache cache;
  ASSERT_TRUE(cache.model(case3(), {}).is_ok());
  ASSERT_TRUE(cache.model(case3({"operation.speed_mps=1.2"}), {}).is_ok());
  ASSERT_TRUE(cache.model(case3({"hull.mass_kg=680"}), {}).is_ok());
  EXPECT_EQ(cache.counts().models_built, 3);
  EXPECT_EQ(cache.counts().models_reused, 0);
}

TEST(ShipResponseCache, ConcurrentRequestsBuildOnce) {
  ShipResponseCache cache;
  const v1::CaseSpec spec = case3();
  std::vector<std::thread> threads;
  std::vector<bool> ok(4, false);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      auto m = cache.model(spec, {});
      ok[t] = m.is_ok() && *m != nullptr && (*m)->response({5.0}).is_ok();
    });
  for (auto& t : threads) t.join();
  for (int t = 0; t < 4; ++t) EXPECT_TRUE(ok[t]) << t;
  EXPECT_EQ(cache.counts().models_built, 1);
  EXPECT_EQ(cache.counts().models_reused, 3);
  EXPECT_EQ(cache.counts().responses_solved, 1);
}

TEST(ShipResponseCache, HullSurfaceIsReadOncePerGeometryAndNullWithoutOne) {
  ShipResponseCache cache;
  auto a = cache.hull_surface(case3(), {});
  auto b = cache.hull_surface(case3({"operation.surge=SURGE_FREE"}), {});
  ASSERT_TRUE(a.is_ok() && b.is_ok());
  ASSERT_NE(*a, nullptr);
  EXPECT_EQ(a->get(), b->get());
  EXPECT_GT((*a)->keel_mesh.triangle_count(), 1000u);
  auto parametric = cache.hull_surface(load_example("teu14000_sea_state.yaml"), {});
  ASSERT_TRUE(parametric.is_ok());
  EXPECT_EQ(*parametric, nullptr);
}

}  // namespace
}  // namespace seaprop
