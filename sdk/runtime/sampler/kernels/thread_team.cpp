#include "sampler/kernels/thread_team.h"

#include <chrono>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace c2g2::sampler::kernels {
namespace {

// Spins (~17 ns each) of a waiting thread before it starts yielding its core:
// the partner is normally microseconds away, unless the machine is loaded and
// it waits for that very core.
constexpr int kSpinsBeforeYield = 1024;
// How long an idle worker spins for the next job before it sleeps.
constexpr auto kIdleSpin = std::chrono::milliseconds(1);

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

template <class Done>
void spin_until(Done done) {
  for (int i = 0; !done(); ++i) {
    if (i < kSpinsBeforeYield)
      cpu_relax();
    else
      std::this_thread::yield();
  }
}

}  // namespace

void SpinBarrier::arrive_and_wait() {
  if (participants_ == 1) return;
  // Read the phase before arriving: it cannot advance until this thread has.
  const uint32_t phase = phase_.load(std::memory_order_relaxed);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) == participants_ - 1) {
    arrived_.store(0, std::memory_order_relaxed);
    phase_.store(phase + 1, std::memory_order_release);
  } else {
    spin_until([&] { return phase_.load(std::memory_order_acquire) != phase; });
  }
}

ThreadTeam::ThreadTeam(int size) : size_(size < 1 ? 1 : size) {
  workers_.reserve(size_ - 1);
  for (int member = 1; member < size_; ++member) workers_.emplace_back([this, member] { worker_loop(member); });
}

ThreadTeam::~ThreadTeam() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_.store(true, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadTeam::run_erased(void* job, void (*invoke)(void*, int)) {
  if (size_ == 1) {
    invoke(job, 0);
    return;
  }
  job_ = job;
  invoke_ = invoke;
  finished_.store(0, std::memory_order_relaxed);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  invoke(job, 0);
  spin_until([&] { return finished_.load(std::memory_order_acquire) == size_ - 1; });
}

void ThreadTeam::worker_loop(int member) {
  uint64_t seen = 0;
  for (;;) {
    const auto give_up = std::chrono::steady_clock::now() + kIdleSpin;
    for (int i = 0; generation_.load(std::memory_order_acquire) == seen; ++i) {
      cpu_relax();
      if (i % 1024 == 0 && std::chrono::steady_clock::now() > give_up) {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return generation_.load(std::memory_order_acquire) != seen; });
        break;
      }
    }
    seen = generation_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_relaxed)) return;
    invoke_(job_, member);
    finished_.fetch_add(1, std::memory_order_release);
  }
}

}  // namespace c2g2::sampler::kernels
