// ServerState: what every service implementation shares (config, storage,
// queue, fan-out), and the glue between the fan-out and the database.
#pragma once

#include <grpcpp/grpcpp.h>

#include <initializer_list>
#include <memory>

#include "server/auth/token_store.h"
#include "server/config/server_config.h"
#include "server/fanout/sample_fanout.h"
#include "server/metrics/server_metrics.h"
#include "server/queue/job_queue.h"
#include "server/queue/worker_roster.h"
#include "server/storage/database.h"

namespace seaprop::server {

// Watchers catch up from the database.
class DatabaseSampleSource : public SampleSource {
 public:
  explicit DatabaseSampleSource(Database& db) : db_(db) {}
  Result<SampleRows> read(int64_t run_id, int64_t from_step, int64_t max_rows) override;
  Result<bool> is_final(int64_t run_id) override;

 private:
  Database& db_;
};

struct ServerState {
  ServerConfig config;
  Database* db = nullptr;
  JobQueue* queue = nullptr;
  SampleFanout* fanout = nullptr;
  // Shared by the services (copies of this state): who offered what lately.
  std::shared_ptr<WorkerRoster> roster = std::make_shared<WorkerRoster>();
  // What the services count for the metrics endpoint; null when it is off.
  ServerMetrics* metrics = nullptr;
};

// seaprop::Status -> grpc::Status with the matching code and the message.
grpc::Status to_grpc(const Status& status);

// Trailing metadata that marks a RESOURCE_EXHAUSTED as "storage full": unlike
// a refused request (limits.*), the same call succeeds once space is freed,
// so workers keep their data and retry. The client side reads it with
// client::is_storage_full (client/grpc_channel.h, same key and value).
inline constexpr char kRetryReasonKey[] = "seaprop-retry-reason";
inline constexpr char kRetryReasonStorageFull[] = "storage-full";

// to_grpc, and the storage-full mark on `context` when `status` is the
// storage's is_storage_full.
grpc::Status to_grpc(grpc::ServerContextBase* context, const Status& status);

// Checks the call's "authorization" metadata against the allowed roles.
grpc::Status check_role(grpc::ServerContextBase* context, Database& db, std::initializer_list<Role> allowed);

// Connects queue events to the fan-out (events to watchers; final states
// end their streams).
void connect_queue_to_fanout(JobQueue& queue, SampleFanout& fanout);

}  // namespace seaprop::server
