// Fork-join parallelism at the grain of one network evaluation (a few ms, cut
// into ~40 phases by barriers). The caller is member 0; the other members are
// persistent threads that spin between jobs, because the sampler's next call
// comes within microseconds, and sleep once it does not.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace c2g2::sampler::kernels {

// A reusable barrier for a fixed set of threads that spins (then yields, so a
// loaded machine still makes progress).
class SpinBarrier {
 public:
  explicit SpinBarrier(int participants) : participants_(participants) {}
  SpinBarrier(const SpinBarrier&) = delete;
  SpinBarrier& operator=(const SpinBarrier&) = delete;

  void arrive_and_wait();

 private:
  const int participants_;
  std::atomic<int> arrived_{0};
  std::atomic<uint32_t> phase_{0};
};

class ThreadTeam {
 public:
  explicit ThreadTeam(int size);
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  int size() const { return size_; }

  // Runs job(member) for every member 0..size−1 and returns when all are done.
  // The job must not throw. Not reentrant.
  template <class Job>
  void run(Job& job) {
    run_erased(&job, [](void* j, int member) { (*static_cast<Job*>(j))(member); });
  }

 private:
  void run_erased(void* job, void (*invoke)(void*, int));
  void worker_loop(int member);

  const int size_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<uint64_t> generation_{0};
  std::atomic<int> finished_{0};
  std::atomic<bool> stop_{false};
  void* job_ = nullptr;
  void (*invoke_)(void*, int) = nullptr;
};

}  // namespace c2g2::sampler::kernels
