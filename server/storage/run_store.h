// RunStore: the runs, run_labels, studies and events tables.
//
// Free functions on a Connection so that callers compose them into one
// transaction (Database::write / Database::read). They know nothing of gRPC.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "server/storage/database.h"
#include "server/storage/records.h"

namespace seaprop::server {

// Columns every run query selects, in the order read_run_row() expects.
extern const char* const kRunColumns;
RunRecord read_run_row(const Statement& st);

// Inserts a QUEUED run, its labels and a "submitted" event; returns its id.
Result<int64_t> insert_run(Connection& c, const NewRun& run, int64_t now);
// NOT_FOUND naming the run when absent.
Result<RunRecord> load_run(Connection& c, int64_t run_id);
// ABORTED when (run_id, lease_id) is not the run's current lease (the run is
// not RUNNING, or another attempt holds it); NOT_FOUND for an unknown run.
Status check_lease(Connection& c, int64_t run_id, const std::string& lease_id);
// The resolved CaseSpec bytes of a run.
Result<std::string> load_run_spec(Connection& c, int64_t run_id);
Result<std::string> load_summary(Connection& c, int64_t run_id);

struct RunFilter {
  int64_t case_id = 0;
  std::optional<RunState> state;
  std::string model;
  std::vector<std::pair<std::string, std::string>> labels;
  int64_t created_after_ms = 0;    // inclusive; 0 = none
  int64_t created_before_ms = 0;   // exclusive; 0 = none
  int64_t study_id = 0;
  int64_t before_id = 0;           // paging: ids < before_id; 0 = none
  int limit = 50;
};
// Newest first.
Result<std::vector<RunRecord>> list_runs(Connection& c, const RunFilter& filter);
// The number of runs in each state (every state present, 0 when none): what
// list_runs with a state filter would page through.
Result<std::map<RunState, int64_t>> count_runs_by_state(Connection& c);
// When `run` last entered QUEUED: its creation, or the newest "requeued"
// event of an earlier attempt.
Result<int64_t> queued_since_ms(Connection& c, const RunRecord& run);

Status add_event(Connection& c, const EventRecord& event);
Result<std::vector<EventRecord>> list_events(Connection& c, int64_t run_id);

Result<int64_t> insert_study(Connection& c, const StudyRecord& study);
Result<StudyRecord> load_study(Connection& c, int64_t study_id);

std::string channels_to_json(const std::vector<ChannelInfo>& channels);
std::vector<ChannelInfo> channels_from_json(const std::string& json);

}  // namespace seaprop::server
