// Translation between storage records and seaprop.v1 messages.
#pragma once

#include <google/protobuf/timestamp.pb.h>

#include <string>
#include <vector>

#include "seaprop/v1/case_service.pb.h"
#include "seaprop/v1/runs.pb.h"
#include "server/queue/worker_roster.h"
#include "server/storage/records.h"

namespace seaprop::server {

void to_timestamp(int64_t ms, google::protobuf::Timestamp* out);
// Unix ms of a request's timestamp. INVALID_ARGUMENT naming `field` unless
// it is a valid google.protobuf.Timestamp (0001-01-01..9999-12-31, nanos
// 0..999 999 999, timestamp.proto): any int64 seconds overflowed the ms.
Result<int64_t> from_timestamp(const google::protobuf::Timestamp& ts, const std::string& field);
void to_proto(const RunRecord& run, v1::Run* out);
// The same with waiting_for: what a QUEUED run waits for, from the roster.
void to_proto(const RunRecord& run, const WorkerRoster& roster, v1::Run* out);
void to_proto(const EventRecord& e, v1::RunEvent* out);
void to_proto(const CaseRecord& c, v1::Case* out);
void to_proto(const SampleRows& rows, int64_t run_id, v1::SampleBatch* out);
void to_proto(const StudyRecord& s, v1::Study* out);
std::vector<ChannelInfo> from_proto(const google::protobuf::RepeatedPtrField<v1::Channel>& channels);

struct TableInput {
  int64_t run_id;
  std::string label;
  RunState state;
  std::string summary_json;  // may be empty
};
// Flattens numeric leaves of each summary into dotted metric names.
void build_metric_table(const std::vector<TableInput>& rows, int max_metrics, v1::MetricTable* out);

}  // namespace seaprop::server
