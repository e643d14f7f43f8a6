// PushSamples' reactor (server/service/push_samples_reactor.h): a stream's
// batches are read while the one before commits and then share a
// transaction, acknowledgements come in order once durable, and errors end
// the stream with the synchronous handler's statuses: a refused batch after
// the batches before it, a failed commit even while the client keeps its
// side open. The read-ahead is made certain by a write held open on the
// database, not by timing.
#include "tests/server/held_write.h"
#include "tests/server/service/services_fixture.h"

namespace seaprop::server {
namespace {

using testing::HeldWrite;
using testing::wait_until;

class PushSamples : public Services {
 protected:
  // A RUNNING run and its lease.
  std::pair<int64_t, std::string> leased_run() {
    const v1::Run run = submit_calm_run();
    const v1::AcquireJobResponse job = acquire("w1");
    EXPECT_EQ(job.lease().run_id(), run.id());
    return {run.id(), job.lease().lease_id()};
  }
  // A worker's PushSamples stream, with a deadline: a server that stops
  // answering fails the test instead of hanging it.
  struct Stream {
    std::unique_ptr<grpc::ClientContext> ctx;
    std::unique_ptr<grpc::ClientReaderWriter<v1::PushSamplesRequest, v1::PushSamplesResponse>> rw;
    grpc::ClientReaderWriter<v1::PushSamplesRequest, v1::PushSamplesResponse>* operator->() { return rw.get(); }
  };
  Stream open_stream() {
    Stream s{as(worker_), nullptr};
    s.ctx->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    s.rw = worker_stub_->PushSamples(s.ctx.get());
    return s;
  }
  static v1::PushSamplesRequest first_batch(int64_t run, const std::string& lease, int rows) {
    v1::PushSamplesRequest r = batch(run, lease, 0, rows);
    for (const char* name : {"thrust_n", "torque_nm"}) r.add_channels()->set_name(name);
    return r;
  }
};

TEST_F(PushSamples, BatchesReadDuringACommitShareTheNextTransaction) {
  const auto [run, lease] = leased_run();
  HeldWrite held(t_.db());
  const GroupCommit::Counts before = workers_.ingest_group().counts();

  Stream stream = open_stream();
  ASSERT_TRUE(stream->Write(first_batch(run, lease, 100)));
  // The first batch's commit waits for the held write; the next three are
  // read meanwhile (kReadAhead is 4) and wait for the one after.
  wait_until([&] { return workers_.ingest_group().queued() == 1; });
  for (int k = 1; k <= 3; ++k) ASSERT_TRUE(stream->Write(batch(run, lease, 100 * k, 100)));
  wait_until([&] { return workers_.batches_awaiting_commit() == 3; });
  held.release();

  v1::PushSamplesResponse ack;
  for (int k = 1; k <= 4; ++k) {
    ASSERT_TRUE(stream->Read(&ack)) << "ack " << k;
    EXPECT_EQ(ack.durable_steps(), 100 * k);
    EXPECT_EQ(ack.accepted_rows(), 100);
  }
  stream->WritesDone();
  EXPECT_FALSE(stream->Read(&ack));
  grpc::Status s = stream->Finish();
  EXPECT_TRUE(s.ok()) << s.error_message();
  const GroupCommit::Counts after = workers_.ingest_group().counts();
  EXPECT_EQ(after.batches - before.batches, 4);
  EXPECT_EQ(after.groups - before.groups, 2);  // the first alone, the three read meanwhile together
  EXPECT_EQ(workers_.batches_awaiting_commit(), 0);
}

TEST_F(PushSamples, ARefusedBatchEndsTheStreamAfterTheBatchesBeforeItAreAcknowledged) {
  const auto [run, lease] = leased_run();
  Stream stream = open_stream();
  ASSERT_TRUE(stream->Write(first_batch(run, lease, 100)));
  ASSERT_TRUE(stream->Write(batch(run, lease, 100, 100)));
  (void)stream->Write(batch(run + 1, lease, 200, 100));  // another run on this stream: refused
  v1::PushSamplesResponse ack;
  for (int k = 1; k <= 2; ++k) {
    ASSERT_TRUE(stream->Read(&ack)) << "ack " << k;
    EXPECT_EQ(ack.durable_steps(), 100 * k);
  }
  EXPECT_FALSE(stream->Read(&ack));
  grpc::Status s = stream->Finish();
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(s.error_message().find("batch.run_id"), std::string::npos) << s.error_message();
}

TEST_F(PushSamples, AFailedCommitEndsTheStreamWhileTheClientKeepsItOpen) {
  const auto [run, lease] = leased_run();
  Stream stream = open_stream();
  ASSERT_TRUE(stream->Write(first_batch(run, lease + "x", 100)));  // not the run's lease
  // No WritesDone: the server's next read is in flight when it ends the stream.
  v1::PushSamplesResponse ack;
  EXPECT_FALSE(stream->Read(&ack));
  grpc::Status s = stream->Finish();
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.error_message().find("lease"), std::string::npos) << s.error_message();
  EXPECT_EQ(workers_.batches_awaiting_commit(), 0);
}

}  // namespace
}  // namespace seaprop::server
