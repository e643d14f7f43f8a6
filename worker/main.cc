// seaprop-worker: leases runs from a seaprop server and runs them.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "engine/common/version.h"
#include "worker/engine_backend.h"
#include "worker/worker.h"

namespace {

std::atomic<bool>* g_shutdown = nullptr;
extern "C" void on_signal(int) {
  if (g_shutdown) g_shutdown->store(true);
}

std::string default_name() {
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  return std::string(host) + "-" + std::to_string(getpid());
}

void add_flags(CLI::App& app, seaprop::worker::WorkerConfig& c) {
  app.add_option("--server", c.server, "server address host:port");
  app.add_option("--token", c.token, "bearer token with role worker (or env SEAPROP_WORKER_TOKEN)");
  app.add_option("--token-file", c.token_file, "file holding the token (first line)");
  app.add_flag("--tls", c.tls, "use TLS to the server");
  app.add_option("--ca-file", c.ca_file, "PEM roots for TLS (or env SEAPROP_CA_FILE); implies --tls");
  app.add_option("--name", c.name, "worker id shown on runs (default hostname-pid)");
  app.add_option("--concurrency", c.concurrency, "runs executed at the same time (1..256)");
  app.add_option("--models", c.models, "models to accept (default: every model a backend runs)")->delimiter(',');
  app.add_option("--batch-samples", c.batch_samples, "send a batch at this many samples");
  app.add_option("--batch-max-ms", c.batch_max_ms, "... or when its oldest sample is this old (ms)");
  app.add_option("--heartbeat-ms", c.heartbeat_ms, "heartbeat period; 0 = the lease's suggestion");
  app.add_option("--checkpoint-interval-s", c.checkpoint_interval_s, "wall seconds between checkpoints");
  app.add_option("--checkpoint-samples", c.checkpoint_samples, "also checkpoint after this many samples (0 = off)");
  app.add_option("--acquire-wait-ms", c.acquire_wait_ms, "long-poll budget per AcquireJob");
  app.add_option("--backoff-initial-ms", c.backoff_initial_ms, "first retry delay when the server is down");
  app.add_option("--backoff-max-ms", c.backoff_max_ms, "retry delay cap");
  app.add_option("--max-in-flight-batches", c.max_in_flight_batches, "unacknowledged batches before the engine waits");
  app.add_option("--max-samples-per-s", c.max_samples_per_s, "throttle the engine (demos, tests); 0 = off");
  app.add_option("--log-level", c.log_level, "trace|debug|info|warn|error");
  app.add_option("--artifact-cache-dir", c.artifact_cache_dir, "fetched hull STLs, by sha256 (default $TMPDIR/seaprop-worker-artifacts)");
  app.add_option("--backends", c.backends, "backends to offer: builtin,openfoam (default: builtin, and openfoam when found)")
      ->delimiter(',');
  app.add_option("--openfoam-dir", c.openfoam_dir, "WM_PROJECT_DIR for the solvers (default: the environment's, else /usr/share/openfoam)");
  app.add_option("--openfoam-max-ranks", c.openfoam_max_ranks, "MPI ranks one openfoam run may use (1..1024)");
  app.add_option("--openfoam-mpirun-args", c.openfoam_mpirun_args, "arguments after mpirun -np N (comma-separated)")
      ->delimiter(',');
  app.add_option("--openfoam-scratch-dir", c.openfoam_scratch_dir, "case directories (default $TMPDIR/seaprop-worker-cases)");
  app.add_flag("--openfoam-keep-cases", c.openfoam_keep_cases, "keep each attempt's case directory");
  app.add_option("--openfoam-plugin", c.openfoam_plugin, "the actuatorDiskPropeller .so (default: the built or installed one)");
  app.add_option("--openfoam-checkpoint-max-bytes", c.openfoam_checkpoint_max_bytes,
                 "restart states up to this size go to the server (keep below its limits.checkpoint_bytes)");
  app.add_option("--openfoam-checkpoint-dir", c.openfoam_checkpoint_dir, "larger ones go to this directory, shared by the workers");
  app.add_option("--run-model-as", c.run_model_as,
                 "served=runs_as, e.g. ad=synthetic: benchmarks/tests of the service only")->delimiter(',');
}

}  // namespace

int main(int argc, char** argv) {
  seaprop::worker::WorkerConfig config;
  CLI::App app{"seaprop-worker: leases runs from a seaprop server, runs the engine and streams the samples"};
  std::string config_path;
  app.add_option("--config", config_path, "YAML config file (deploy/worker.example.yaml); flags override it");
  app.set_version_flag("--version", std::string("seaprop-worker ") + seaprop::engine_version_text());
  // Parse twice: once for --config, then the flags over the file's values.
  add_flags(app, config);
  app.allow_extras(false);
  try {
    app.parse(argc, argv);
    if (!config_path.empty()) {
      const auto loaded = seaprop::worker::load_worker_config_file(config_path, &config);
      if (!loaded.is_ok()) {
        std::cerr << "seaprop-worker: " << loaded.message() << "\n";
        return 2;
      }
      app.parse(argc, argv);
    }
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (config.token.empty() && config.token_file.empty())
    if (const char* env = std::getenv("SEAPROP_WORKER_TOKEN")) config.token = env;
  // The CA as for the CLI (client_config.h): env under flag and file; a CA
  // file turns TLS on.
  if (config.ca_file.empty())
    if (const char* env = std::getenv("SEAPROP_CA_FILE"); env && *env) config.ca_file = env;
  if (!config.ca_file.empty()) config.tls = true;
  if (const auto files = seaprop::worker::load_worker_files(config); !files.is_ok()) {
    std::cerr << "seaprop-worker: " << files.message() << "\n";
    return 2;
  }
  if (config.name.empty()) config.name = default_name();
  if (config.artifact_cache_dir.empty()) {
    const char* tmp = std::getenv("TMPDIR");
    config.artifact_cache_dir = std::string(tmp && *tmp ? tmp : "/tmp") + "/seaprop-worker-artifacts";
  }
  if (const auto valid = seaprop::worker::validate_worker_config(config); !valid.is_ok()) {
    std::cerr << "seaprop-worker: " << valid.message() << "\n";
    return 2;
  }
  spdlog::set_level(spdlog::level::from_str(config.log_level));

  auto offers = seaprop::worker::configure_backends(config);
  if (!offers.is_ok()) {
    std::cerr << "seaprop-worker: " << offers.status().message() << "\n";
    return 2;
  }
  seaprop::worker::Worker worker(config, std::move(*offers));
  g_shutdown = &worker.shutdown_flag();
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  std::atomic<bool> finished{false};
  // Signal handlers only set a flag; this thread does the rest.
  std::thread watcher([&] {
    while (!finished && !worker.shutdown_flag()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (worker.shutdown_flag()) {
      spdlog::info("event=shutdown_requested worker={}", config.name);
      worker.request_shutdown();
    }
  });
  const int code = worker.run();
  finished = true;
  watcher.join();
  return code;
}
