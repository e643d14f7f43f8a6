// SIGTERM timings: the server with a worker streaming and 10 watchers open
// (SIGTERM → process exit), the server with only an idle worker (its
// AcquireJob long-poll waiting the worker's default 10 s for a job), and the
// worker mid-run (SIGTERM → its run back in the queue, the lease released
// with a checkpoint). Targets: server < 1 s, worker < 2 s. Each is measured
// ROUNDS times on one service.
//
//   build/bench/worker_shutdown_bench [ROUNDS]
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "tests/integration/service_harness.h"

using namespace seaprop::testing;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

void print(const char* what, std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  std::printf("%s: median %.0f ms, max %.0f ms (%zu rounds)\n", what, ms[ms.size() / 2], ms.back(), ms.size());
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::stoi(argv[1]) : 5;
  ServiceHarness service(ServerFlags{60000, 250, 100, {}});  // no lease expires during the bench
  const std::int64_t case_id = service.create_case(source_path("examples/dtc_calm.yaml"));
  std::vector<double> server_ms, idle_server_ms, worker_ms;
  for (int r = 0; r < rounds; ++r) {
    const std::size_t worker = service.start_worker("w" + std::to_string(r), {"--max-samples-per-s", "100"});
    // 60 s simulated (~1 100 steps at 100 samples/s: 11 s): still running at both SIGTERMs.
    const std::int64_t run_id = service.submit(case_id, {"numerics.duration_s=60"});
    if (!wait_until([&] { return service.get_run(run_id).stored_steps() >= 50; }, std::chrono::seconds(30))) {
      std::fprintf(stderr, "run %lld did not start\n", static_cast<long long>(run_id));
      return 1;
    }
    std::vector<std::unique_ptr<RunWatcher>> watchers;
    for (int w = 0; w < 10; ++w) watchers.push_back(std::make_unique<RunWatcher>(service, run_id));
    wait_until([&] { return watchers.back()->steps_seen() >= 50; }, std::chrono::seconds(10));

    const Clock::time_point term = Clock::now();
    if (service.kill_server(SIGTERM) != 0) std::fprintf(stderr, "server exit status not 0\n");
    server_ms.push_back(ms_since(term));
    service.start_server();

    // The worker streams again (it found the restarted server) before its
    // own SIGTERM: this times its shutdown, not its reconnect.
    const std::int64_t at_restart = service.get_run(run_id).stored_steps();
    wait_until([&] { return service.get_run(run_id).stored_steps() >= at_restart + 50; }, std::chrono::seconds(30));
    const Clock::time_point worker_term = Clock::now();
    service.worker(worker).signal(SIGTERM);
    wait_until([&] { return service.get_run(run_id).state() == seaprop::v1::QUEUED; }, std::chrono::seconds(10));
    worker_ms.push_back(ms_since(worker_term));
    service.worker(worker).wait();
    // Let the run finish so that the next round's worker starts on a new one.
    // The finisher long-polls as a deployed worker does (the harness's 500 ms
    // would hide a server that waits for the poll to end).
    const std::size_t finisher = service.start_worker("f" + std::to_string(r), {"--acquire-wait-ms", "10000"});
    service.wait_final(run_id, std::chrono::seconds(60));
    for (auto& w : watchers) w->join();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the finisher is back in AcquireJob
    const Clock::time_point idle_term = Clock::now();
    if (service.kill_server(SIGTERM) != 0) std::fprintf(stderr, "server exit status not 0\n");
    idle_server_ms.push_back(ms_since(idle_term));
    service.start_server();
    service.worker(finisher).signal(SIGTERM);
    service.worker(finisher).wait();
  }
  print("server SIGTERM -> exit (worker streaming, 10 watchers)", server_ms);
  print("server SIGTERM -> exit (one idle worker in its 10 s AcquireJob long-poll)", idle_server_ms);
  print("worker SIGTERM -> lease released (run QUEUED)", worker_ms);
  return 0;
}
