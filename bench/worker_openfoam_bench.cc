// The openfoam backend through the service (issue 13), with real processes
// on loopback: a seaprop-worker runs the open-water example
// (examples/propeller_open_water.yaml, coarse mesh, serial pimpleFoam) while
// this process
//   - tails the plugin's per-step file every 2 ms and notes when each step's
//     row appears in it (the solver step "written"), and
//   - watches the run through the client library and notes when each step
//     arrives;
// latency = arrival − appearance per step (median, p99, max; target p99 <
// 1 s). And the worker's CPU overhead: its own user + system CPU over its
// reaped children's (blockMesh, pimpleFoam) during the run (target < 2 %).
// Skipped (exit 0 with a message) when OpenFOAM is not installed.
// Usage: worker_openfoam_bench [DURATION_S]   (simulated seconds, default 2)
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "tests/integration/service_harness.h"

namespace seaprop::testing {
namespace {

namespace fs = std::filesystem;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// CPU seconds of a process: its own (utime + stime) and its reaped children's (cutime + cstime).
std::pair<double, double> cpu_s(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));  // after "pid (comm) "
  std::string field;
  double own = 0, children = 0;
  for (int i = 3; i <= 17 && fields >> field; ++i) {
    if (i == 14 || i == 15) own += std::stod(field);
    if (i == 16 || i == 17) children += std::stod(field);
  }
  const double tick = double(sysconf(_SC_CLK_TCK));
  return {own / tick, children / tick};
}

bool on_path(const std::string& program) {
  return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

// Appearance time of each complete data row of a growing file, by row index.
class RowWatcher {
 public:
  explicit RowWatcher(fs::path directory) : directory_(std::move(directory)), thread_([this] { loop(); }) {}
  ~RowWatcher() {
    stop_ = true;
    thread_.join();
  }
  std::vector<double> appeared() {
    std::lock_guard lock(mutex_);
    return appeared_;
  }

 private:
  void loop() {
    std::streamoff offset = 0;
    std::string pending;
    while (!stop_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      const fs::path file = directory_ / "postProcessing" / "propeller" / "0" / "actuatorDiskPropeller.dat";
      std::ifstream in(file, std::ios::binary);
      if (!in) continue;
      in.seekg(offset);
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      offset += static_cast<std::streamoff>(text.size());
      pending += text;
      const double t = now_s();
      for (std::size_t nl; (nl = pending.find('\n')) != std::string::npos; pending.erase(0, nl + 1)) {
        const std::string line = pending.substr(0, nl);
        if (line.empty() || line[0] == '#') continue;
        const double time = std::strtod(line.c_str(), nullptr);
        std::lock_guard lock(mutex_);
        if (!times_.empty() && time <= times_.back()) continue;  // a step rewritten: its first appearance counts
        times_.push_back(time);
        appeared_.push_back(t);
      }
    }
  }

  fs::path directory_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::vector<double> times_, appeared_;
  std::thread thread_;
};

int run(double duration_s) {
  if (!on_path("pimpleFoam") || !on_path("blockMesh")) {
    std::printf("worker_openfoam_bench: skipped: OpenFOAM is not installed\n");
    return 0;
  }
  ServiceHarness service(ServerFlags{30000, 1000, 500, {}});
  const std::string scratch = service.dir() + "/scratch";
  service.start_worker("cfd", {"--backends", "builtin,openfoam", "--openfoam-scratch-dir", scratch,
                               "--openfoam-keep-cases", "--log-level", "warn"});
  const std::int64_t case_id = service.create_case(source_path("examples/propeller_open_water.yaml"));
  v1::SubmitRunRequest request;
  request.set_case_id(case_id);
  request.add_overrides("numerics.duration_s=" + std::to_string(duration_s));
  request.mutable_backend()->set_name("openfoam");
  v1::Run run;
  if (auto status = service.client().submit_run(request, &run); !status.ok()) {
    std::fprintf(stderr, "worker_openfoam_bench: submit: %s\n", status.error_message().c_str());
    return 1;
  }
  const auto cpu_before = cpu_s(service.worker(0).pid());
  RowWatcher rows(scratch + "/run-" + std::to_string(run.id()) + "-attempt-1");
  std::map<std::int64_t, double> arrived;
  client::SeapropClient watcher(service.client_config(service.user_token()));
  client::WatchHandler handler;
  handler.on_samples = [&](const v1::SampleBatch& b) {
    const double t = now_s();
    for (int i = 0; i < b.times_s_size(); ++i) arrived.emplace(b.first_step() + i, t);
    return true;
  };
  v1::Run final_run;
  (void)watcher.watch_run(run.id(), 0, handler, &final_run);
  const v1::Run done = service.wait_final(run.id(), std::chrono::seconds(1200));
  const auto cpu_after = cpu_s(service.worker(0).pid());
  const std::vector<double> appeared = rows.appeared();
  std::vector<double> latency;
  for (const auto& [step, t] : arrived)
    if (step < static_cast<std::int64_t>(appeared.size())) latency.push_back(t - appeared[step]);
  std::sort(latency.begin(), latency.end());
  if (latency.empty() || done.state() != v1::SUCCEEDED) {
    std::printf("worker_openfoam_bench: the run ended %s with %zu steps seen\n", v1::RunState_Name(done.state()).c_str(),
                latency.size());
    return 1;
  }
  auto pct = [&](double p) { return 1e3 * latency[std::min(latency.size() - 1, std::size_t(p * double(latency.size())))]; };
  const double worker_cpu = cpu_after.first - cpu_before.first, solver_cpu = cpu_after.second - cpu_before.second;
  std::printf("latency (step row written to the plugin file -> watcher): %zu steps: p50 %.0f ms, p99 %.0f ms, "
              "max %.0f ms\n", latency.size(), pct(0.5), pct(0.99), 1e3 * latency.back());
  std::printf("worker CPU %.2f s over the solver's (blockMesh + pimpleFoam) %.2f s = %.2f %%\n", worker_cpu, solver_cpu,
              100 * worker_cpu / solver_cpu);
  return 0;
}

}  // namespace
}  // namespace seaprop::testing

int main(int argc, char** argv) { return seaprop::testing::run(argc > 1 ? std::atof(argv[1]) : 2.0); }
