// EngineBackend: what the worker runs a job with.
//
// A backend instance is one run attempt of one case: it produces the run's
// output samples in step order, can serialise its state (checkpoint) and
// continue from it (restore), and gives the run summary at the end. The
// worker does not care which engine computes the samples: backends are
// classes behind this interface, created by name from the
// EngineBackendRegistry, like OpenFOAM's run-time selectable models. The
// built-in engine is "builtin" (seaprop::Simulation, models "ad" and
// "blade"); an OpenFOAM backend is one more registered class.
//
// Usage:
//   auto backend = EngineBackendRegistry::create({"builtin", "ad", spec});
//   if (!backend.is_ok()) { ... fail the job with backend.status() ... }
//   while (!(*backend)->finished()) (*backend)->advance(256, sink);
//
// Not thread-safe: one thread drives an instance.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/common/status.h"
#include "engine/common/sample_sink.h"
#include "seaprop/v1/case.pb.h"
#include "seaprop/v1/worker_service.pb.h"

namespace seaprop::worker {

// One run attempt to execute: which backend, the model, the resolved case
// and, for backends that use them, the mesh preset and ranks.
struct BackendJob {
  std::string backend = "builtin";  // "builtin", "openfoam", ...
  std::string model;                // "ad", "blade"
  v1::CaseSpec spec;
  std::string mesh;                 // openfoam: "coarse", "medium", "fine"
  int ranks = 1;
  std::int64_t run_id = 0;          // for names of scratch files and logs
  int attempt = 0;
};

class EngineBackend {
 public:
  virtual ~EngineBackend() = default;

  virtual const std::vector<ChannelInfo>& channels() const = 0;
  virtual double duration_s() const = 0;           // simulated time of the whole run
  virtual double time_s() const = 0;               // simulated time reached
  virtual std::int64_t next_output_step() const = 0;
  virtual std::int64_t total_output_steps() const = 0;
  virtual bool finished() const = 0;

  // Produces up to `max_samples` samples as one batch into `sink`. A non-OK
  // status ends the run as FAILED with that message.
  virtual Status advance(std::size_t max_samples, SampleSink& sink) = 0;

  // Ends the attempt early (cancel, shutdown, a lost lease) before the run
  // finished: a backend driving an external solver has it write its state
  // and stops it here, so that nothing is left running when this returns.
  // True when rows the solver produced before it stopped are still to be
  // taken with advance() (until it gives none). The built-in engines have
  // nothing to stop.
  virtual bool stop() { return false; }

  // Opaque state at next_output_step(); restore() continues bit-identically
  // on an instance created from the same case, and rejects a foreign blob.
  // "" = no checkpoint now (nothing is saved; a later attempt starts over).
  virtual std::string checkpoint() const = 0;
  // The step the state of the checkpoint() just returned resumes at: the
  // next output step for the built-in engines; a solver that can restart
  // only from its written times resumes at an earlier step.
  virtual std::int64_t checkpoint_step() const { return next_output_step(); }
  virtual Status restore(std::string_view blob) = 0;

  // Up to `max_bytes` of the attempt's solver log from byte `offset` ("" =
  // nothing new; the built-in engines have no log). Thread-safe: the worker
  // ships the log from another thread while the run goes on.
  virtual std::string log_since(std::int64_t /*offset*/, std::size_t /*max_bytes*/) const { return ""; }

  // The run summary as JSON text; valid once finished().
  virtual Result<std::string> summary_json() const = 0;
};

// Name → factory of backends. The backends compiled into the worker library
// are registered by register_builtin_backends() (worker/backend_registration.cc),
// which the worker calls at start-up; tests may add their own.
class EngineBackendRegistry {
 public:
  using Factory = std::function<Result<std::unique_ptr<EngineBackend>>(const BackendJob& job)>;

  struct Entry {
    std::string name;                 // backend name, e.g. "builtin"
    std::vector<std::string> models;  // model names it runs, e.g. {"ad", "blade"}
    Factory factory;
    int max_ranks = 1;                // ranks it can give one run on this worker
  };

  // False (and nothing changes) when an entry of that name exists.
  static bool add(Entry entry);
  // Replaces or adds the entry of that name (a backend configured at start-up).
  static void set(Entry entry);

  // The backend `job.backend` running `job.model`; for "builtin", also any
  // backend running the model (stand-ins such as "synthetic", named by the
  // worker's run_model_as). NotFound naming the backends and models this
  // worker has when none does.
  static Result<std::unique_ptr<EngineBackend>> create(const BackendJob& job);
  // create() of a builtin job.
  static Result<std::unique_ptr<EngineBackend>> create_for_model(const std::string& model,
                                                                 const v1::CaseSpec& spec);

  // Every model some registered backend runs, sorted, without duplicates.
  static std::vector<std::string> models();
  static std::vector<Entry> entries();
};

// Registers the backends compiled into the worker library. Call once before
// using the registry from a static library (static-init registration in an
// unreferenced object file would be dropped by the linker).
void register_builtin_backends();

struct WorkerConfig;
// Registers the backends and returns what this worker offers the queue
// (worker/backend_registration.cc): builtin (unless config.backends leaves it
// out) with config.models or every model of the built-in engines; openfoam
// when listed in config.backends or, with it empty, when OpenFOAM and the
// plugin are found (logged either way). FailedPrecondition when openfoam is
// listed but unavailable, naming what is missing.
Result<std::vector<v1::BackendOffer>> configure_backends(const WorkerConfig& config);

}  // namespace seaprop::worker
