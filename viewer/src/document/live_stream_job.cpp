#include "document/live_stream_job.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/limits.h"
#include "core/percentile.h"
#include "document/run_precision.h"

namespace c2g2::viewer {
namespace {

using Clock = std::chrono::steady_clock;

// Poses stay readable for the whole line (the stream's default keeps 60 s).
constexpr double kHistoryMarginSeconds = 10.0;
// How often the feeder looks for events once the whole line is in.
constexpr auto kFinishPoll = std::chrono::milliseconds(2);

c2g2_stream_options stream_options(const LiveStreamSettings& s, double duration_seconds) {
  c2g2_stream_options o;
  c2g2_stream_options_init(&o);
  o.lookahead_seconds = s.lookahead_seconds;
  o.hop_frames = s.hop_frames;
  o.steps = s.steps;
  o.seed = s.seed;
  o.ddim_eta = s.ddim_eta;
  o.guidance_scale = s.guidance_scale.value_or(-1.0);
  o.precision = precision_option(s.precision);
  o.worker_thread = 1;
  o.history_seconds =
      std::clamp(duration_seconds + kHistoryMarginSeconds, kDefaultStreamHistorySeconds, kMaxStreamHistorySeconds);
  return o;
}

}  // namespace

LatencySummary summarize_latencies(const std::vector<double>& latencies) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (latencies.empty()) return {0, nan, nan, nan, nan};
  return {latencies.size(), latencies.back(), percentile(latencies, 50), percentile(latencies, 95),
          *std::max_element(latencies.begin(), latencies.end())};
}

LiveStreamJob::LiveStreamJob(ModelHandle model, std::shared_ptr<const std::vector<float>> speech,
                             const LiveStreamSettings& settings)
    : settings_(settings), speech_(std::move(speech)) {
  if (!model) throw std::runtime_error("live mode: open a model first");
  if (!speech_ || speech_->empty()) throw std::runtime_error("live mode: open speech first");
  if (!(settings_.speed > 0.0) || !std::isfinite(settings_.speed))
    throw std::runtime_error("live mode: speed must be a positive number");
  const char* skeleton = nullptr;
  check(c2g2_model_skeleton(model.get(), &skeleton), "live mode: c2g2_model_skeleton");
  skeleton_ = skeleton;
  check(c2g2_model_fps(model.get(), &fps_), "live mode: c2g2_model_fps");
  check(c2g2_model_pose_dim(model.get(), &pose_dim_), "live mode: c2g2_model_pose_dim");
  line_frames_ = int64_t(std::ceil(double(speech_->size()) * fps_ / kSampleRate));

  const c2g2_stream_options options = stream_options(settings_, duration_seconds());
  c2g2_stream* stream = nullptr;
  check(c2g2_stream_create(model.get(), &options, &stream), "live mode");
  stream_.reset(stream);
  check(c2g2_stream_latency_seconds(stream, &latency_setting_), "live mode: c2g2_stream_latency_seconds");
  check(c2g2_stream_set_ready_callback(stream, &LiveStreamJob::on_ready, this), "live mode: ready callback");
  start_ = Clock::now();
  feeder_ = std::thread([this] { feed(); });
}

LiveStreamJob::~LiveStreamJob() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  feeder_.join();
  stream_.reset();  // stops the worker, so no ready callback outlives the members it writes
}

double LiveStreamJob::clock_seconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count() * settings_.speed;
}

bool LiveStreamJob::wait_until_clock(double seconds) {
  const auto at = start_ + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(seconds / settings_.speed));
  std::unique_lock<std::mutex> lock(mutex_);
  return !wake_.wait_until(lock, at, [this] { return stopping_; });
}

void LiveStreamJob::fail(const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  error_ = message;
}

void LiveStreamJob::feed() {
  const int64_t total = int64_t(speech_->size());
  for (int64_t at = 0; at < total;) {
    const int64_t n = std::min(kChunkSamples, total - at);
    // A live source hands a chunk over once its last sample has been spoken.
    if (!wait_until_clock(double(at + n) / kSampleRate)) return;
    {
      // Recorded before the push: the worker may make the frames ready before push returns.
      std::lock_guard<std::mutex> lock(mutex_);
      arrivals_.push_back({at + n, clock_seconds()});
    }
    if (c2g2_stream_push_float(stream_.get(), speech_->data() + at, n, 1, kSampleRate) != C2G2_OK)
      return fail(std::string("live mode: pushing speech: ") + c2g2_last_error_message());
    take_events();
    at += n;
  }
  if (c2g2_stream_end_speech(stream_.get()) != C2G2_OK)
    return fail(std::string("live mode: ending the speech: ") + c2g2_last_error_message());
  for (;;) {
    int32_t finished = 0;
    if (c2g2_stream_finished(stream_.get(), &finished) != C2G2_OK)
      return fail(std::string("live mode: ") + c2g2_last_error_message());
    take_events();  // after the check: the events of the last frames are in once it says finished
    if (finished) break;
    std::unique_lock<std::mutex> lock(mutex_);
    if (wake_.wait_for(lock, kFinishPoll, [this] { return stopping_; })) return;
  }
  finished_ = true;
}

void LiveStreamJob::take_events() {
  for (;;) {
    int32_t has = 0, kind = 0;
    double seconds = 0.0;
    if (c2g2_stream_poll_event(stream_.get(), &has, &kind, &seconds) != C2G2_OK || !has) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (kind == C2G2_STREAM_EVENT_STROKE) strokes_.push_back(seconds);
    if (kind == C2G2_STREAM_EVENT_SPEECH_ONSET) onsets_.push_back(seconds);
  }
}

void LiveStreamJob::on_ready(int64_t frames_ready, void* user_data) {
  auto* job = static_cast<LiveStreamJob*>(user_data);
  std::lock_guard<std::mutex> lock(job->mutex_);
  const double now = job->clock_seconds();
  const int64_t last_sample = int64_t(job->speech_->size()) - 1;
  for (auto f = int64_t(job->latencies_.size()); f < frames_ready; ++f) {
    const int64_t first_sample = std::min(last_sample, int64_t(std::ceil(double(f) * kSampleRate / job->fps_)));
    const auto chunk = std::upper_bound(job->arrivals_.begin(), job->arrivals_.end(), first_sample,
                                        [](int64_t sample, const Arrival& a) { return sample < a.end_sample; });
    // Every frame made ready has its first sample pushed; a frame past it would be a stream fault.
    if (chunk == job->arrivals_.end()) return;
    job->latencies_.push_back(now - chunk->clock_seconds);
  }
}

LiveStreamProgress LiveStreamJob::progress() const {
  LiveStreamProgress p;
  p.finished = finished_.load();
  std::lock_guard<std::mutex> lock(mutex_);
  p.clock_seconds = clock_seconds();
  p.received_seconds = arrivals_.empty() ? 0.0 : double(arrivals_.back().end_sample) / kSampleRate;
  p.frames_ready = int64_t(latencies_.size());
  p.latencies = latencies_;
  p.strokes = strokes_;
  p.onsets = onsets_;
  p.error = error_;
  return p;
}

std::optional<Pose> LiveStreamJob::read_frame(int64_t frame) const {
  Pose pose(static_cast<size_t>(pose_dim_));
  size_t written = 0;
  const c2g2_status status = c2g2_stream_read_frame(stream_.get(), frame, pose.data(), pose.size(), &written);
  if (status == C2G2_NOT_READY) return std::nullopt;
  check(status, "live mode: reading frame " + std::to_string(frame));
  return pose;
}

MotionHandle LiveStreamJob::motion(int64_t frames) const {
  if (!finished_) throw std::runtime_error("live mode: the line has not finished streaming");
  if (frames < line_frames_ || line_frames_ < 1)
    throw std::runtime_error("live mode: a take of " + std::to_string(frames) + " frames cannot hold the " +
                             std::to_string(line_frames_) + " frames streamed");
  std::vector<float> dirs(size_t(frames) * size_t(pose_dim_));
  for (int64_t f = 0; f < frames; ++f) {
    const int64_t source = std::min(f, line_frames_ - 1);
    size_t written = 0;
    check(c2g2_stream_read_frame(stream_.get(), source, dirs.data() + size_t(f) * size_t(pose_dim_),
                                 size_t(pose_dim_), &written),
          "live mode: reading frame " + std::to_string(source));
  }
  return make_motion(dirs, frames);
}

MotionHandle LiveStreamJob::frame_motion(int64_t frame) const {
  const std::optional<Pose> pose = read_frame(frame);
  return pose ? make_motion(*pose, 1) : nullptr;
}

MotionHandle LiveStreamJob::make_motion(const std::vector<float>& dirs, int64_t frames) const {
  c2g2_motion* motion = nullptr;
  check(c2g2_motion_create(skeleton_.c_str(), C2G2_REPRESENTATION_UNIT, fps_, frames, dirs.data(), dirs.size(), &motion),
        "live mode: making a motion of the streamed poses");
  return adopt(motion);
}

}  // namespace c2g2::viewer
