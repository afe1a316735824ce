// A live stream: speech pushed as it arrives, gestures read back a bounded
// time later. The stream works in hops of plan.hop_frames frames; a hop is
// due when the speech reaches the look-ahead past its first frame (and its
// own frames' end). Each hop samples one window reaching plan.window_reach
// frames past the frames emitted (silence past the speech it waited for),
// with the frames already emitted kept (sampler/rolling_window.h), and emits
// its first frames, blended from the guess the hop before made of them; the
// rest of the window is its guess for the next hop. A stream starts from the
// rest pose as its guess, or from the poses start_from() gives. What is
// emitted never changes, and it depends only on the speech, the options and
// the seed: not on chunk sizes, timing or which thread computes the hops.
// With a speaker reference (set_reference) every hop also decodes its window
// through the speaker decoder, and real-length frames are kept beside the
// directions, blended at the joins with the same weights.
//
// Threads: push and end_speech from one thread (the audio thread), reads
// from any, and the hops either by the host (process(), e.g. from an engine's
// job system) or by the stream's own worker (start_worker()). Every member
// is safe to call from any thread; reset() and the destructor stop a hop in
// flight within one sampler step.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/error.h"
#include "engine/gesture_engine.h"
#include "stream/live_speech.h"
#include "stream/stream_plan.h"

namespace c2g2 {

namespace sampler {
class RollingSampler;
struct RollingWindow;
struct RollingResult;
}

// What a stream reports for gameplay, in the order it happens.
struct StreamEvent {
  enum class Kind {
    kStroke,       // a gesture stroke ends (a motion beat, motion/motion_beats.h)
    kSpeechOnset,  // an onset of the speech a hop heard, in the frames it emitted (audio/onset_detection.h)
  };
  Kind kind = Kind::kStroke;
  int64_t frame = 0;
  double seconds = 0;
};

// The name reports and exported markers give the kind: "stroke", "speech_onset".
const char* event_kind_name(StreamEvent::Kind kind);

struct StreamStats {
  int64_t hops = 0;                // hops emitted since the start or the last reset
  int64_t cancelled_hops = 0;      // stopped by reset, stop_worker or destruction
  double compute_seconds = 0;      // spent sampling (and speaker-decoding) those hops
  int64_t speech_samples = 0;      // 16 kHz samples received
  int64_t frames_ready = 0;
};

class GestureStream {
 public:
  // Called on the computing thread after a hop with the frames now readable.
  using ReadyFn = std::function<void(int64_t frames_ready)>;

  GestureStream(std::shared_ptr<const GestureModel> model, const StreamOptions& options);
  ~GestureStream();
  GestureStream(const GestureStream&) = delete;
  GestureStream& operator=(const GestureStream&) = delete;

  const StreamPlan& plan() const { return plan_; }
  const GestureModel& model() const { return *model_; }
  int64_t pose_dim() const { return pose_dim_; }

  // Speech in (live_speech.h says what is refused). Never computes. Also
  // refused, with the reason, once the worker thread has stopped on an error
  // (until reset()).
  void push(const float* interleaved, int64_t frames, int sample_rate, int channels);
  void push(const int16_t* interleaved, int64_t frames, int sample_rate, int channels);
  // The speech is over: the last frames are sampled with silence after it.
  void end_speech();
  // Back to the start for the next line: speech, poses and hop count cleared
  // (a hop in flight is dropped); the options and the worker stay.
  void reset();

  // A keyframe: the stream passes exactly through `unit_pose` (pose_dim unit
  // direction vectors) at `frame`, leading into and out of it over
  // plan.generation.pin_radius frames, as offline pins do. The frame must not
  // have been emitted yet (kInvalidArgument); the frames before it lead into
  // it as far as the hops that are still to come reach it (hop + look-ahead
  // frames ahead). A second keyframe at a frame replaces the first.
  void insert_keyframe(int64_t frame, const std::vector<float>& unit_pose);
  // The line starts from the character's pose: frames 0 .. n − 1 are
  // `unit_frames` (n × pose_dim unit direction vectors, 1 ≤ n ≤
  // kMaxStreamStartFrames), the motion continues from them as an offline
  // window continues from its seed, and the frames before the stream hold
  // the first of them (instead of the rest pose). Only before the first hop
  // (kInvalidArgument after it); reset() goes back to the rest pose.
  void start_from(const std::vector<float>& unit_frames);

  // Real-length output: `speaker` (one frame of real-length bone vectors of
  // the model's skeleton; the model needs its speaker decoder,
  // kModelIncompatible without) conditions the speaker decoder, which every
  // hop runs on its window's latents; the rest pose or start poses the stream
  // starts from are decoded from their latents too. Only before the first
  // hop (start poses may come first; kInvalidArgument after it): a hop in
  // flight is dropped and computed again. reset() keeps the reference.
  void set_reference(const SpeakerProfile& speaker);
  void clear_reference();  // as set_reference, only before the first hop
  bool has_reference() const;

  // Runs every hop that is due on the calling thread; returns the frames
  // readable. kInvalidArgument while the worker runs.
  int64_t process();
  // process() for several streams at once, without workers (kInvalidArgument
  // otherwise, or for a stream listed twice), until none has a hop due: the
  // hops due together of streams that sample alike (one model, the same
  // steps, guidance, kernels, precision, device and threads) run as one
  // batch through one network call a step. Each stream's motion is what its
  // own process() computes (to the last bit with the fused float32 kernels).
  // Returns the hops computed.
  static int64_t process_together(const std::vector<GestureStream*>& streams);
  void start_worker();
  void stop_worker();  // waits for the hop in flight to stop
  bool worker_running() const;

  // Before start_worker or process; null removes it.
  void set_ready_callback(ReadyFn callback);

  int64_t frames_ready() const;
  // How far behind the speech clock a reader finds its poses ready: the
  // latency setting, one frame (read_time blends towards the next frame),
  // the longest chunk pushed (a hop waits for the chunk that completes its
  // speech) and twice the slowest hop's compute, for hops slower than any
  // so far. Both measures are kept since creation (a first hop on silence,
  // run by the constructor, starts the hops' and pays the one-time costs
  // there instead of at the start of the speech).
  double playback_delay_seconds() const;
  // The first frame still kept (older ones are dropped after plan.history_frames).
  int64_t first_kept_frame() const;
  // end_speech() was called and every frame of the speech is readable.
  bool finished() const;
  // Unit direction vectors (pose_dim floats) of frame `frame`, or at
  // `seconds` (linear between frames; a finished stream holds its last
  // frame to the end of the speech). kNotReady past the frames ready,
  // kInvalidArgument before the frames kept.
  void read_frame(int64_t frame, float* unit_dirs) const;
  void read_time(double seconds, float* unit_dirs) const;
  // The real-length bone vectors of a frame or a time, as read_frame and
  // read_time give the directions; kInvalidArgument without a reference.
  void read_frame_real(int64_t frame, float* bone_vectors) const;
  void read_time_real(double seconds, float* bone_vectors) const;
  StreamStats stats() const;
  // The oldest event not taken yet, if any, in the order they were found:
  // a hop's speech onsets as it emits the frames they fall in, strokes one
  // frame after they end. At most kMaxStreamEvents wait (older ones are
  // dropped).
  std::optional<StreamEvent> poll_event();

 private:
  struct Hop;
  template <class Sample>
  void push_chunk(const Sample* interleaved, int64_t frames, int sample_rate, int channels);
  int64_t due_sample_locked() const;  // the speech the next hop waits for
  Hop next_hop_locked() const;        // what the next hop samples, from the stream as it is
  bool hop_due_locked() const;
  int64_t speech_frames_locked() const;  // frames the speech received covers, rounded up
  bool run_hop();
  // Samples the hops of streams that sample alike as one batch and emits
  // each; returns the hops emitted (none when the batch was cancelled).
  static int64_t run_batch(const std::vector<std::pair<GestureStream*, const Hop*>>& batch);
  std::optional<Hop> take_due_hop();  // the next hop if one is due
  bool hop_wanted(const Hop& hop) const;  // neither stopped nor reset since the hop was taken
  void count_cancelled_hop();
  // Emits a sampled hop (false: the stream was reset meanwhile, the hop is dropped).
  bool complete_hop(const Hop& hop, const sampler::RollingResult& sampled, std::chrono::steady_clock::time_point started);
  bool samples_like(const GestureStream& other) const;  // their hops can share a batch
  void warm_up();
  void worker_loop();
  void find_strokes_locked();
  void push_event_locked(StreamEvent event);
  // Moves the new frames (the window's rows from `known` on) through its keyframes.
  void hit_keyframes(const sampler::RollingWindow& window, std::vector<float>& fresh) const;
  // kWindowFrames rows of the rest latent: the window of a stream that starts at rest.
  std::vector<float> rest_window_latents() const;
  // The real-length frames of a window the stream holds before its first hop
  // (its first kSeedFrames rows before frame 0), with the reference.
  std::vector<float> decode_held_locked(const std::vector<float>& latents) const;
  // Before the first hop the real-length frames are those of the window the
  // stream holds (`decoded`): its start frames, and its guess after them.
  void hold_real_frames_locked(const std::vector<float>& decoded);
  void change_reference(std::vector<float> reference);
  // The frames a read of `real` output gives (throws for real-length without a reference).
  const std::vector<float>& read_history_locked(bool real) const;
  void read_frame_locked(bool real, int64_t frame, float* out) const;
  void read_time_locked(bool real, double seconds, float* out) const;
  // A pose's unit direction vectors checked as a keyframe's and the mean pose taken off.
  std::vector<float> model_space_pose(const std::vector<float>& unit_pose, const std::string& name) const;
  void check_worker_locked() const;  // throws why the worker stopped, if it did
  [[noreturn]] void fail_not_ready(int64_t frame, const std::string& what) const;

  std::shared_ptr<const GestureModel> model_;
  const StreamPlan plan_;
  const int64_t pose_dim_;
  std::vector<float> mean_;
  std::unique_ptr<sampler::RollingSampler> sampler_;
  const int64_t latent_dim_;

  mutable std::mutex mutex_;  // everything below but the atomics
  std::condition_variable wake_;
  LiveSpeech speech_{"stream speech"};
  bool speech_ended_ = false;
  std::vector<float> history_;         // model-space frames [history_first_, emitted_)
  std::vector<float> latent_history_;  // their sampled latents
  int64_t history_first_ = 0;
  int64_t emitted_ = 0;
  // The last hop's guess of the frames after emitted_; a stream starts from
  // the rest pose (or its start poses, held), so its first frames blend out of it.
  std::vector<float> provisional_;
  // What the frames before the stream hold: the rest pose, or the first start pose.
  std::vector<float> before_pose_;    // model space
  std::vector<float> before_latent_;  // its latent
  std::map<int64_t, std::vector<float>> keyframes_;  // frame → model-space pose, not emitted yet
  // The latents of the window start_from() encoded (empty: the stream starts at rest).
  std::vector<float> start_latents_;
  // Real-length output: the reference frame (empty: none), the real-length
  // frames beside history_ and provisional_, and those of the rest window
  // (for reset()); all empty without a reference.
  std::vector<float> reference_;
  std::vector<float> real_history_;
  std::vector<float> real_provisional_;
  std::vector<float> rest_real_;
  StreamStats stats_;  // hops and compute; speech_samples and frames_ready are filled in by stats()
  // Since creation: reset() keeps them, they are the machine's and the source's.
  double slowest_hop_seconds_ = 0;
  double longest_chunk_seconds_ = 0;
  ReadyFn ready_;
  std::optional<Error> worker_failure_;
  std::deque<StreamEvent> events_;
  int64_t next_stroke_candidate_ = 2;  // frames before it have been looked at

  std::mutex process_mutex_;  // one hop at a time
  // Bumped by reset() and a change of reference: a hop of an older epoch is dropped.
  std::atomic<uint64_t> epoch_{0};
  std::atomic<bool> stop_{false};
  std::thread worker_;
};

}  // namespace c2g2
