// A soak of the service with failures injected (issue: hardening for CFD
// campaigns): many short runs queued at once, several workers, a worker
// killed with SIGKILL at a fixed interval and replaced, and the server killed
// and restarted once half-way. At the end every run must have SUCCEEDED and
// its stored series must equal a local `seaprop run` of the same case to the
// byte (so no step is missing or stored twice).
//
// Shared by the CI test (soak_test.cc, a short version) and the benchmark
// (bench/worker_soak_bench.cc, 200 runs).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace seaprop::testing {

struct SoakOptions {
  int runs = 200;
  int workers = 4;
  // A worker is killed (SIGKILL) and a new one started this often.
  std::chrono::milliseconds kill_every{3000};
  // Kill the server (SIGKILL) and restart it once half of the runs are done.
  bool restart_server = true;
  // Each run's engine is throttled to this rate so that runs last long
  // enough for kills to land mid-run (0 = unthrottled).
  double max_samples_per_s = 250;
  // The worker checkpoints after this many samples, so a re-leased run
  // resumes instead of starting over.
  int checkpoint_samples = 50;
  // Runs cycle through these ship speeds (operation.speed_mps), each compared
  // with its own local run.
  std::vector<double> speeds_mps = {0.805, 0.87, 0.93, 0.966};
  double duration_s = 20;  // numerics.duration_s of each run
  std::chrono::seconds timeout{600};
};

struct SoakResult {
  int runs = 0;
  int succeeded = 0;
  int not_succeeded = 0;       // FAILED, CANCELLED or not final at the timeout
  int series_mismatches = 0;   // stored series != the local run's bytes
  int worker_kills = 0;
  int kills_mid_run = 0;       // kills of a worker that held a lease
  int server_restarts = 0;
  int re_leases = 0;           // sum over runs of (attempt - 1)
  int most_attempts = 0;       // the largest attempt count of one run
  int resumes = 0;             // "event=resumed" in the workers' logs
  std::int64_t stored_steps = 0;
  double wall_s = 0;
  double runs_per_min = 0;
  std::vector<std::string> problems;  // one line per run that went wrong
};

SoakResult run_soak(const SoakOptions& options);

// The figures as "name value" lines.
std::string format_soak_result(const SoakOptions& options, const SoakResult& result);

}  // namespace seaprop::testing
