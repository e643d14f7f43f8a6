// The soak with failures injected: 200 short runs queued at once, 4 workers,
// one SIGKILLed and replaced every 3 s, the server SIGKILLed and restarted
// once half-way (tests/integration/soak.h). Prints runs/min and the failure
// figures; exits 1 when a run was lost or a series differs from its local run.
//
//   build/bench/worker_soak_bench [RUNS] [WORKERS] [KILL_EVERY_MS]
#include <iostream>
#include <string>

#include "tests/integration/soak.h"

int main(int argc, char** argv) {
  seaprop::testing::SoakOptions options;
  if (argc > 1) options.runs = std::stoi(argv[1]);
  if (argc > 2) options.workers = std::stoi(argv[2]);
  if (argc > 3) options.kill_every = std::chrono::milliseconds(std::stoi(argv[3]));
  const auto result = seaprop::testing::run_soak(options);
  std::cout << seaprop::testing::format_soak_result(options, result);
  return result.not_succeeded == 0 && result.series_mismatches == 0 ? 0 : 1;
}
