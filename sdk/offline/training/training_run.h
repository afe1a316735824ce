// What a caller sets for a training run and what it gets back; torch-free,
// so the command line and the C ABI can use it.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

namespace c2g2 {

struct TrainingProgress {
  int64_t step = 0, total_steps = 0;  // steps done so far, of all
  int64_t epoch = 0;
  double loss = 0.0;                  // mean over the last log interval
  double seconds = 0.0;               // wall time of this run so far
};

struct TrainingRunOptions {
  std::string work_dir;  // log and checkpoint files go here
  bool resume = true;    // continue from work_dir's checkpoint when there is one
  // Stop (with a checkpoint) once this many steps are done; 0 runs to the end.
  // An interrupted run continues later with resume.
  int64_t stop_after_steps = 0;
  std::function<void(const TrainingProgress&)> progress;
  const std::atomic<int>* cancel = nullptr;  // non-zero: checkpoint and throw kCancelled
};

struct TrainingRunReport {
  int64_t steps_done = 0, total_steps = 0;
  bool finished = false;
  bool resumed = false;
  int64_t resumed_from_step = 0;
  double final_loss = 0.0;       // mean of the last log interval
  double validation_loss = -1.0; // at the end; −1 without a validation split
  double seconds = 0.0;
};

}  // namespace c2g2
