#include "server/service/proto_convert.h"

#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

namespace seaprop::server {

void to_timestamp(int64_t ms, google::protobuf::Timestamp* out) {
  out->set_seconds(ms / 1000);
  out->set_nanos(static_cast<int32_t>((ms % 1000) * 1000000));
}

Result<int64_t> from_timestamp(const google::protobuf::Timestamp& ts, const std::string& field) {
  // timestamp.proto's range: 0001-01-01T00:00:00Z .. 9999-12-31T23:59:59Z.
  constexpr int64_t kMinSeconds = -62'135'596'800, kMaxSeconds = 253'402'300'799;
  if (ts.seconds() < kMinSeconds || ts.seconds() > kMaxSeconds || ts.nanos() < 0 || ts.nanos() > 999'999'999) {
    return Status::invalid_argument(field + ": must be a timestamp in 0001-01-01..9999-12-31 (seconds " +
                                    std::to_string(kMinSeconds) + ".." + std::to_string(kMaxSeconds) +
                                    ", nanos 0..999999999), got seconds " + std::to_string(ts.seconds()) +
                                    ", nanos " + std::to_string(ts.nanos()));
  }
  return ts.seconds() * 1000 + ts.nanos() / 1000000;
}

void to_proto(const RunRecord& r, v1::Run* out) {
  out->set_id(r.id);
  out->set_case_id(r.case_id);
  out->set_case_revision(r.case_revision);
  out->set_model(r.model);
  for (const auto& o : r.overrides) out->add_overrides(o);
  for (const auto& [k, v] : r.labels) (*out->mutable_labels())[k] = v;
  out->set_priority(r.priority);
  out->set_state(static_cast<v1::RunState>(static_cast<int>(r.state)));
  out->set_attempt(r.attempt);
  out->set_max_attempts(r.max_attempts);
  out->set_cancel_requested(r.cancel_requested);
  out->set_error(r.error);
  to_timestamp(r.created_ms, out->mutable_created_at());
  if (r.started_ms) to_timestamp(r.started_ms, out->mutable_started_at());
  if (r.finished_ms) to_timestamp(r.finished_ms, out->mutable_finished_at());
  out->set_study_id(r.study_id);
  out->set_study_value(r.study_value);
  for (const auto& ch : r.channels) {
    auto* c = out->add_channels();
    c->set_name(ch.name);
    c->set_unit(ch.unit);
    c->set_description(ch.description);
  }
  out->set_stored_steps(r.stored_steps);
  out->set_last_time_s(r.last_time_s);
  out->set_lease_owner(r.lease_owner);
  if (r.lease_expires_ms) to_timestamp(r.lease_expires_ms, out->mutable_lease_expires_at());
  out->set_has_summary(r.has_summary);
  out->set_engine_version(r.engine_version);
  out->set_physics_version(r.physics_version);
  out->mutable_backend()->set_name(r.backend.name);
  out->mutable_backend()->set_mesh(r.backend.mesh);
  out->mutable_backend()->set_ranks(r.backend.ranks);
  out->set_case_name(r.case_name);
}

void to_proto(const RunRecord& r, const WorkerRoster& roster, v1::Run* out) {
  to_proto(r, out);
  out->set_waiting_for(roster.waiting_for(r));
}

void to_proto(const EventRecord& e, v1::RunEvent* out) {
  out->set_run_id(e.run_id);
  to_timestamp(e.at_ms, out->mutable_at());
  out->set_kind(e.kind);
  out->set_attempt(e.attempt);
  out->set_message(e.message);
}

void to_proto(const CaseRecord& c, v1::Case* out) {
  out->set_id(c.id);
  out->set_name(c.name);
  out->set_revision(c.revision);
  out->set_latest_revision(c.latest_revision);
  if (!c.spec.empty()) out->mutable_spec()->ParseFromString(c.spec);
  out->set_spec_json(c.spec_json);
  to_timestamp(c.created_ms, out->mutable_created_at());
  to_timestamp(c.revised_ms, out->mutable_revised_at());
}

void to_proto(const SampleRows& rows, int64_t run_id, v1::SampleBatch* out) {
  out->set_run_id(run_id);
  out->set_first_step(rows.first_step);
  out->set_channel_count(rows.channel_count);
  out->mutable_times_s()->Add(rows.times_s.begin(), rows.times_s.end());
  out->mutable_values()->Add(rows.values.begin(), rows.values.end());
}

void to_proto(const StudyRecord& s, v1::Study* out) {
  out->set_id(s.id);
  out->set_name(s.name);
  out->set_case_id(s.case_id);
  out->set_case_revision(s.case_revision);
  out->set_field_path(s.field_path);
  for (const auto& v : s.values) out->add_values(v);
  for (int64_t id : s.run_ids) out->add_run_ids(id);
  to_timestamp(s.created_ms, out->mutable_created_at());
}

std::vector<ChannelInfo> from_proto(const google::protobuf::RepeatedPtrField<v1::Channel>& channels) {
  std::vector<ChannelInfo> out;
  for (const auto& c : channels) out.push_back({c.name(), c.unit(), c.description()});
  return out;
}

namespace {
void flatten(const nlohmann::json& j, const std::string& prefix, std::map<std::string, double>* out) {
  if (j.is_number()) {
    (*out)[prefix] = j.get<double>();
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) flatten(*it, prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else if (j.is_array() && j.size() <= 16) {
    for (size_t i = 0; i < j.size(); ++i) flatten(j[i], prefix + "[" + std::to_string(i) + "]", out);
  }
}
}  // namespace

void build_metric_table(const std::vector<TableInput>& rows, int max_metrics, v1::MetricTable* out) {
  std::vector<std::map<std::string, double>> flat(rows.size());
  std::set<std::string> names;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].summary_json.empty()) continue;
    flatten(nlohmann::json::parse(rows[i].summary_json, nullptr, false), "", &flat[i]);
    for (const auto& [k, v] : flat[i]) names.insert(k);
  }
  std::vector<std::string> cols(names.begin(), names.end());
  if (static_cast<int>(cols.size()) > max_metrics) cols.resize(max_metrics);
  for (const auto& c : cols) out->add_metric_names(c);
  for (size_t i = 0; i < rows.size(); ++i) {
    auto* r = out->add_rows();
    r->set_run_id(rows[i].run_id);
    r->set_label(rows[i].label);
    r->set_state(static_cast<v1::RunState>(static_cast<int>(rows[i].state)));
    for (const auto& c : cols) {
      auto it = flat[i].find(c);
      r->add_values(it == flat[i].end() ? std::numeric_limits<double>::quiet_NaN() : it->second);
    }
  }
}

}  // namespace seaprop::server
