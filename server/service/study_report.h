// The content of GetStudy: a study, its runs, the swept value vs metrics
// table and the verification block. Shared by RunService.GetStudy and the
// web monitor's study page (server/http/), so both show the same numbers.
#pragma once

#include "seaprop/v1/run_service.pb.h"
#include "server/queue/worker_roster.h"
#include "server/storage/database.h"

namespace seaprop::server {

// NOT_FOUND naming the study when there is none; `max_metrics` is
// limits.table_metrics.
Status load_study_report(Database& db, const WorkerRoster& roster, int max_metrics, int64_t study_id,
                         v1::GetStudyResponse* out);

}  // namespace seaprop::server
