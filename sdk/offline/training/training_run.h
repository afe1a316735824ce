// What a caller sets for a training run and what it gets back; torch-free,
// so the command line and the C ABI can use it.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "core/limits.h"

namespace c2g2 {

struct TrainingProgress {
  int64_t step = 0, total_steps = 0;  // steps done so far, of all
  int64_t epoch = 0;
  double loss = 0.0;                  // mean over the last log interval
  double seconds = 0.0;               // wall time of this run so far
};

// One rank of a data-parallel run (training/data_parallel.h); world_size 1
// trains in this process alone. The recipe's batch_size is the global batch:
// each rank takes batch_size / world_size clips of it.
struct DataParallelOptions {
  int rank = 0, world_size = 1;
  std::string master_addr = "127.0.0.1";  // where rank 0 hosts the rendezvous
  int master_port = 29500;
  // How long a collective or the rendezvous waits for the other ranks.
  double timeout_seconds = kDefaultTrainingTimeoutSeconds;
  int local_rank = 0;  // this process's index on its machine (LOCAL_RANK)
  // The ranks train on GPUs: they talk over NCCL where the build's libtorch
  // has it (C2G2_HAVE_NCCL), else over Gloo.
  bool cuda = false;
};

class DataParallelGroup;

struct TrainingRunOptions {
  std::string work_dir;  // log and checkpoint files go here
  bool resume = true;    // continue from work_dir's checkpoint when there is one
  // Stop (with a checkpoint) once this many steps are done; 0 runs to the end.
  // An interrupted run continues later with resume.
  int64_t stop_after_steps = 0;
  std::function<void(const TrainingProgress&)> progress;
  const std::atomic<int>* cancel = nullptr;  // non-zero: checkpoint and throw kCancelled
  // Data-parallel training: the joined group (null: one process). Only rank
  // 0 writes the log and checkpoints; a cancel on any rank stops every rank
  // after the step under way.
  DataParallelGroup* group = nullptr;
};

struct TrainingRunReport {
  int64_t steps_done = 0, total_steps = 0;
  bool finished = false;
  bool resumed = false;
  int64_t resumed_from_step = 0;
  double final_loss = 0.0;       // mean of the last log interval
  double validation_loss = -1.0; // at the end; −1 without a validation split
  double seconds = 0.0;
  // Data-parallel runs: wall time spent in the per-step all-reduce (waiting
  // for the slowest rank included) and the quantiser's gathers.
  double communication_seconds = 0.0;
};

}  // namespace c2g2
