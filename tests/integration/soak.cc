#include "tests/integration/soak.h"

#include <csignal>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "tests/integration/service_harness.h"

namespace seaprop::testing {
namespace {

using Clock = std::chrono::steady_clock;

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

std::string speed_override(double speed_mps) {
  std::ostringstream s;
  s << "operation.speed_mps=" << speed_mps;
  return s.str();
}

bool is_final(v1::RunState state) {
  return state == v1::SUCCEEDED || state == v1::FAILED || state == v1::CANCELLED;
}

// The soak's workers: started with the same flags, replaced when killed.
class WorkerPool {
 public:
  WorkerPool(ServiceHarness& service, const SoakOptions& options) : service_(service) {
    args_ = {"--checkpoint-samples", std::to_string(options.checkpoint_samples)};
    if (options.max_samples_per_s > 0)
      args_.insert(args_.end(), {"--max-samples-per-s", std::to_string(options.max_samples_per_s)});
    for (int w = 0; w < options.workers; ++w) live_.push_back(start());
  }
  // SIGKILLs the next worker in turn and starts a new one in its place;
  // returns whether the killed worker held a lease (a lease taken and not
  // yet ended in its log).
  bool kill_and_replace() {
    const std::size_t slot = next_victim_++ % live_.size();
    const std::size_t victim = live_[slot];
    const std::string log = service_.worker_log(names_[victim]);
    const bool mid_run = count_of(log, "event=leased") > count_of(log, "event=job_end");
    service_.worker(victim).signal(SIGKILL);
    service_.worker(victim).wait();
    live_[slot] = start();
    return mid_run;
  }
  int resumes() const {
    int n = 0;
    for (const std::string& name : names_) n += static_cast<int>(count_of(service_.worker_log(name), "event=resumed"));
    return n;
  }

 private:
  std::size_t start() {
    names_.push_back("w" + std::to_string(names_.size()));
    return service_.start_worker(names_.back(), args_);
  }
  ServiceHarness& service_;
  std::vector<std::string> args_;
  std::vector<std::size_t> live_;
  std::vector<std::string> names_;
  std::size_t next_victim_ = 0;
};

// Polls until every run is final (or the timeout), killing a worker every
// kill_every and the server once half of the runs are done.
void inject_failures_until_done(ServiceHarness& service, WorkerPool& workers, const SoakOptions& options,
                                const std::vector<std::int64_t>& run_ids, SoakResult& result) {
  const Clock::time_point start = Clock::now();
  std::set<std::int64_t> pending(run_ids.begin(), run_ids.end());
  Clock::time_point next_kill = start + options.kill_every;
  bool restarted = !options.restart_server;
  while (!pending.empty() && Clock::now() - start < options.timeout) {
    for (auto it = pending.begin(); it != pending.end();) {
      it = is_final(service.get_run(*it).state()) ? pending.erase(it) : std::next(it);
    }
    if (!restarted && options.runs - static_cast<int>(pending.size()) >= options.runs / 2) {
      service.kill_server(SIGKILL);
      service.start_server();
      ++result.server_restarts;
      restarted = true;
    }
    if (!pending.empty() && Clock::now() >= next_kill) {
      if (workers.kill_and_replace()) ++result.kills_mid_run;
      ++result.worker_kills;
      next_kill = Clock::now() + options.kill_every;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace

SoakResult run_soak(const SoakOptions& options) {
  SoakResult result;
  result.runs = options.runs;
  // Kills every few seconds hit some run more than the default 3 times; the
  // soak is about losing nothing, so each run may take up to 10 attempts.
  ServiceHarness service(ServerFlags{1500, 250, 100, {"--max-attempts", "10"}});
  const std::string case_path = source_path("examples/propeller_open_water.yaml");
  const std::string duration = "numerics.duration_s=" + std::to_string(options.duration_s);

  // The reference: one local run per speed, from the same CLI binary.
  std::vector<std::string> local_series;
  for (std::size_t i = 0; i < options.speeds_mps.size(); ++i) {
    const std::string dir = service.dir() + "/local-" + std::to_string(i);
    std::system(("mkdir -p '" + dir + "'").c_str());
    local_series.push_back(
        run_locally(case_path, dir, {duration, speed_override(options.speeds_mps[i])}).series_csv);
    if (local_series.back().empty()) throw std::runtime_error("the local reference run failed in " + dir);
  }

  const std::int64_t case_id = service.create_case(case_path);
  WorkerPool workers(service, options);
  const Clock::time_point start = Clock::now();
  std::vector<std::int64_t> run_ids;
  for (int r = 0; r < options.runs; ++r) {
    const double speed = options.speeds_mps[static_cast<std::size_t>(r) % options.speeds_mps.size()];
    run_ids.push_back(service.submit(case_id, {duration, speed_override(speed)}));
  }
  inject_failures_until_done(service, workers, options, run_ids, result);
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  result.runs_per_min = result.wall_s > 0 ? options.runs * 60.0 / result.wall_s : 0;

  for (std::size_t r = 0; r < run_ids.size(); ++r) {
    const std::int64_t id = run_ids[r];
    const v1::Run run = service.get_run(id);
    result.re_leases += std::max(0, run.attempt() - 1);
    result.most_attempts = std::max(result.most_attempts, run.attempt());
    result.stored_steps += run.stored_steps();
    if (run.state() != v1::SUCCEEDED) {
      ++result.not_succeeded;
      result.problems.push_back("run " + std::to_string(id) + ": state " + v1::RunState_Name(run.state()) + " " +
                                run.error());
      continue;
    }
    ++result.succeeded;
    std::string csv, err;
    if (service.run_cli({"series", std::to_string(id)}, &csv, &err) != 0 ||
        csv != local_series[r % local_series.size()]) {
      ++result.series_mismatches;
      result.problems.push_back("run " + std::to_string(id) + ": series differs from the local run (" +
                                std::to_string(run.stored_steps()) + " steps stored) " + err);
    }
  }
  result.resumes = workers.resumes();
  return result;
}

std::string format_soak_result(const SoakOptions& options, const SoakResult& r) {
  std::ostringstream s;
  s << "runs " << r.runs << " (workers " << options.workers << ", a worker SIGKILLed every "
    << options.kill_every.count() << " ms, engine throttled to " << options.max_samples_per_s << " samples/s)\n"
    << "wall_s " << r.wall_s << "\n"
    << "runs_per_min " << r.runs_per_min << "\n"
    << "succeeded " << r.succeeded << "\n"
    << "runs_lost " << r.not_succeeded << "\n"
    << "series_mismatches (duplicate or missing steps) " << r.series_mismatches << "\n"
    << "worker_kills " << r.worker_kills << " (mid-run " << r.kills_mid_run << ")\n"
    << "server_restarts " << r.server_restarts << " (SIGKILL)\n"
    << "re_leases " << r.re_leases << " (most attempts of one run " << r.most_attempts << ")\n"
    << "resumes_from_checkpoint " << r.resumes << "\n"
    << "stored_steps " << r.stored_steps << "\n";
  for (const std::string& p : r.problems) s << "problem: " << p << "\n";
  return s.str();
}

}  // namespace seaprop::testing
