// Live mode's driver: a speech line played as if it were live. A thread of
// its own feeds the speech to a c2g2_stream in 20 ms chunks at the clock's
// pace (or `speed` times faster, for tests), each chunk once its last sample
// has been "spoken"; the stream's own worker computes the hops; the job
// records when each chunk arrived and when each frame became readable, so
// the UI can show the latency as it is measured. No window, no GL: the UI
// reads progress() and poses once per frame.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "document/document.h"

namespace c2g2::viewer {

struct LiveStreamSettings {
  double lookahead_seconds = 0.5;  // 0 .. 2 s (c2g2_stream_options)
  int32_t hop_frames = 2;          // 1 .. 30
  int64_t steps = 10;              // DDIM steps per hop
  uint64_t seed = 10;
  double ddim_eta = 0.0;
  std::optional<double> guidance_scale;  // empty: the model's own
  Precision precision = Precision::kDefault;
  // Speech seconds fed per clock second: 1 is real time; more runs the line
  // faster (tests), and every time the job reports is on this speech clock.
  double speed = 1.0;
};

// The latencies measured so far, in seconds of the speech clock: per frame,
// from the arrival of its first sample to its pose being readable.
struct LatencySummary {
  size_t frames = 0;  // frames measured; the numbers below are NaN without any
  double now;         // the newest frame's
  double p50;
  double p95;
  double max;
};
LatencySummary summarize_latencies(const std::vector<double>& latencies);

// What the job has done so far, copied out for the UI.
struct LiveStreamProgress {
  double clock_seconds = 0.0;      // the speech clock: how much of the line has been spoken
  double received_seconds = 0.0;   // speech pushed into the stream
  int64_t frames_ready = 0;        // frames 0 .. frames_ready - 1 are readable
  std::vector<double> latencies;   // one per ready frame (LatencySummary)
  std::vector<double> strokes;     // seconds of the gesture strokes the stream reported, ascending
  std::vector<double> onsets;      // seconds of the speech onsets the stream heard, ascending
  bool finished = false;           // every frame of the line is readable and every event taken
  std::string error;               // the stream failed: the SDK's message (the job then stops)
};

class LiveStreamJob {
 public:
  static constexpr int32_t kSampleRate = 16000;
  static constexpr int64_t kChunkSamples = kSampleRate / 50;  // 20 ms

  // Creates the stream from `model` and starts feeding `speech` (16 kHz mono)
  // at once. Throws std::runtime_error with the SDK's message when the
  // settings do not fit the model (a look-ahead with the hop beyond 2 s, ...)
  // or the speech is empty.
  LiveStreamJob(ModelHandle model, std::shared_ptr<const std::vector<float>> speech, const LiveStreamSettings& settings);
  // Stops feeding (the line is abandoned) and the stream's worker.
  ~LiveStreamJob();
  LiveStreamJob(const LiveStreamJob&) = delete;
  LiveStreamJob& operator=(const LiveStreamJob&) = delete;

  const LiveStreamSettings& settings() const { return settings_; }
  double fps() const { return fps_; }
  double duration_seconds() const { return double(speech_->size()) / kSampleRate; }
  // Frames the whole line gives: its samples at the model's fps, rounded up.
  int64_t line_frames() const { return line_frames_; }
  // c2g2_stream_latency_seconds: the look-ahead, and at least the hop.
  double latency_setting_seconds() const { return latency_setting_; }

  LiveStreamProgress progress() const;
  double clock_seconds() const;
  // The pose of `frame`, or nothing while it is not computed yet.
  std::optional<Pose> read_frame(int64_t frame) const;
  // The same pose as a one-frame unit motion (to retarget for the viewport);
  // empty while it is not computed yet.
  MotionHandle frame_motion(int64_t frame) const;
  // Once finished: the line as a unit motion of `frames` frames (the
  // document's take length, which covers at least the line): the frames
  // streamed, the last one held to the end. Throws before the job finished.
  MotionHandle motion(int64_t frames) const;

 private:
  struct StreamDeleter {
    void operator()(c2g2_stream* stream) const { c2g2_stream_destroy(stream); }
  };
  struct Arrival {
    int64_t end_sample;    // samples pushed once the chunk was in
    double clock_seconds;  // when it was pushed
  };

  void feed();
  bool wait_until_clock(double seconds);  // false when asked to stop
  void take_events();
  void fail(const std::string& message);
  MotionHandle make_motion(const std::vector<float>& dirs, int64_t frames) const;
  static void on_ready(int64_t frames_ready, void* self);

  const LiveStreamSettings settings_;
  const std::shared_ptr<const std::vector<float>> speech_;
  std::string skeleton_;
  double fps_ = 15.0;
  int32_t pose_dim_ = 0;
  int64_t line_frames_ = 0;
  double latency_setting_ = 0.0;
  std::chrono::steady_clock::time_point start_;

  mutable std::mutex mutex_;  // guards everything below but the stream and the atomics
  std::condition_variable wake_;
  bool stopping_ = false;
  std::vector<Arrival> arrivals_;
  std::vector<double> latencies_;
  std::vector<double> strokes_;
  std::vector<double> onsets_;
  std::string error_;

  std::atomic<bool> finished_{false};
  std::unique_ptr<c2g2_stream, StreamDeleter> stream_;
  std::thread feeder_;  // last: starts once everything it uses exists
};

}  // namespace c2g2::viewer
