// The one front door to generation, for the C ABI, the command line and any
// C++ host: a model, the speech, the sticky options, seed poses, the speaker
// reference and keyframe pins, and the runs. Every option and input is
// checked here as it enters (with the checks of sampler/generation_plan.h),
// and each run checks them all once more into its plan. Torch-free.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "audio/waveform.h"
#include "engine/gesture_engine.h"
#include "motion/motion.h"
#include "motion/speaker_profile.h"

namespace c2g2 {

// (steps done, steps total) over the whole run; return false to cancel.
using RunProgress = std::function<bool(int64_t done, int64_t total)>;

// The compute threads of sessions that set none (0 = all cores, the initial
// value); c2g2_set_compute_threads.
void set_default_session_threads(int threads);
int default_session_threads();

// Used by one thread at a time, except cancel(), which any thread may call.
class GestureSession {
 public:
  explicit GestureSession(std::shared_ptr<const GestureModel> model);

  const GestureModel& model() const { return *model_; }

  // 16 kHz mono, not empty (as the speech loaders of audio/ give it).
  void set_speech(Waveform speech);
  bool has_speech() const { return speech_.has_value(); }
  const Waveform& speech() const;  // kInvalidArgument when none was set
  int64_t take_frame_count() const;

  // Sticky settings, used by every run that passes none of its own.
  void set_sampler(std::optional<SamplerKind> sampler);
  void set_steps(int64_t steps);
  void set_ddim_eta(std::optional<double> eta);
  void set_guidance_scale(std::optional<double> scale);
  void set_seed(std::optional<uint64_t> seed);
  void set_as_run(bool as_run);
  void set_fast_kernels(bool enabled);
  void set_isa(std::optional<sampler::kernels::Isa> isa);  // empty = no cap of the session's own
  // empty = $C2G2_PRECISION, else float32
  void set_precision(std::optional<sampler::kernels::Precision> precision);
  void set_device(ComputeDevice device);
  void set_pin_radius(int64_t radius);
  // 0 = all cores, -1 = default_session_threads().
  void set_threads(int threads);
  const RunSettings& settings() const { return options_; }

  // Unit direction vectors of the model's seed frames; empty = the mean pose.
  void set_seed_poses(std::vector<float> poses);
  // The first seed frames of a unit motion of the model's skeleton.
  void set_seed_poses_from_motion(const Motion& motion);
  // A speaker of the model's skeleton; needs the speaker decoder.
  void set_reference(const SpeakerProfile& speaker);
  void clear_reference();
  bool has_reference() const { return !options_.reference_frame.empty(); }

  // Pins, kept in frame order; a pin on a pinned frame replaces it. Whether
  // a pin lies inside the take is checked by the run.
  void set_pin(int64_t frame, std::vector<float> pose);
  void set_pin_from_motion(int64_t frame, const Motion& motion, int64_t motion_frame);
  void remove_pin(int64_t frame);
  void clear_pins();
  std::vector<int64_t> pin_frames() const;

  // A take of the whole speech, and an in-between of `keep` (frames
  // [begin, end) regenerated). `settings` (may be null) replaces the sticky
  // settings for this run; its threads may be -1 as for set_threads.
  GenerationResult generate(const RunSettings* settings = nullptr, const RunProgress& progress = {});
  GenerationResult inbetween(const Motion& keep, int64_t begin, int64_t end, const RunSettings* settings = nullptr,
                             const RunProgress& progress = {});

  // Stops the run in flight (it throws kCancelled within one sampler step).
  // Between runs it does nothing, so it never stops a later run.
  void cancel();

 private:
  class ActiveRun;
  GenerationOptions run_options(const RunSettings* settings, const RunProgress& progress, uint64_t run) const;

  std::shared_ptr<const GestureModel> model_;
  std::optional<Waveform> speech_;
  GenerationOptions options_;  // sticky settings (threads may be -1), seed poses, reference, pins
  uint64_t runs_ = 0;
  std::atomic<uint64_t> active_run_{0};     // 0 between runs
  std::atomic<uint64_t> cancelled_run_{0};  // the run a cancel asked to stop
};

}  // namespace c2g2
