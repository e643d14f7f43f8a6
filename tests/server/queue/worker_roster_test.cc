// What a QUEUED run waits for, from the workers seen lately.
#include "server/queue/worker_roster.h"

#include <gtest/gtest.h>

#include <atomic>

namespace seaprop::server {
namespace {

struct FakeClock {
  std::atomic<int64_t> ms{5'000'000};
  WorkerRoster::Clock fn() {
    return [this] { return ms.load(); };
  }
};

WorkerOffer builtin_worker(const std::string& id) { return WorkerOffer{id, {"ad", "blade"}, "v", 1, {}}; }

WorkerOffer cfd_worker(const std::string& id, int ranks) {
  WorkerOffer o = builtin_worker(id);
  o.backends = {{"builtin", {"ad", "blade"}, 1}, {"openfoam", {"ad"}, ranks}};
  return o;
}

RunRecord queued_run(RunBackend backend, const std::string& model = "ad") {
  RunRecord r;
  r.state = RunState::kQueued;
  r.model = model;
  r.backend = std::move(backend);
  return r;
}

TEST(WorkerRoster, SaysWhatARunNoWorkerCanTakeWaitsFor) {
  FakeClock clock;
  WorkerRoster roster(60000, clock.fn());
  const RunRecord cfd4 = queued_run({"openfoam", "coarse", 4});
  EXPECT_EQ(roster.waiting_for(cfd4),
            "a worker with backend openfoam (model ad) and >= 4 ranks: no worker seen in the last 60 s");
  roster.saw(builtin_worker("a"));
  roster.saw(cfd_worker("b", 2));
  EXPECT_EQ(roster.waiting_for(cfd4),
            "a worker with backend openfoam (model ad) and >= 4 ranks: none of the 2 workers seen in the last 60 s has it");
  EXPECT_EQ(roster.waiting_for(queued_run({"openfoam", "coarse", 2})), "");
  EXPECT_EQ(roster.waiting_for(queued_run({"openfoam", "coarse", 1}, "blade")),
            "a worker with backend openfoam (model blade): none of the 2 workers seen in the last 60 s has it");
  RunRecord running = cfd4;
  running.state = RunState::kRunning;
  EXPECT_EQ(roster.waiting_for(running), "");
}

TEST(WorkerRoster, AWorkerUnseenForTheWindowNoLongerCountsUnlessItsHeartbeatsKeepItSeen) {
  FakeClock clock;
  WorkerRoster roster(60000, clock.fn());
  roster.saw(cfd_worker("busy", 8));
  roster.saw(cfd_worker("gone", 8));
  const RunRecord cfd = queued_run({"openfoam", "fine", 8});
  clock.ms += 50000;
  roster.touch("busy");  // heartbeats of the run it is on
  clock.ms += 50000;     // "gone" last seen 100 s ago, "busy" 50 s ago
  EXPECT_EQ(roster.waiting_for(cfd), "");
  clock.ms += 20000;
  EXPECT_EQ(roster.waiting_for(cfd),
            "a worker with backend openfoam (model ad) and >= 8 ranks: no worker seen in the last 60 s");
}

TEST(WorkerRoster, StaysBoundedDroppingTheLongestUnseen) {
  FakeClock clock;
  WorkerRoster roster(3'600'000, clock.fn());
  roster.saw(cfd_worker("first", 4));
  for (std::size_t i = 0; i < WorkerRoster::kMaxWorkers; ++i) {
    clock.ms += 1;
    roster.saw(builtin_worker("w" + std::to_string(i)));
  }
  // The only CFD worker was the longest unseen and is dropped: nobody offers openfoam now.
  EXPECT_NE(roster.waiting_for(queued_run({"openfoam", "coarse", 1})), "");
  EXPECT_EQ(roster.waiting_for(queued_run({"builtin", "", 1})), "");
}

}  // namespace
}  // namespace seaprop::server
