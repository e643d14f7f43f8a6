// The short soak in CI: 24 runs queued at once, 3 workers, one SIGKILLed and
// replaced every 1.5 s, the server SIGKILLed and restarted once half-way.
// Every run must succeed once with its series equal to a local run's bytes.
// The full version (200 runs, 4 workers) is bench/worker_soak_bench.
#include <gtest/gtest.h>

#include <iostream>

#include "tests/integration/soak.h"

namespace seaprop::testing {
namespace {

TEST(Soak, EveryRunSucceedsOnceWithItsLocalSeriesThroughWorkerKillsAndAServerRestart) {
  SoakOptions options;
  options.runs = 24;
  options.workers = 3;
  options.kill_every = std::chrono::milliseconds(1500);
  options.timeout = std::chrono::seconds(240);
  const SoakResult result = run_soak(options);
  std::cout << format_soak_result(options, result);
  EXPECT_EQ(result.succeeded, options.runs);
  EXPECT_EQ(result.not_succeeded, 0);
  EXPECT_EQ(result.series_mismatches, 0);
  EXPECT_EQ(result.server_restarts, 1);
  // The failures were injected where they matter: kills landed on running
  // runs, and those runs were leased again.
  EXPECT_GE(result.worker_kills, 3);
  EXPECT_GE(result.kills_mid_run, 1);
  EXPECT_GE(result.re_leases, 1);
}

}  // namespace
}  // namespace seaprop::testing
