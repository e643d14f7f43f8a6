#include "server/service/study_report.h"

#include "server/service/proto_convert.h"
#include "server/service/study_verification.h"
#include "server/storage/run_store.h"

namespace seaprop::server {

Status load_study_report(Database& db, const WorkerRoster& roster, int max_metrics, int64_t study_id,
                         v1::GetStudyResponse* out) {
  std::vector<TableInput> rows;
  std::string field_path;
  RETURN_IF_ERROR(db.read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto study, load_study(c, study_id));
    to_proto(study, out->mutable_study());
    field_path = study.field_path;
    for (size_t i = 0; i < study.run_ids.size(); ++i) {
      ASSIGN_OR_RETURN(auto run, load_run(c, study.run_ids[i]));
      ASSIGN_OR_RETURN(auto sum, load_summary(c, run.id));
      to_proto(run, roster, out->add_runs());
      rows.push_back({run.id, study.values[i], run.state, sum});
    }
    return Status::ok();
  }));
  build_metric_table(rows, max_metrics, out->mutable_table());
  std::vector<StudyRunOutcome> outcomes;
  for (const auto& r : rows) outcomes.push_back({r.run_id, r.label, r.state == RunState::kSucceeded, r.summary_json});
  for (auto& v : study_verification(field_path, outcomes)) *out->add_verification() = std::move(v);
  return Status::ok();
}

}  // namespace seaprop::server
