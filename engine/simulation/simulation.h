// A Simulation runs one case with the built-in engine (docs/engine.md §6).
//
// Usage:
//   auto sim = Simulation::create(spec, {.ship_response_context = {case_dir, {}}});
//   if (!sim.is_ok()) { ... sim.status() names the fields ... }
//   while (!(*sim)->finished()) (*sim)->advance(1000, sink);
//   std::string summary = (*sim)->summary_json().value();
//
// Deterministic: the same CaseSpec (including the irregular sea's seed) and
// binary give the same samples bit for bit. checkpoint() serialises the whole
// state at the current step; restore() on a Simulation created from the same
// case continues bit-identically. Not thread-safe; one thread drives it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/common/status.h"
#include "engine/common/sample_sink.h"
#include "engine/simulation/simulation_options.h"
#include "seaprop/v1/case.pb.h"

namespace seaprop {

class Simulation {
 public:
  virtual ~Simulation() = default;

  // Validates `spec` (all errors, each with its field path) and builds the
  // run; `options` resolves the files the case refers to (motions geometry).
  static Result<std::unique_ptr<Simulation>> create(const v1::CaseSpec& spec, const SimulationOptions& options = {});

  virtual const std::vector<ChannelInfo>& channels() const = 0;
  virtual double duration_s() const = 0;
  virtual double time_s() const = 0;                 // simulated time reached
  virtual std::int64_t next_output_step() const = 0; // index of the next sample
  virtual std::int64_t total_output_steps() const = 0;
  virtual bool finished() const = 0;

  // Advances until `max_samples` output samples have been produced or the run
  // ends, and delivers them to `sink` as one batch (plus any events). Errors
  // (e.g. an advance ratio outside the open-water table) stop the run.
  virtual Status advance(std::size_t max_samples, SampleSink& sink) = 0;

  // Opaque, versioned state blob; restore() rejects a blob from another case
  // or engine version with a DataLoss/FailedPrecondition status. After a
  // failed restore() the Simulation is in an unspecified state: discard it.
  virtual std::string checkpoint() const = 0;
  virtual Status restore(std::string_view blob) = 0;

  // The propeller's body-force field at the current step as CSV (cell
  // centre, volume, axial and tangential force vectors, reference frame);
  // header only for models without a field.
  virtual std::string force_field_csv() const = 0;

  // The run summary (docs/engine.md §7) as JSON text. Valid once finished().
  virtual Result<std::string> summary_json() const = 0;
};

}  // namespace seaprop
