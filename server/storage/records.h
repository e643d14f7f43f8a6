// Plain records of the server's storage layer (no protobuf service types,
// no gRPC): what the stores read and write.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace seaprop::server {

// Values equal seaprop.v1.RunState so the service layer can cast.
enum class RunState : int { kQueued = 1, kRunning = 2, kSucceeded = 3, kFailed = 4, kCancelled = 5 };

// The state as an SQL literal. Statements that select by state write it as
// a literal, not a bound value, so that SQLite can use the partial indexes
// of migrations/0001 (runs_queue: state = 1, runs_lease: state = 2); the
// static_asserts tie those two values to the enum.
inline std::string state_sql(RunState s) { return std::to_string(static_cast<int>(s)); }
static_assert(static_cast<int>(RunState::kQueued) == 1, "migrations/0001 index runs_queue is WHERE state = 1");
static_assert(static_cast<int>(RunState::kRunning) == 2, "migrations/0001 index runs_lease is WHERE state = 2");

inline bool is_final(RunState s) { return s == RunState::kSucceeded || s == RunState::kFailed || s == RunState::kCancelled; }
const char* run_state_name(RunState s);

struct ChannelInfo {
  std::string name;
  std::string unit;
  std::string description;
  bool operator==(const ChannelInfo&) const = default;
};

// The engine a run needs and its resources (migrations/0004).
struct RunBackend {
  std::string name = "builtin";  // "builtin", "openfoam"
  std::string mesh;              // openfoam: coarse, medium, fine; builtin: ""
  int ranks = 1;                 // >= 1
  bool operator==(const RunBackend&) const = default;
};

struct RunRecord {
  int64_t id = 0;
  int64_t case_id = 0;
  int64_t case_revision = 0;
  std::string model;
  std::vector<std::string> overrides;
  std::map<std::string, std::string> labels;
  int priority = 0;
  RunState state = RunState::kQueued;
  int attempt = 0;
  int max_attempts = 3;
  bool cancel_requested = false;
  std::string error;
  int64_t created_ms = 0;
  int64_t started_ms = 0;   // 0 = unset
  int64_t finished_ms = 0;  // 0 = unset
  int64_t study_id = 0;
  std::string study_value;
  std::vector<ChannelInfo> channels;
  int64_t stored_steps = 0;
  double last_time_s = 0;
  std::string lease_id;
  std::string lease_owner;
  int64_t lease_expires_ms = 0;
  bool has_summary = false;
  std::string engine_version;  // of the latest attempt's worker: "<build> physics <N>"
  int physics_version = 0;     // of the latest attempt's worker; 0 = unknown (before migration 0003)
  RunBackend backend;
  std::string case_name;  // of case_id (cases.name), read with the run for listings
};

// A run to insert: everything the submitter decides.
struct NewRun {
  int64_t case_id = 0;
  int64_t case_revision = 0;
  std::string model;
  std::vector<std::string> overrides;
  std::map<std::string, std::string> labels;
  int priority = 0;
  int max_attempts = 3;
  std::string resolved_spec;  // serialized CaseSpec, validated
  int64_t study_id = 0;
  std::string study_value;
  RunBackend backend;
};

struct EventRecord {
  int64_t run_id = 0;
  int64_t at_ms = 0;
  std::string kind;
  int attempt = 0;
  std::string message;
};

// A contiguous block of samples: rows first_step .. first_step + rows() - 1,
// values row-major (values[i * channel_count + c]).
struct SampleRows {
  int64_t first_step = 0;
  int channel_count = 0;
  std::vector<double> times_s;
  std::vector<double> values;
  int64_t rows() const { return static_cast<int64_t>(times_s.size()); }
  int64_t end_step() const { return first_step + rows(); }
};

struct CaseRecord {
  int64_t id = 0;
  std::string name;
  int64_t revision = 0;
  int64_t latest_revision = 0;
  std::string spec;       // serialized CaseSpec
  std::string spec_json;
  int64_t created_ms = 0;
  int64_t revised_ms = 0;
};

struct StudyRecord {
  int64_t id = 0;
  std::string name;
  int64_t case_id = 0;
  int64_t case_revision = 0;
  std::string field_path;
  int64_t created_ms = 0;
  std::vector<int64_t> run_ids;
  std::vector<std::string> values;
};

struct CheckpointRecord {
  int64_t step = 0;
  int attempt = 0;
  std::string blob;
  int physics_version = 0;     // of the attempt that wrote it (0 = unknown)
  std::string engine_version;  // of the attempt that wrote it
};

}  // namespace seaprop::server
