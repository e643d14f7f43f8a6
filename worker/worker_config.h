// The worker's settings: a YAML file (deploy/worker.example.yaml) with
// command-line overrides. Every option is documented by `seaprop-worker --help`.
#pragma once

#include <string>
#include <vector>

#include "engine/common/status.h"

namespace seaprop::worker {

struct WorkerConfig {
  std::string server = "127.0.0.1:50051";
  std::string token;                 // role worker
  std::string token_file;            // read when token is empty
  bool tls = false;
  std::string ca_file;
  std::string ca_pem;                // ca_file's content (load_worker_files)
  std::string name;                  // worker id; default hostname-pid
  int concurrency = 1;               // runs executed at the same time
  std::vector<std::string> models;   // empty = every model a backend runs
  int batch_samples = 1000;          // send a batch at this many rows ...
  int batch_max_ms = 200;            // ... or when its oldest row is this old
  int heartbeat_ms = 0;              // 0 = the lease's suggested interval
  double checkpoint_interval_s = 10; // wall time between checkpoints
  long checkpoint_samples = 0;       // also after this many samples (0 = off)
  int acquire_wait_ms = 10000;       // long-poll budget per AcquireJob
  int backoff_initial_ms = 100;      // reconnect backoff while the server is down
  int backoff_max_ms = 5000;
  int max_in_flight_batches = 32;    // unacknowledged batches before the engine waits
  double max_samples_per_s = 0;      // throttle the engine (demos, tests); 0 = off
  // "served=runs_as" pairs, e.g. "ad=synthetic": runs of model `served` are
  // executed by the backend of model `runs_as`. For service benchmarks and
  // tests that must not depend on the engine's speed; never in production.
  std::vector<std::string> run_model_as;
  std::string log_level = "info";
  // Where fetched artifacts (hull STL) are kept, by sha256; default
  // $TMPDIR/seaprop-worker-artifacts (or /tmp/...).
  std::string artifact_cache_dir;

  // Backends offered to the queue: "builtin", "openfoam". Empty: builtin,
  // plus openfoam when OpenFOAM and the plugin are found (said at start-up).
  std::vector<std::string> backends;
  // The openfoam backend (README "Running CFD jobs"):
  std::string openfoam_dir;               // WM_PROJECT_DIR for the solvers; "" = the environment's, else /usr/share/openfoam
  int openfoam_max_ranks = 1;             // MPI ranks one run may use (1..1024)
  std::vector<std::string> openfoam_mpirun_args;  // after `mpirun -np N`, e.g. --hostfile, --bind-to
  std::string openfoam_scratch_dir;       // case directories; default $TMPDIR/seaprop-worker-cases (or /tmp/...)
  bool openfoam_keep_cases = false;       // keep each attempt's case directory (else removed at its end)
  std::string openfoam_plugin;            // the actuatorDiskPropeller .so; "" = the built or installed one
  long openfoam_checkpoint_max_bytes = 15 << 20;  // a run's restart state sent to the server up to this size
  std::string openfoam_checkpoint_dir;    // larger ones go to this directory, shared by the workers ("" = none)
};

// Reads `path` (YAML, keys as the struct's fields); unknown keys and wrong
// types are errors naming the key.
Status load_worker_config_file(const std::string& path, WorkerConfig* config);

// Reads the files the settings name: token_file (when token is empty) into
// token, ca_file into ca_pem. An unreadable or empty file is an error naming
// the option and the path (a worker must not fall back to no token or to the
// system's roots because a file was mistyped).
Status load_worker_files(WorkerConfig& config);

// Checks ranges; the message names the option, the value and the rule.
Status validate_worker_config(const WorkerConfig& config);

// The model whose backend runs a job of `model` (run_model_as, else itself).
std::string effective_model(const WorkerConfig& config, const std::string& model);

// The engine version this worker advertises and every run it takes records:
// engine_version_text(), plus the substitutions when run_model_as is set, so
// that a run computed by a stand-in backend (e.g. synthetic sinusoids for an
// "ad" run) is marked as such in the API, not only in its summary.
std::string advertised_engine_version(const WorkerConfig& config);

}  // namespace seaprop::worker
