#include "fuzz/service_fuzz_fixture.h"

#include <google/protobuf/stubs/logging.h>
#include <spdlog/spdlog.h>
#include <stdlib.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "engine/case/case_loader.h"
#include "engine/case/case_validation.h"
#include "engine/common/version.h"
#include "seaprop/v1/worker_service.grpc.pb.h"
#include "server/auth/token_store.h"
#include "server/storage/case_store.h"
#include "server/storage/migrations.h"
#include "server/storage/run_store.h"

namespace seaprop::server::fuzz {
namespace {

[[noreturn]] void die(const std::string& what) {
  std::fprintf(stderr, "service fuzzer: %s\n", what.c_str());
  std::abort();
}

void must(const Status& s, const char* what) {
  if (!s.is_ok()) die(std::string(what) + ": " + s.message());
}

void must(const grpc::Status& s, const char* what) {
  if (!s.ok()) die(std::string(what) + ": " + s.error_message());
}

std::string temp_dir() {
  const char* shm = "/dev/shm";
  std::string tmpl =
      std::string(std::getenv("TMPDIR") != nullptr ? std::getenv("TMPDIR") : shm) + "/seaprop_fuzz_XXXXXX";
  if (mkdtemp(tmpl.data()) == nullptr) die("mkdtemp " + tmpl);
  return tmpl;
}

// The spec's rules as CreateCase and SubmitRun state them.
void check_spec(const std::string& bytes, const Limits& limits, const std::string& what) {
  if (static_cast<int64_t>(bytes.size()) > limits.case_bytes) die(what + ": stored spec over limits.case_bytes");
  v1::CaseSpec spec;
  if (!spec.ParseFromString(bytes)) die(what + ": stored spec does not parse");
  const std::vector<FieldError> errors = validate_case(spec);
  if (!errors.empty()) die(what + ": stored spec is invalid: " + join_errors(errors));
}

}  // namespace

FuzzServer& FuzzServer::get() {
  static FuzzServer* server = new FuzzServer;  // never destroyed: libFuzzer exits without unwinding
  return *server;
}

FuzzServer::FuzzServer() : dir_(temp_dir()) {
  // One line per lease, and protobuf's complaint about every text that does
  // not parse, would drown libFuzzer's status lines.
  spdlog::set_level(spdlog::level::warn);
  google::protobuf::SetLogHandler(nullptr);
  DatabaseOptions options;
  options.path = dir_ + "/fuzz.db";
  options.synchronous = "NORMAL";  // tmpfs: durability is not what is fuzzed
  options.reader_connections = 1;
  auto db = Database::open(options);
  must(db.status(), "open the database");
  db_ = std::move(db).value();
  must(apply_migrations(*db_, builtin_migrations()).status(), "migrations");
  queue_ = std::make_unique<JobQueue>(*db_, QueueOptions{.lease_ms = 3'600'000, .heartbeat_interval_ms = 3000});
  source_ = std::make_unique<DatabaseSampleSource>(*db_);
  fanout_ = std::make_unique<SampleFanout>(*source_, FanoutOptions{});
  state_ = std::make_unique<ServerState>(ServerState{ServerConfig{}, db_.get(), queue_.get(), fanout_.get()});
  state_->config.limits.acquire_wait_ms = 0;
  connect_queue_to_fanout(*queue_, *fanout_);
  cases_ = std::make_unique<CaseServiceImpl>(*state_);
  runs_ = std::make_unique<RunServiceImpl>(*state_);
  workers_ = std::make_unique<WorkerServiceImpl>(*state_);
  grpc::ServerBuilder builder;
  builder.RegisterService(cases_.get());
  builder.RegisterService(runs_.get());
  builder.RegisterService(workers_.get());
  server_ = builder.BuildAndStart();
  channel_ = server_->InProcessChannel(grpc::ChannelArguments());
  user_token_ = *create_token(*db_, Role::kUser, "fuzz-user");
  worker_token_ = *create_token(*db_, Role::kWorker, "fuzz-worker");
  seed();
}

// Case 1: the DTC calm-water example, its hull STL uploaded as `seaprop case
// create` does (the server refuses a path).
void FuzzServer::seed() {
  v1::CreateCaseRequest create;
  must(load_case_file(SEAPROP_SOURCE_DIR "/examples/dtc_calm.yaml", create.mutable_spec(), nullptr), "example");
  v1::StlHull* stl = create.mutable_spec()->mutable_motions()->mutable_geometry()->mutable_stl();
  if (stl->has_path()) {
    std::ifstream in(SEAPROP_SOURCE_DIR "/examples/" + stl->path(), std::ios::binary);
    v1::UploadArtifactRequest upload;
    upload.set_content(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
    v1::UploadArtifactResponse uploaded;
    must(cases_->UploadArtifact(&as_user()->context, &upload, &uploaded), "upload the hull");
    stl->set_artifact_sha256(uploaded.sha256());
  }
  v1::Case created;
  must(cases_->CreateCase(&as_user()->context, &create, &created), "create case 1");
  int64_t run = 0;
  std::string lease;
  live_lease(&run, &lease);
  push_seed_samples(run, lease);
}

// Ten rows of two channels on the live run: GetSeries, GetRun and later
// batches have a stored channel list and steps to refer to.
void FuzzServer::push_seed_samples(int64_t run_id, const std::string& lease_id) {
  v1::PushSamplesRequest req;
  for (const char* name : {"thrust", "torque"}) req.add_channels()->set_name(name);
  req.mutable_channels(0)->set_unit("N");
  req.mutable_channels(1)->set_unit("Nm");
  v1::SampleBatch* batch = req.mutable_batch();
  batch->set_run_id(run_id);
  batch->set_lease_id(lease_id);
  batch->set_channel_count(2);
  for (int i = 0; i < 10; ++i) {
    batch->add_times_s(0.01 * i);
    batch->add_values(100.0 + i);
    batch->add_values(-5.0 - i);
  }
  auto stub = v1::WorkerService::NewStub(channel_);
  grpc::ClientContext context;
  context.AddMetadata("authorization", "Bearer " + worker_token_);
  auto stream = stub->PushSamples(&context);
  v1::PushSamplesResponse ack;
  if (!stream->Write(req) || !stream->Read(&ack) || ack.durable_steps() != 10) die("push the seed samples");
  stream->WritesDone();
  must(stream->Finish(), "push the seed samples");
}

void FuzzServer::live_lease(int64_t* run_id, std::string* lease_id) {
  bool live = false;
  if (live_run_ > 0) {
    must(db_->read([&](Connection& c) {
      live = check_lease(c, live_run_, live_lease_).is_ok();
      return Status::ok();
    }),
         "read the live run");
  }
  if (!live) {
    v1::SubmitRunRequest submit;
    submit.set_case_id(1);
    v1::Run submitted;
    must(runs_->SubmitRun(&as_user()->context, &submit, &submitted), "submit the live run");
    v1::AcquireJobRequest acquire;
    acquire.set_worker_id("fuzz-seed");
    acquire.add_models("ad");
    acquire.add_models("blade");
    acquire.set_physics_version(kPhysicsVersion);
    v1::AcquireJobResponse job;
    // The fuzzer's own submissions may be ahead in the queue: any leased
    // run will do, the next one is taken until the one just submitted.
    must(workers_->AcquireJob(&as_worker()->context, &acquire, &job), "lease the live run");
    if (!job.has_job()) die("the live run was not leased");
    live_run_ = job.lease().run_id();
    live_lease_ = job.lease().lease_id();
  }
  *run_id = live_run_;
  *lease_id = live_lease_;
}

void FuzzServer::check_stored_case(int64_t case_id, int64_t revision) {
  const std::string what = "case " + std::to_string(case_id) + " revision " + std::to_string(revision);
  must(db_->read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto r, load_case(c, case_id, "", revision));
    check_spec(r.spec, state_->config.limits, what);
    return Status::ok();
  }),
       what.c_str());
}

void FuzzServer::check_stored_run(int64_t run_id) {
  const std::string what = "run " + std::to_string(run_id);
  must(db_->read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto st, c.prepare("SELECT spec FROM runs WHERE id = ?"));
    st->bind(1, run_id);
    ASSIGN_OR_RETURN(bool row, st->step());
    if (!row) die(what + ": accepted but not stored");
    check_spec(st->column_blob(0), state_->config.limits, what);
    return Status::ok();
  }),
       what.c_str());
}

}  // namespace seaprop::server::fuzz
