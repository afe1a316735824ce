// Runs generation jobs one at a time on a thread of its own, with its own
// c2g2_session made from the shared model, so the UI thread never waits for
// the sampler: it starts a job, reads progress, may cancel, and polls for the
// result once per frame.
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "document/generation_job.h"

namespace c2g2::viewer {

class GenerationWorker {
 public:
  static constexpr int32_t kSpeechSampleRate = 16000;

  // Throws std::runtime_error when the session cannot be made.
  explicit GenerationWorker(ModelHandle model);
  // Cancels a running job and waits for the thread to end.
  ~GenerationWorker();
  GenerationWorker(const GenerationWorker&) = delete;
  GenerationWorker& operator=(const GenerationWorker&) = delete;

  // The model's pose_dim and the frames of a take of the loaded speech (0 without speech).
  TakeShape take_shape() const;

  // Decodes `path` into the worker's session, unless it is already the
  // speech. Throws std::runtime_error naming the file when it cannot be
  // decoded, or while the worker is busy (a job runs or its result waits).
  // A job decodes its own speech when it differs; call this first to learn
  // the take shape and the samples.
  void load_speech(const std::string& path);
  // The speech as 16 kHz mono samples (for waveform, onsets and playback);
  // empty until speech is loaded. Stays valid after the speech changes.
  std::shared_ptr<const std::vector<float>> speech_samples() const;
  std::string speech_path() const;

  // Starts `job`. Throws std::runtime_error when busy or when the job lacks
  // what its kind needs (a source motion to in-between, a character).
  void start(GenerationJob job);
  // From start() until poll() has handed the result over.
  bool busy() const { return busy_.load(); }
  // Sampler steps done / total of the running job, in [0, 1]; 1 once it has finished.
  float progress() const;
  // Asks the running job to stop (within one sampler step); it then ends as
  // cancelled. Does nothing when no job runs. Never blocks on the sampler.
  void cancel();
  // The finished job's result, once, or nothing while it runs (or when idle).
  std::optional<GenerationResult> poll();

 private:
  void thread_main();
  GenerationResult run(const GenerationJob& job);
  void use_speech(const std::string& path);
  static int32_t on_progress(int64_t done, int64_t total, void* user_data);

  const ModelHandle model_;
  int32_t pose_dim_ = 0;
  // Used only by whoever holds busy_ (the thread during a job), except for
  // c2g2_session_cancel, which any thread may call at any time.
  const SessionHandle session_;

  mutable std::mutex mutex_;  // guards everything below but the atomics
  std::condition_variable wake_;
  std::optional<GenerationJob> pending_;
  std::optional<GenerationResult> result_;
  bool stopping_ = false;
  std::string speech_path_;
  std::shared_ptr<const std::vector<float>> speech_samples_;
  int64_t take_frames_ = 0;

  std::atomic<bool> busy_{false};
  std::atomic<bool> cancel_requested_{false};  // for the job of the current busy_ period
  std::atomic<int64_t> steps_done_{0};
  std::atomic<int64_t> steps_total_{0};
  std::thread thread_;  // last: starts after everything it uses exists
};

}  // namespace c2g2::viewer
