// CommitPool: the threads that run PushSamples' commits.
//
// PushSamples is a callback (reactor) method so that a stream's next batch is
// received and parsed while its last one commits. Reactions must not block,
// and a commit waits for an fsync (2-8 ms with synchronous=FULL), so the
// reactors hand their commits to these threads. A stream has at most one
// commit task queued or running, so the pool's size bounds how many streams
// commit at once; their batches share transactions (GroupCommit).
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace seaprop::server {

class CommitPool {
 public:
  explicit CommitPool(int threads);
  // Runs the tasks already posted, then joins the threads.
  ~CommitPool();
  CommitPool(const CommitPool&) = delete;
  CommitPool& operator=(const CommitPool&) = delete;

  void post(std::function<void()> task);

 private:
  void run();

  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> tasks_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace seaprop::server
