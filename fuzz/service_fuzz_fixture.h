// The server the service fuzzers send their requests to: the three service
// objects over one SQLite database in /dev/shm (or $TMPDIR), called directly
// with a ServerContext that carries a user's or a worker's token, as the
// gRPC server calls them after parsing a request's bytes.
//
// The database is seeded once per process: the DTC calm-water case (case 1)
// with its hull STL uploaded as an artifact, and a RUNNING run whose lease
// the worker fuzzer puts into requests (live_lease()), with ten samples of
// two channels. The queue's lease is
// an hour (no lease expires during a run) and the long poll is off
// (limits.acquire_wait_ms = 0): the bound of a long poll is not the subject
// and would read as a hang.
//
// check_stored_case() and check_stored_run() read back what an accepted
// request stored and abort when it breaks a rule the services promise
// (docs/fuzzing.md): a case revision's spec and a run's resolved spec
// within limits.case_bytes, parsing, and valid by validate_case().
#pragma once

#include <grpcpp/grpcpp.h>
#include <grpcpp/test/server_context_test_spouse.h>

#include <cstdint>
#include <memory>
#include <string>

#include "server/service/case_service_impl.h"
#include "server/service/run_service_impl.h"
#include "server/service/server_state.h"
#include "server/service/worker_service_impl.h"

namespace seaprop::server::fuzz {

// One call's context: the token in its "authorization" metadata.
struct Call {
  explicit Call(const std::string& token) { spouse.AddClientMetadata("authorization", "Bearer " + token); }
  grpc::ServerContext context;
  grpc::testing::ServerContextTestSpouse spouse{&context};
};

// Requests of the worker fuzzer that name this lease id get the live run's
// id and lease (live_lease()); dictionaries and seeds use it.
inline constexpr char kLivePlaceholder[] = "lease";

class FuzzServer {
 public:
  // The process's server, created and seeded at the first call.
  static FuzzServer& get();

  std::unique_ptr<Call> as_user() { return std::make_unique<Call>(user_token_); }
  std::unique_ptr<Call> as_worker() { return std::make_unique<Call>(worker_token_); }
  CaseServiceImpl& cases() { return *cases_; }
  RunServiceImpl& runs() { return *runs_; }
  WorkerServiceImpl& workers() { return *workers_; }
  // The in-process channel to the same services, for the streaming RPCs
  // (PushSamples), whose stream objects only gRPC can make.
  std::shared_ptr<grpc::Channel> channel() { return channel_; }
  const std::string& worker_token() const { return worker_token_; }

  // A RUNNING run and its lease id; a new one is submitted and leased when
  // the last one ended (CompleteJob, FailJob, CancelRun by the fuzzer).
  void live_lease(int64_t* run_id, std::string* lease_id);
  // Abort (a crash for libFuzzer) when the stored spec breaks the rules.
  void check_stored_case(int64_t case_id, int64_t revision);
  void check_stored_run(int64_t run_id);

 private:
  FuzzServer();
  void seed();
  void push_seed_samples(int64_t run_id, const std::string& lease_id);

  std::string dir_;
  std::unique_ptr<Database> db_;
  std::unique_ptr<JobQueue> queue_;
  std::unique_ptr<DatabaseSampleSource> source_;
  std::unique_ptr<SampleFanout> fanout_;
  std::unique_ptr<ServerState> state_;
  std::unique_ptr<CaseServiceImpl> cases_;
  std::unique_ptr<RunServiceImpl> runs_;
  std::unique_ptr<WorkerServiceImpl> workers_;
  std::unique_ptr<grpc::Server> server_;
  std::shared_ptr<grpc::Channel> channel_;
  std::string user_token_, worker_token_;
  int64_t live_run_ = 0;
  std::string live_lease_;
};

}  // namespace seaprop::server::fuzz
