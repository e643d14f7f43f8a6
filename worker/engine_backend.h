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
//   auto backend = EngineBackendRegistry::create_for_model("ad", spec);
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

namespace seaprop::worker {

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

  // Opaque state at next_output_step(); restore() continues bit-identically
  // on an instance created from the same case, and rejects a foreign blob.
  virtual std::string checkpoint() const = 0;
  virtual Status restore(std::string_view blob) = 0;

  // The run summary as JSON text; valid once finished().
  virtual Result<std::string> summary_json() const = 0;
};

// Name → factory of backends. The backends compiled into the worker library
// are registered by register_builtin_backends() (worker/backend_registration.cc),
// which the worker calls at start-up; tests may add their own.
class EngineBackendRegistry {
 public:
  // Gets the run's model name (one of Entry::models) and its case.
  using Factory = std::function<Result<std::unique_ptr<EngineBackend>>(const std::string& model,
                                                                      const v1::CaseSpec& spec)>;

  struct Entry {
    std::string name;                 // backend name, e.g. "builtin"
    std::vector<std::string> models;  // model names it runs, e.g. {"ad", "blade"}
    Factory factory;
  };

  static bool add(Entry entry);

  // The backend that runs `model` (first registered wins); NotFound naming
  // the model and the known ones when none does.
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

}  // namespace seaprop::worker
