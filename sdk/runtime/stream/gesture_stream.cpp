#include "stream/gesture_stream.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "audio/audio_windows.h"
#include "audio/onset_detection.h"
#include "core/error.h"
#include "core/number_text.h"
#include "motion/motion_beats.h"
#include "sampler/generation_plan.h"
#include "sampler/repaint_regions.h"
#include "sampler/rolling_window.h"
#include "sampler/take_layout.h"

namespace c2g2 {
namespace {

// floor(a / b) for b > 0 and any a.
int64_t floor_div(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// The first 16 kHz sample of motion frame `frame` (frames before the start are negative).
int64_t frame_first_sample(int64_t frame) { return floor_div(frame * kSpeechSampleRate, kMotionFps); }

// The weight of a hop's own decode at its i-th new frame against the guess
// the hop before made of it, blended over `frames` frames: frames close to
// those already emitted lean on the earlier guess, so that no decode meets
// the next with a jump.
float fresh_weight(int64_t i, int64_t frames) { return i < frames ? float(i + 1) / float(frames + 1) : 1.0f; }

// A window's new frames (its rows from `known` on, `width` floats each),
// blended over `blend` frames from the guess the hop before made of them.
std::vector<float> blended(const std::vector<float>& decoded, int64_t known, const std::vector<float>& guess,
                           int64_t blend, int64_t width) {
  std::vector<float> fresh(decoded.begin() + known * width, decoded.end());
  const int64_t guessed = std::min(int64_t(guess.size()) / width, int64_t(fresh.size()) / width);
  for (int64_t i = 0; i < guessed; ++i) {
    const float w = fresh_weight(i, blend);
    for (int64_t k = 0; k < width; ++k) {
      float& v = fresh[size_t(i * width + k)];
      v = w * v + (1 - w) * guess[size_t(i * width + k)];
    }
  }
  return fresh;
}

// The first `emit` frames of `fresh` onto the history, the rest as the next hop's guess.
void emit_frames(const std::vector<float>& fresh, int64_t emit, int64_t width, std::vector<float>& history,
                 std::vector<float>& guess) {
  history.insert(history.end(), fresh.begin(), fresh.begin() + emit * width);
  guess.assign(fresh.begin() + emit * width, fresh.end());
}

}  // namespace

const char* event_kind_name(StreamEvent::Kind kind) {
  return kind == StreamEvent::Kind::kStroke ? "stroke" : "speech_onset";
}

GestureStream::GestureStream(std::shared_ptr<const GestureModel> model, const StreamOptions& options)
    : model_(model ? std::move(model) : throw Error(ErrorCode::kInvalidArgument, "a stream needs a model")),
      plan_(plan_stream(model_->manifest(), options)),
      pose_dim_(model_->manifest().pose_dim),
      mean_(model_->manifest().mean_dir_vec),
      sampler_(std::make_unique<sampler::RollingSampler>(model_->pack(), plan_.generation, plan_.repaint_passes)),
      latent_dim_(sampler_->latent_dim()),
      provisional_(size_t(kWindowFrames * pose_dim_), 0.0f),
      before_pose_(size_t(pose_dim_), 0.0f),
      before_latent_(sampler_->rest_latent()) {
  warm_up();
}

GestureStream::~GestureStream() { stop_worker(); }

template <class Sample>
void GestureStream::push_chunk(const Sample* interleaved, int64_t frames, int sample_rate, int channels) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    check_worker_locked();
    speech_.push(interleaved, frames, sample_rate, channels);
    longest_chunk_seconds_ = std::max(longest_chunk_seconds_, double(frames) / sample_rate);
  }
  wake_.notify_all();
}

void GestureStream::push(const float* interleaved, int64_t frames, int sample_rate, int channels) {
  push_chunk(interleaved, frames, sample_rate, channels);
}

void GestureStream::push(const int16_t* interleaved, int64_t frames, int sample_rate, int channels) {
  push_chunk(interleaved, frames, sample_rate, channels);
}

void GestureStream::end_speech() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    check_worker_locked();
    speech_.finish();
    speech_ended_ = true;
  }
  wake_.notify_all();
}

void GestureStream::reset() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++epoch_;
    worker_failure_.reset();
    speech_.clear();
    speech_ended_ = false;
    history_.clear();
    latent_history_.clear();
    history_first_ = emitted_ = 0;
    provisional_.assign(size_t(kWindowFrames * pose_dim_), 0.0f);
    before_pose_.assign(size_t(pose_dim_), 0.0f);
    before_latent_ = sampler_->rest_latent();
    keyframes_.clear();
    start_latents_.clear();
    hold_real_frames_locked(rest_real_);
    events_.clear();
    next_stroke_candidate_ = 2;
    stats_ = {};
  }
  wake_.notify_all();
}

int64_t GestureStream::speech_frames_locked() const {
  return (speech_.size() * kMotionFps + kSpeechSampleRate - 1) / kSpeechSampleRate;
}

int64_t GestureStream::due_sample_locked() const {
  return std::max(frame_first_sample(emitted_) + plan_.lookahead_samples, frame_first_sample(emitted_ + plan_.hop_frames));
}

bool GestureStream::hop_due_locked() const {
  if (speech_ended_) return emitted_ < speech_frames_locked();
  return due_sample_locked() <= speech_.size();
}

// What one hop samples, gathered under the lock.
struct GestureStream::Hop {
  sampler::RollingWindow window;
  int64_t first = 0;    // the window's first frame
  int64_t emitted = 0;  // frames emitted before the hop
  int64_t heard_samples = 0;  // of window.audio, the speech it waited for
  uint64_t epoch = 0;
  std::vector<float> reference;  // empty: no real-length output
};

GestureStream::Hop GestureStream::next_hop_locked() const {
  Hop hop;
  hop.emitted = emitted_;
  hop.first = emitted_ + plan_.window_reach - kWindowFrames;
  hop.epoch = epoch_.load();
  hop.window.first_frame = hop.first;
  hop.window.seed = plan_.generation.seed;
  hop.window.known = emitted_ - hop.first;
  hop.window.frames.assign(size_t(kWindowFrames * pose_dim_), 0.0f);  // the mean pose before the start
  hop.window.latents.assign(size_t(kWindowFrames * latent_dim_), 0.0f);
  const int64_t provisional_frames = int64_t(provisional_.size()) / pose_dim_;
  for (int64_t j = 0; j < kWindowFrames; ++j) {
    const int64_t f = hop.first + j;
    const float* source = nullptr;
    if (f >= 0 && f < emitted_) source = &history_[size_t((f - history_first_) * pose_dim_)];
    else if (f >= emitted_ && f - emitted_ < provisional_frames) source = &provisional_[size_t((f - emitted_) * pose_dim_)];
    else if (f >= emitted_ && emitted_ > 0) source = &history_[size_t((emitted_ - 1 - history_first_) * pose_dim_)];
    else if (f < 0) source = before_pose_.data();
    const auto keyframe = keyframes_.find(f);
    if (j >= hop.window.known && keyframe != keyframes_.end()) {
      source = keyframe->second.data();
      hop.window.keyframe_rows.push_back(j);
    }
    if (source) std::copy(source, source + pose_dim_, hop.window.frames.begin() + j * pose_dim_);
    if (j >= hop.window.known) continue;
    const float* latent = f < 0 ? before_latent_.data()
                                : &latent_history_[size_t((f - history_first_) * latent_dim_)];
    std::copy(latent, latent + latent_dim_, hop.window.latents.begin() + j * latent_dim_);
  }
  hop.reference = reference_;
  // The speech the hop waited for, silence after it: whatever more a chunk
  // brought is left for the next hop, so chunk sizes do not change the motion.
  hop.window.audio.assign(size_t(kWindowSamples), 0.0f);
  const int64_t window_sample = frame_first_sample(hop.first);
  hop.heard_samples = std::min(due_sample_locked() - window_sample, kWindowSamples);
  speech_.copy(window_sample, hop.heard_samples, hop.window.audio.data());
  return hop;
}

void GestureStream::warm_up() {
  Hop hop;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    hop = next_hop_locked();  // the first hop, on silence: nothing is emitted
  }
  const auto started = std::chrono::steady_clock::now();
  sampler_->sample(hop.window, {});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::lock_guard<std::mutex> lock(mutex_);
  slowest_hop_seconds_ = std::max(slowest_hop_seconds_, seconds);
}

std::optional<GestureStream::Hop> GestureStream::take_due_hop() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!hop_due_locked()) return std::nullopt;
  return next_hop_locked();
}

bool GestureStream::hop_wanted(const Hop& hop) const { return !stop_.load() && epoch_.load() == hop.epoch; }

void GestureStream::count_cancelled_hop() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.cancelled_hops;
}

bool GestureStream::samples_like(const GestureStream& other) const {
  const GenerationPlan &a = plan_.generation, &b = other.plan_.generation;
  return &model_->pack() == &other.model_->pack() && plan_.repaint_passes == other.plan_.repaint_passes &&
         a.sampler == b.sampler && a.steps == b.steps && a.ddim_eta == b.ddim_eta &&
         a.guidance_scale == b.guidance_scale && a.as_run == b.as_run && a.fast_kernels == b.fast_kernels &&
         a.kernel_isa == b.kernel_isa && a.precision == b.precision && a.device == b.device && a.threads == b.threads;
}

bool GestureStream::run_hop() {
  const std::optional<Hop> hop = take_due_hop();
  return hop && run_batch({{this, &*hop}}) > 0;
}

int64_t GestureStream::run_batch(const std::vector<std::pair<GestureStream*, const Hop*>>& batch) {
  std::vector<const sampler::RollingWindow*> windows;
  for (const auto& [stream, hop] : batch) windows.push_back(&hop->window);
  const auto started = std::chrono::steady_clock::now();
  std::vector<sampler::RollingResult> sampled;
  try {
    sampled = batch[0].first->sampler_->sample_together(windows, [&] {
      return std::any_of(batch.begin(), batch.end(), [](const auto& b) { return b.first->hop_wanted(*b.second); });
    });
  } catch (const Error& e) {
    if (e.code() != ErrorCode::kCancelled) throw;
    for (const auto& b : batch) b.first->count_cancelled_hop();
    return 0;
  }
  int64_t completed = 0;
  for (size_t k = 0; k < batch.size(); ++k)
    if (batch[k].first->complete_hop(*batch[k].second, sampled[k], started)) ++completed;
  return completed;
}

int64_t GestureStream::process_together(const std::vector<GestureStream*>& streams) {
  std::vector<GestureStream*> order = streams;
  std::sort(order.begin(), order.end());
  if (std::adjacent_find(order.begin(), order.end()) != order.end())
    fail(ErrorCode::kInvalidArgument, "a stream is listed twice to be processed together");
  for (const GestureStream* s : order) {
    if (!s) fail(ErrorCode::kInvalidArgument, "a null stream to be processed together");
    if (s->worker_running())
      fail(ErrorCode::kInvalidArgument, "a stream's worker thread computes its hops: only streams without one are processed together");
  }
  std::vector<std::unique_lock<std::mutex>> hops_locks;  // in address order, so two callers never deadlock
  for (GestureStream* s : order) hops_locks.emplace_back(s->process_mutex_);
  int64_t computed = 0;
  for (;;) {
    std::vector<std::pair<GestureStream*, Hop>> due;
    for (GestureStream* s : streams)
      if (std::optional<Hop> hop = s->take_due_hop()) due.emplace_back(s, std::move(*hop));
    if (due.empty()) return computed;
    // Hops of streams that sample alike run as one batch.
    std::vector<bool> taken(due.size(), false);
    for (size_t i = 0; i < due.size(); ++i) {
      if (taken[i]) continue;
      std::vector<std::pair<GestureStream*, const Hop*>> batch;
      for (size_t j = i; j < due.size(); ++j)
        if (!taken[j] && due[i].first->samples_like(*due[j].first)) {
          taken[j] = true;
          batch.emplace_back(due[j].first, &due[j].second);
        }
      computed += run_batch(batch);
    }
  }
}

bool GestureStream::complete_hop(const Hop& hop, const sampler::RollingResult& sampled,
                                 std::chrono::steady_clock::time_point started) {
  // The real-length frames of the same latents whose decode gives the directions.
  const std::vector<float> real = hop.reference.empty()
                                       ? std::vector<float>{}
                                       : sampler_->decode_real_length(sampled.latents, hop.reference, hop.first);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  // The onsets of the speech the hop heard (not of the silence after it), in the stream's samples.
  std::vector<int64_t> onsets;
  if (hop.heard_samples > 0)
    for (const double t : audio::onset_times(hop.window.audio.data(), hop.heard_samples,
                                             audio::librosa_onset_settings(audio::kBeatConsistencyLibrosa)))
      onsets.push_back(frame_first_sample(hop.first) + std::llround(t * kSpeechSampleRate));

  ReadyFn ready;
  int64_t frames_ready = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (epoch_.load() != hop.epoch) {
      ++stats_.cancelled_hops;
      return true;  // reset while the hop ran: the next one starts afresh
    }
    const int64_t limit = speech_ended_ ? speech_frames_locked() : hop.emitted + plan_.hop_frames;
    const int64_t emit = std::min(plan_.hop_frames, limit - hop.emitted);
    // The new frames: the window's decode, blended from the last hop's guess.
    const int64_t known = hop.window.known;
    // The first hop blends out of the rest pose, more briefly: the speech may start at once.
    const int64_t blend = stats_.hops == 0 ? kStreamStartBlendFrames : plan_.blend_frames;
    std::vector<float> fresh = blended(sampled.frames, known, provisional_, blend, pose_dim_);
    hit_keyframes(hop.window, fresh);
    emit_frames(fresh, emit, pose_dim_, history_, provisional_);
    latent_history_.insert(latent_history_.end(), sampled.latents.begin() + known * latent_dim_,
                           sampled.latents.begin() + (known + emit) * latent_dim_);
    // The real-length frames alike, bone lengths bounded again after the
    // blend. No keyframe pose is forced on them: the window holds each
    // keyframe's latent, and the speaker decoder's frame of it is the
    // real-length keyframe, as in offline takes with pins.
    if (!hop.reference.empty())
      emit_frames(sampler_->bound_real_length(blended(real, known, real_provisional_, blend, pose_dim_), hop.reference),
                  emit, pose_dim_, real_history_, real_provisional_);
    for (const int64_t onset : onsets)
      if (onset >= frame_first_sample(hop.emitted) && onset < frame_first_sample(hop.emitted + emit))
        push_event_locked({StreamEvent::Kind::kSpeechOnset, floor_div(onset * kMotionFps, kSpeechSampleRate),
                           double(onset) / kSpeechSampleRate});
    emitted_ += emit;
    keyframes_.erase(keyframes_.begin(), keyframes_.lower_bound(emitted_));
    find_strokes_locked();
    // Keep the history and at least the window the next hop starts from.
    const int64_t keep_from = std::max<int64_t>(0, emitted_ - std::max<int64_t>(plan_.history_frames, kWindowFrames));
    if (keep_from > history_first_) {
      history_.erase(history_.begin(), history_.begin() + (keep_from - history_first_) * pose_dim_);
      latent_history_.erase(latent_history_.begin(), latent_history_.begin() + (keep_from - history_first_) * latent_dim_);
      if (!reference_.empty())
        real_history_.erase(real_history_.begin(), real_history_.begin() + (keep_from - history_first_) * pose_dim_);
      history_first_ = keep_from;
    }
    speech_.drop_before(frame_first_sample(emitted_ + plan_.window_reach - kWindowFrames));
    ++stats_.hops;
    stats_.compute_seconds += seconds;
    slowest_hop_seconds_ = std::max(slowest_hop_seconds_, seconds);
    frames_ready = emitted_;
    ready = ready_;
  }
  if (ready) ready(frames_ready);
  return true;
}

void GestureStream::hit_keyframes(const sampler::RollingWindow& window, std::vector<float>& fresh) const {
  // The decoder never reproduces a pose exactly: its miss at each keyframe is
  // spread over the frames around it, and the keyframe itself is hit.
  const int64_t known = window.known, frames = kWindowFrames - known, radius = plan_.generation.pin_radius;
  std::vector<std::vector<float>> misses;
  for (const int64_t row : window.keyframe_rows) {
    std::vector<float> miss(static_cast<size_t>(pose_dim_));
    for (int64_t k = 0; k < pose_dim_; ++k)
      miss[size_t(k)] = window.frames[size_t(row * pose_dim_ + k)] - fresh[size_t((row - known) * pose_dim_ + k)];
    misses.push_back(std::move(miss));
  }
  for (int64_t i = 0; i < frames; ++i) {
    double weights = 0;
    std::vector<double> correction(size_t(pose_dim_), 0.0);
    for (size_t p = 0; p < misses.size(); ++p) {
      const double w = sampler::pin_weight(known + i - window.keyframe_rows[p], radius);
      for (int64_t k = 0; k < pose_dim_; ++k) correction[size_t(k)] += w * misses[p][size_t(k)];
      weights += w;
    }
    if (weights == 0) continue;
    for (int64_t k = 0; k < pose_dim_; ++k)
      fresh[size_t(i * pose_dim_ + k)] += float(correction[size_t(k)] / std::max(1.0, weights));
  }
  for (const int64_t row : window.keyframe_rows)
    std::copy(window.frames.begin() + row * pose_dim_, window.frames.begin() + (row + 1) * pose_dim_,
              fresh.begin() + (row - known) * pose_dim_);
}

std::vector<float> GestureStream::rest_window_latents() const {
  const std::vector<float>& rest = sampler_->rest_latent();
  std::vector<float> window;
  for (int64_t j = 0; j < kWindowFrames; ++j) window.insert(window.end(), rest.begin(), rest.end());
  return window;
}

std::vector<float> GestureStream::decode_held_locked(const std::vector<float>& latents) const {
  return sampler_->decode_real_length(latents, reference_, -kSeedFrames);
}

void GestureStream::hold_real_frames_locked(const std::vector<float>& decoded) {
  real_history_.clear();
  real_provisional_.clear();
  if (reference_.empty()) return;
  const auto start = decoded.begin() + kSeedFrames * pose_dim_;
  real_history_.assign(start, start + emitted_ * pose_dim_);
  real_provisional_.assign(start + emitted_ * pose_dim_, decoded.end());
}

void GestureStream::set_reference(const SpeakerProfile& speaker) {
  change_reference(checked_reference(*model_, speaker));
}

void GestureStream::clear_reference() { change_reference({}); }

void GestureStream::change_reference(std::vector<float> reference) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (stats_.hops > 0)
    fail(ErrorCode::kInvalidArgument, "the reference goes before the stream's first hop (" +
                                          std::to_string(stats_.hops) + " are computed): reset() first");
  ++epoch_;  // a first hop in flight ran without this reference
  reference_ = std::move(reference);
  rest_real_.clear();
  if (!reference_.empty()) rest_real_ = decode_held_locked(rest_window_latents());
  hold_real_frames_locked(start_latents_.empty() ? rest_real_ : decode_held_locked(start_latents_));
}

bool GestureStream::has_reference() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !reference_.empty();
}

void GestureStream::find_strokes_locked() {
  // A beat at t needs frames t − 2 .. t + 1; look at every candidate that has them.
  const int64_t first = std::max(history_first_, next_stroke_candidate_ - 2);
  const int64_t frames = emitted_ - first;
  if (frames < 4) return;
  std::vector<float> unit(size_t(frames * pose_dim_));
  for (int64_t i = 0; i < frames; ++i)
    for (int64_t k = 0; k < pose_dim_; ++k)
      unit[size_t(i * pose_dim_ + k)] = history_[size_t((first - history_first_ + i) * pose_dim_ + k)] + mean_[size_t(k)];
  const SkeletonKind kind = model_->skeleton();
  for (const int64_t t : motion_beats(kind, unit.data(), frames, official_bc_normalization(kind)).frames) {
    const int64_t frame = first + t;
    if (frame >= next_stroke_candidate_) push_event_locked({StreamEvent::Kind::kStroke, frame, double(frame) / kMotionFps});
  }
  next_stroke_candidate_ = emitted_ - 1;
}

void GestureStream::push_event_locked(StreamEvent event) {
  if (events_.size() >= kMaxStreamEvents) events_.pop_front();
  events_.push_back(event);
}

std::optional<StreamEvent> GestureStream::poll_event() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (events_.empty()) return std::nullopt;
  const StreamEvent event = events_.front();
  events_.pop_front();
  return event;
}

std::vector<float> GestureStream::model_space_pose(const std::vector<float>& unit_pose, const std::string& name) const {
  check_pin_pose(model_->manifest(), unit_pose, name);
  std::vector<float> pose(unit_pose.size());
  for (size_t k = 0; k < pose.size(); ++k) pose[k] = unit_pose[k] - mean_[k];
  return pose;
}

void GestureStream::insert_keyframe(int64_t frame, const std::vector<float>& unit_pose) {
  std::vector<float> pose = model_space_pose(unit_pose, "the keyframe at frame " + std::to_string(frame));
  std::lock_guard<std::mutex> lock(mutex_);
  if (frame < emitted_)
    fail(ErrorCode::kInvalidArgument, "the keyframe at frame " + std::to_string(frame) + " (" +
                                          seconds_text(double(frame) / kMotionFps) +
                                          ") lies in frames already given out: keyframes go at frame " +
                                          std::to_string(emitted_) + " or later");
  if (!keyframes_.count(frame) && keyframes_.size() >= kMaxStreamKeyframes)
    fail(ErrorCode::kInvalidArgument, "a stream holds at most " + std::to_string(kMaxStreamKeyframes) +
                                          " keyframes ahead of its frames");
  keyframes_[frame] = std::move(pose);
}

void GestureStream::start_from(const std::vector<float>& unit_frames) {
  const int64_t count = int64_t(unit_frames.size()) / pose_dim_;
  if (count < 1 || count > kMaxStreamStartFrames || int64_t(unit_frames.size()) != count * pose_dim_)
    fail(ErrorCode::kInvalidArgument, "a stream starts from 1 .. " + std::to_string(kMaxStreamStartFrames) +
                                          " poses of " + std::to_string(pose_dim_) + " floats each, not " +
                                          std::to_string(unit_frames.size()) + " floats");
  std::vector<float> frames;
  for (int64_t f = 0; f < count; ++f) {
    const auto from = unit_frames.begin() + f * pose_dim_;
    const std::vector<float> pose =
        model_space_pose(std::vector<float>(from, from + pose_dim_), "start pose " + std::to_string(f));
    frames.insert(frames.end(), pose.begin(), pose.end());
  }
  // The start frames' latents as the encoder sees them after the first one held.
  std::vector<float> window(size_t(kWindowFrames * pose_dim_));
  for (int64_t j = 0; j < kWindowFrames; ++j) {
    const int64_t f = std::clamp<int64_t>(j - kSeedFrames, 0, count - 1);
    std::copy(frames.begin() + f * pose_dim_, frames.begin() + (f + 1) * pose_dim_, window.begin() + j * pose_dim_);
  }
  const std::vector<float> latents = sampler_->encode(window);
  std::lock_guard<std::mutex> lock(mutex_);
  if (emitted_ > 0)
    fail(ErrorCode::kInvalidArgument, "start poses go before the stream's first frames are computed (" +
                                          std::to_string(emitted_) + " are): reset() first");
  before_pose_.assign(frames.begin(), frames.begin() + pose_dim_);
  before_latent_.assign(latents.begin(), latents.begin() + latent_dim_);
  latent_history_.assign(latents.begin() + kSeedFrames * latent_dim_,
                         latents.begin() + (kSeedFrames + count) * latent_dim_);
  history_ = frames;
  history_first_ = 0;
  emitted_ = count;
  keyframes_.erase(keyframes_.begin(), keyframes_.lower_bound(emitted_));
  // Until the first hop, the guess is that the character holds its last start pose.
  provisional_.clear();
  for (int64_t j = 0; j < kWindowFrames; ++j) provisional_.insert(provisional_.end(), frames.end() - pose_dim_, frames.end());
  start_latents_ = latents;
  hold_real_frames_locked(reference_.empty() ? std::vector<float>{} : decode_held_locked(latents));
}

int64_t GestureStream::process() {
  if (worker_running())
    fail(ErrorCode::kInvalidArgument, "the stream's worker thread computes its hops: process() is for streams without one");
  std::lock_guard<std::mutex> hops(process_mutex_);
  while (run_hop()) {
  }
  return frames_ready();
}

void GestureStream::start_worker() {
  std::lock_guard<std::mutex> hops(process_mutex_);
  if (worker_.joinable()) fail(ErrorCode::kInvalidArgument, "the stream's worker thread is already running");
  stop_ = false;
  worker_ = std::thread([this] { worker_loop(); });
}

void GestureStream::stop_worker() {
  if (!worker_.joinable()) return;
  stop_ = true;
  wake_.notify_all();
  worker_.join();
  stop_ = false;
}

bool GestureStream::worker_running() const { return worker_.joinable(); }

void GestureStream::worker_loop() {
  // Nothing may escape a thread: a failing hop stops the worker, and the
  // next push or end_speech reports why.
  try {
    while (!stop_.load()) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return stop_.load() || hop_due_locked(); });
      }
      std::lock_guard<std::mutex> hops(process_mutex_);
      while (!stop_.load() && run_hop()) {
      }
    }
  } catch (const Error& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    worker_failure_ = Error(e.code(), "the stream's worker thread stopped: " + std::string(e.what()));
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    worker_failure_ = Error(ErrorCode::kInternal, "the stream's worker thread stopped: " + std::string(e.what()));
  }
}

void GestureStream::check_worker_locked() const {
  if (worker_failure_) throw *worker_failure_;
}

void GestureStream::set_ready_callback(ReadyFn callback) {
  std::lock_guard<std::mutex> lock(mutex_);
  ready_ = std::move(callback);
}

int64_t GestureStream::frames_ready() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return emitted_;
}

int64_t GestureStream::first_kept_frame() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return history_first_;
}

double GestureStream::playback_delay_seconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return plan_.latency_seconds() + 1.0 / kMotionFps + longest_chunk_seconds_ + 2 * slowest_hop_seconds_;
}

bool GestureStream::finished() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return speech_ended_ && emitted_ >= speech_frames_locked();
}

void GestureStream::fail_not_ready(int64_t frame, const std::string& what) const {
  fail(ErrorCode::kNotReady, what + " is not ready yet: frames 0 .. " + std::to_string(emitted_ - 1) + " (to " +
                                 seconds_text(double(emitted_) / kMotionFps) + ") are");
}

const std::vector<float>& GestureStream::read_history_locked(bool real) const {
  if (!real) return history_;
  if (reference_.empty())
    fail(ErrorCode::kInvalidArgument, "the stream has no reference set, so it makes no real-length frames: "
                                      "set one before its first hop");
  return real_history_;
}

void GestureStream::read_frame_locked(bool real, int64_t frame, float* out) const {
  const std::vector<float>& frames = read_history_locked(real);
  if (frame >= emitted_) fail_not_ready(frame, "frame " + std::to_string(frame));
  if (frame < history_first_)
    fail(ErrorCode::kInvalidArgument, "frame " + std::to_string(frame) + " is no longer kept (the stream keeps frames " +
                                          std::to_string(history_first_) + " and later)");
  const float* f = &frames[size_t((frame - history_first_) * pose_dim_)];
  for (int64_t k = 0; k < pose_dim_; ++k) out[k] = f[k] + (real ? 0.0f : mean_[size_t(k)]);
}

void GestureStream::read_time_locked(bool real, double seconds, float* out) const {
  const std::vector<float>& frames = read_history_locked(real);
  if (!std::isfinite(seconds) || seconds < 0)
    fail(ErrorCode::kInvalidArgument, "time " + std::to_string(seconds) + " s is not a time of the stream");
  double position = seconds * kMotionFps;
  // Once the speech has ended and every frame is out, its last frame holds
  // until the end of the speech.
  const bool finished = speech_ended_ && emitted_ >= speech_frames_locked();
  if (finished && emitted_ > 0 && position <= double(emitted_)) position = std::min(position, double(emitted_ - 1));
  if (position > double(emitted_ - 1)) fail_not_ready(int64_t(position), "time " + seconds_text(seconds));
  const int64_t frame = int64_t(position);
  if (frame < history_first_)
    fail(ErrorCode::kInvalidArgument, "time " + seconds_text(seconds) + " is no longer kept (the stream keeps " +
                                          seconds_text(double(history_first_) / kMotionFps) + " and later)");
  const float w = float(position - double(frame));
  const float* a = &frames[size_t((frame - history_first_) * pose_dim_)];
  const float* b = frame + 1 < emitted_ ? a + pose_dim_ : a;
  for (int64_t k = 0; k < pose_dim_; ++k) out[k] = a[k] * (1 - w) + b[k] * w + (real ? 0.0f : mean_[size_t(k)]);
}

void GestureStream::read_frame(int64_t frame, float* unit_dirs) const {
  std::lock_guard<std::mutex> lock(mutex_);
  read_frame_locked(false, frame, unit_dirs);
}

void GestureStream::read_time(double seconds, float* unit_dirs) const {
  std::lock_guard<std::mutex> lock(mutex_);
  read_time_locked(false, seconds, unit_dirs);
}

void GestureStream::read_frame_real(int64_t frame, float* bone_vectors) const {
  std::lock_guard<std::mutex> lock(mutex_);
  read_frame_locked(true, frame, bone_vectors);
}

void GestureStream::read_time_real(double seconds, float* bone_vectors) const {
  std::lock_guard<std::mutex> lock(mutex_);
  read_time_locked(true, seconds, bone_vectors);
}

StreamStats GestureStream::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  StreamStats s = stats_;
  s.speech_samples = speech_.size();
  s.frames_ready = emitted_;
  return s;
}

}  // namespace c2g2
