// Data-parallel training over libtorch's c10d: one process per rank, joined
// through a TCPStore rendezvous and talking over Gloo. The training loop
// averages gradients, losses and BatchNorm running statistics across the
// ranks in a few flat buffers each step; the quantiser gathers every rank's
// latents so that its EMA codebook stays the same everywhere.
#pragma once

#include <torch/torch.h>

#include <atomic>
#include <memory>
#include <string>
#include <functional>
#include <thread>
#include <vector>

#include "training/training_run.h"

namespace c10d {
class Store;
class ProcessGroup;
}  // namespace c10d

namespace c2g2 {

class DataParallelGroup {
 public:
  // Joins the group: rank 0 hosts the rendezvous at master_addr:master_port,
  // the others connect to it. Throws kInvalidArgument for a bad rank or
  // world size and kIo naming the address when the rendezvous cannot be
  // reached (or hosted) within options.timeout_seconds.
  explicit DataParallelGroup(const DataParallelOptions& options);
  ~DataParallelGroup();
  DataParallelGroup(const DataParallelGroup&) = delete;
  DataParallelGroup& operator=(const DataParallelGroup&) = delete;

  int rank() const { return options_.rank; }
  int size() const { return options_.world_size; }

  // Averages the tensors (float32 or float64, any shapes) across the ranks in place,
  // flattened into buffers of at most kDataParallelBucketBytes each.
  void average(const std::vector<torch::Tensor>& tensors);
  // dim-0 concatenation of every rank's `local` in rank order; the ranks'
  // tensors must have the same shape and dtype.
  torch::Tensor gather_rows(const torch::Tensor& local);
  // Sum across the ranks in place (float32 or float64).
  void sum(torch::Tensor& tensor);
  // Rank 0's bytes on every rank.
  std::string broadcast_bytes(const std::string& bytes);
  void barrier();
  // Best effort, before this rank gives up: the other ranks name it and the
  // reason when their next collective fails.
  void report_failure(const std::string& message) noexcept;
  // Wall time spent in collectives so far (waiting for the others included).
  double communication_seconds() const { return communication_seconds_; }

 private:
  void run(const std::function<void()>& collective, const char* what);
  [[noreturn]] void fail_collective(const char* what, const std::string& cause);
  std::string failed_ranks();

  DataParallelOptions options_;
  c10::intrusive_ptr<c10d::Store> store_, heartbeat_store_;
  c10::intrusive_ptr<c10d::ProcessGroup> group_;
  // Where the collectives' tensors go: the GPU for NCCL, which reduces only
  // GPU tensors (CPU ones are copied there and back); else where they are.
  torch::Device device_ = torch::kCPU;
  double communication_seconds_ = 0.0;
  std::atomic<bool> stopping_{false};
  std::thread heartbeat_;
};

}  // namespace c2g2
