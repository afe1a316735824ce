#include "engine/gesture_session.h"

#include <algorithm>
#include <string>

#include "audio/audio_windows.h"
#include "core/error.h"

namespace c2g2 {
namespace {

std::atomic<int> g_default_session_threads{0};

void check_session_threads(int threads) {
  if (threads != -1) check_threads(threads);
}

}  // namespace

void set_default_session_threads(int threads) {
  check_threads(threads);
  g_default_session_threads.store(threads);
}

int default_session_threads() { return g_default_session_threads.load(); }

// Marks a run as the one in flight for cancel(), from start to end.
class GestureSession::ActiveRun {
 public:
  explicit ActiveRun(GestureSession& session) : session_(session), id_(++session.runs_) {
    session_.active_run_.store(id_);
  }
  ~ActiveRun() { session_.active_run_.store(0); }
  ActiveRun(const ActiveRun&) = delete;
  ActiveRun& operator=(const ActiveRun&) = delete;
  uint64_t id() const { return id_; }

 private:
  GestureSession& session_;
  uint64_t id_;
};

GestureSession::GestureSession(std::shared_ptr<const GestureModel> model) : model_(std::move(model)) {
  if (!model_) fail(ErrorCode::kInvalidArgument, "a session needs a model");
  options_.threads = -1;
}

void GestureSession::set_speech(Waveform speech) {
  check_speech(speech);
  speech_ = std::move(speech);
}

const Waveform& GestureSession::speech() const {
  if (!speech_) fail(ErrorCode::kInvalidArgument, "the session has no speech yet");
  return *speech_;
}

int64_t GestureSession::take_frame_count() const { return c2g2::take_frame_count(window_count(speech().size())); }

void GestureSession::set_sampler(std::optional<SamplerKind> sampler) { options_.sampler = sampler; }

void GestureSession::set_steps(int64_t steps) {
  check_steps(steps);
  options_.steps = steps;
}

void GestureSession::set_ddim_eta(std::optional<double> eta) {
  if (eta) check_ddim_eta(*eta);
  options_.ddim_eta = eta;
}

void GestureSession::set_guidance_scale(std::optional<double> scale) {
  if (scale) check_guidance_scale(*scale);
  options_.guidance_scale = scale;
}

void GestureSession::set_seed(std::optional<uint64_t> seed) { options_.seed = seed; }

void GestureSession::set_as_run(bool as_run) { options_.as_run = as_run; }

void GestureSession::set_fast_kernels(bool enabled) { options_.fast_kernels = enabled; }
void GestureSession::set_isa(std::optional<sampler::kernels::Isa> isa) { options_.isa = isa; }
void GestureSession::set_precision(std::optional<sampler::kernels::Precision> precision) {
  options_.precision = precision;
}

void GestureSession::set_device(ComputeDevice device) { options_.device = device; }

void GestureSession::set_pin_radius(int64_t radius) {
  check_pin_radius(radius);
  options_.pin_radius = radius;
}

void GestureSession::set_threads(int threads) {
  check_session_threads(threads);
  options_.threads = threads;
}

void GestureSession::set_seed_poses(std::vector<float> poses) {
  check_seed_poses(model_->manifest(), poses);
  options_.seed_poses = std::move(poses);
}

void GestureSession::set_seed_poses_from_motion(const Motion& motion) {
  const ModelPackManifest& m = model_->manifest();
  if (motion.representation != DirRepresentation::kUnit || motion.skeleton != model_->skeleton() ||
      motion.frames < m.n_pre_poses)
    fail(ErrorCode::kInvalidArgument, "seed poses must come from a unit " + m.skeleton + " motion of at least " +
                                          std::to_string(m.n_pre_poses) + " frames");
  set_seed_poses({motion.dirs.begin(), motion.dirs.begin() + static_cast<std::ptrdiff_t>(m.n_pre_poses * m.pose_dim)});
}

void GestureSession::set_reference(const SpeakerProfile& speaker) {
  options_.reference_frame = checked_reference(*model_, speaker);
}

void GestureSession::clear_reference() { options_.reference_frame.clear(); }

void GestureSession::set_pin(int64_t frame, std::vector<float> pose) {
  if (frame < 0 || frame >= Motion::kMaxFrames)
    fail(ErrorCode::kInvalidArgument, "a pin's frame must be in [0, " + std::to_string(Motion::kMaxFrames - 1) +
                                          "], got " + std::to_string(frame));
  check_pin_pose(model_->manifest(), pose, "the pin at frame " + std::to_string(frame));
  auto& pins = options_.pins;
  auto at = std::lower_bound(pins.begin(), pins.end(), frame,
                             [](const KeyframePin& pin, int64_t f) { return pin.frame < f; });
  if (at != pins.end() && at->frame == frame)
    at->pose = std::move(pose);
  else
    pins.insert(at, KeyframePin{frame, std::move(pose)});
}

void GestureSession::set_pin_from_motion(int64_t frame, const Motion& motion, int64_t motion_frame) {
  if (motion.representation != DirRepresentation::kUnit || motion.skeleton != model_->skeleton())
    fail(ErrorCode::kInvalidArgument, "a pin must come from a unit " + model_->manifest().skeleton + " motion");
  if (motion_frame < 0 || motion_frame >= motion.frames)
    fail(ErrorCode::kInvalidArgument, "the motion has " + std::to_string(motion.frames) + " frames, no frame " +
                                          std::to_string(motion_frame));
  const auto width = static_cast<std::ptrdiff_t>(motion.spec().dir_vec_width());
  const auto first = motion.dirs.begin() + motion_frame * width;
  set_pin(frame, std::vector<float>(first, first + width));
}

void GestureSession::remove_pin(int64_t frame) {
  auto& pins = options_.pins;
  auto at = std::find_if(pins.begin(), pins.end(), [frame](const KeyframePin& pin) { return pin.frame == frame; });
  if (at == pins.end()) fail(ErrorCode::kInvalidArgument, "frame " + std::to_string(frame) + " has no pin");
  pins.erase(at);
}

void GestureSession::clear_pins() { options_.pins.clear(); }

std::vector<int64_t> GestureSession::pin_frames() const {
  std::vector<int64_t> frames;
  for (const KeyframePin& pin : options_.pins) frames.push_back(pin.frame);
  return frames;
}

GenerationOptions GestureSession::run_options(const RunSettings* settings, const RunProgress& progress,
                                              uint64_t run) const {
  GenerationOptions o = options_;
  if (settings) {
    check_session_threads(settings->threads);
    static_cast<RunSettings&>(o) = *settings;
  }
  if (o.threads < 0) o.threads = default_session_threads();
  o.progress = [this, &progress, run](int64_t done, int64_t total) {
    if (progress && !progress(done, total)) return false;
    return cancelled_run_.load() != run;
  };
  return o;
}

GenerationResult GestureSession::generate(const RunSettings* settings, const RunProgress& progress) {
  ActiveRun run(*this);
  return c2g2::generate(*model_, speech(), run_options(settings, progress, run.id()));
}

GenerationResult GestureSession::inbetween(const Motion& keep, int64_t begin, int64_t end, const RunSettings* settings,
                                           const RunProgress& progress) {
  ActiveRun run(*this);
  return c2g2::inbetween(*model_, speech(), keep, begin, end, run_options(settings, progress, run.id()));
}

void GestureSession::cancel() {
  const uint64_t run = active_run_.load();
  if (run != 0) cancelled_run_.store(run);
}

}  // namespace c2g2
