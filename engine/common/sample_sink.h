// Where a running simulation's samples go.
//
// The engine produces output samples (one row of all channels at an output
// time) in batches; a SampleSink consumes them. The local runner writes them
// to series.csv; the worker streams them to the server. Output step indices
// start at 0 and are contiguous over the whole run (also across a resume from
// a checkpoint), so (run, step) identifies a sample uniquely.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/common/status.h"

namespace seaprop {

struct ChannelInfo {
  std::string name;         // e.g. "thrust"
  std::string unit;         // e.g. "N"; "-" for dimensionless
  std::string description;  // meaning and sign convention
  // Column name in CSV files: name_unit ("thrust_N"), or name for "-".
  std::string column() const { return unit == "-" ? name : name + "_" + unit; }
};

struct SampleBatch {
  std::size_t channel_count = 0;
  std::vector<std::int64_t> steps;  // strictly increasing and contiguous
  std::vector<double> times_s;      // one per step
  std::vector<double> values;       // row-major, steps.size() × channel_count

  std::size_t size() const { return steps.size(); }
  double value(std::size_t row, std::size_t channel) const { return values[row * channel_count + channel]; }
};

// A phase boundary or controller event ("wave_ramp_start", "propeller_active",
// "self_propulsion_converged", ...), reported once when it happens.
struct RunEvent {
  std::int64_t step = 0;
  double time_s = 0;
  std::string kind;
  std::string detail;
};

class SampleSink {
 public:
  virtual ~SampleSink() = default;
  // Called with each batch in step order. A non-OK status stops the run.
  virtual Status write(const SampleBatch& batch) = 0;
  virtual Status event(const RunEvent& /*event*/) { return Status::ok(); }
};

}  // namespace seaprop
