// kill -9 of a worker mid-run: the run is re-leased after its lease expires,
// the next attempt resumes from the last checkpoint, and the final series
// has every step exactly once: it equals the local run's bytes.
#include <gtest/gtest.h>

#include <csignal>
#include <regex>

#include "tests/integration/service_harness.h"

namespace seaprop::testing {
namespace {

TEST(WorkerKill, RunIsReleasedResumesFromCheckpointAndHasEveryStepOnce) {
  ServiceHarness service;
  const std::string case_path = source_path("examples/dtc_calm.yaml");
  const LocalRun local = run_locally(case_path, service.dir());
  const std::int64_t case_id = service.create_case(case_path);
  const std::vector<std::string> slow = {"--max-samples-per-s", "40", "--checkpoint-samples", "20"};
  const std::size_t first = service.start_worker("first", slow);
  const std::int64_t run_id = service.submit(case_id);
  ASSERT_TRUE(wait_until([&] { return service.get_run(run_id).stored_steps() >= 70; }, std::chrono::seconds(20)));
  service.worker(first).signal(SIGKILL);
  service.worker(first).wait();
  const std::int64_t stored_at_kill = service.get_run(run_id).stored_steps();

  service.start_worker("second");
  const v1::Run run = service.wait_final(run_id, std::chrono::seconds(30));
  EXPECT_EQ(run.state(), v1::SUCCEEDED) << run.error();
  EXPECT_EQ(run.attempt(), 2);

  std::smatch resumed;
  const std::string log = service.worker_log("second");
  ASSERT_TRUE(std::regex_search(log, resumed, std::regex("event=resumed run=\\d+ attempt=2 step=(\\d+)"))) << log;
  EXPECT_GT(std::stoll(resumed[1]), 0);
  EXPECT_LE(std::stoll(resumed[1]), stored_at_kill);

  std::string csv, err;
  ASSERT_EQ(service.run_cli({"series", std::to_string(run_id)}, &csv, &err), 0) << err;
  EXPECT_EQ(csv, local.series_csv);
}

// SIGTERM: the worker finishes its current batch, checkpoints, gives the
// lease back at once (no waiting for the lease to expire) and exits 0; the
// next worker resumes from that checkpoint.
TEST(WorkerShutdown, SigtermReleasesTheLeaseWithACheckpointAndTheNextWorkerResumes) {
  ServiceHarness service(ServerFlags{60000, 250, 100, {}});  // expiry far beyond the test
  const std::string case_path = source_path("examples/dtc_calm.yaml");
  const LocalRun local = run_locally(case_path, service.dir());
  const std::int64_t case_id = service.create_case(case_path);
  const std::size_t first = service.start_worker("first", {"--max-samples-per-s", "40"});
  const std::int64_t run_id = service.submit(case_id);
  ASSERT_TRUE(wait_until([&] { return service.get_run(run_id).stored_steps() >= 50; }, std::chrono::seconds(20)));
  service.worker(first).signal(SIGTERM);
  EXPECT_EQ(service.worker(first).wait(), 0);
  EXPECT_TRUE(wait_until([&] { return service.get_run(run_id).state() == v1::QUEUED; }, std::chrono::seconds(5)));

  service.start_worker("second");
  const v1::Run run = service.wait_final(run_id, std::chrono::seconds(30));
  EXPECT_EQ(run.state(), v1::SUCCEEDED) << run.error();
  EXPECT_NE(service.worker_log("second").find("event=resumed run=" + std::to_string(run_id)), std::string::npos);
  std::string csv, err;
  ASSERT_EQ(service.run_cli({"series", std::to_string(run_id)}, &csv, &err), 0) << err;
  EXPECT_EQ(csv, local.series_csv);
}

// A worker stopped while its AcquireJob long-poll waits: the server notices
// the call ended when a run arrives, gives the lease back at once instead of
// holding it for a worker that is gone until the lease expires (60 s here),
// and the next worker runs it.
TEST(WorkerShutdown, ARunGrantedToAStoppedWorkersAcquireCallIsGivenBackAtOnce) {
  ServiceHarness service(ServerFlags{60000, 250, 100, {}});
  const std::int64_t case_id = service.create_case(source_path("examples/propeller_open_water.yaml"));
  // A probe no worker here can run (openfoam, 64 ranks): its waiting_for
  // names the workers the server has seen, which it records when an
  // AcquireJob call arrives, so it tells when the idle worker's call waits.
  std::string probe_id, err;
  ASSERT_EQ(service.run_cli({"submit", std::to_string(case_id), "--backend", "openfoam", "--ranks", "64"}, &probe_id,
                            &err), 0) << err;
  // A 5 s long-poll: the server is still waiting on it after the worker exits.
  const std::size_t idle = service.start_worker("idle", {"--acquire-wait-ms", "5000"});
  ASSERT_TRUE(wait_until([&] {
    return service.get_run(std::stoll(probe_id)).waiting_for().find("none of the 1 worker") != std::string::npos;
  }, std::chrono::seconds(10))) << service.get_run(std::stoll(probe_id)).waiting_for();
  service.worker(idle).signal(SIGTERM);
  EXPECT_EQ(service.worker(idle).wait(), 0);
  const std::int64_t run_id = service.submit(case_id);
  service.start_worker("next");
  const v1::Run run = service.wait_final(run_id, std::chrono::seconds(30));
  EXPECT_EQ(run.state(), v1::SUCCEEDED) << run.error();
  std::string events;
  ASSERT_EQ(service.run_cli({"show", std::to_string(run_id)}, &events, &err), 0) << err;
  EXPECT_NE(events.find("acquire call ended before the lease reached it"), std::string::npos) << events;
}

}  // namespace
}  // namespace seaprop::testing
