#include "document/generation_worker.h"

#include <algorithm>
#include <stdexcept>

#include "document/session_configuration.h"

namespace c2g2::viewer {
namespace {

GenerationResult cancelled_result() {
  GenerationResult result;
  result.status = GenerationResult::Status::kCancelled;
  return result;
}

std::string job_description(const GenerationJob& job) {
  if (job.kind == GenerationJob::Kind::kGenerate) return "generating a take";
  return "in-betweening frames [" + std::to_string(job.begin) + ", " + std::to_string(job.end) + ") of take " +
         std::to_string(job.source_take);
}

}  // namespace

GenerationWorker::GenerationWorker(ModelHandle model)
    : model_(std::move(model)), session_(model_ ? create_session(model_) : nullptr) {
  if (!model_) throw std::runtime_error("the generation worker needs a model");
  check(c2g2_model_pose_dim(model_.get(), &pose_dim_), "reading the model's pose_dim");
  check(c2g2_session_set_progress_callback(session_.get(), on_progress, this), "setting the progress callback");
  thread_ = std::thread(&GenerationWorker::thread_main, this);
}

GenerationWorker::~GenerationWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    cancel_requested_ = true;
  }
  c2g2_session_cancel(session_.get());
  wake_.notify_all();
  thread_.join();
}

TakeShape GenerationWorker::take_shape() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return TakeShape{take_frames_, pose_dim_};
}

void GenerationWorker::load_speech(const std::string& path) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (busy_) throw std::runtime_error("cannot load speech " + path + " while a generation job runs or its result waits to be polled");
    busy_ = true;  // claims the session, as a job would
  }
  try {
    use_speech(path);
  } catch (...) {
    busy_ = false;
    throw;
  }
  busy_ = false;
}

std::shared_ptr<const std::vector<float>> GenerationWorker::speech_samples() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return speech_samples_;
}

std::string GenerationWorker::speech_path() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return speech_path_;
}

void GenerationWorker::start(GenerationJob job) {
  if (job.kind == GenerationJob::Kind::kInbetween && !job.source_unit)
    throw std::runtime_error("cannot in-between: the job has no source take motion");
  if (job.speaker.kind == SpeakerChoice::Kind::kCharacterBones && !job.character)
    throw std::runtime_error("cannot use the character's bone lengths as the speaker: the job has no character");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (busy_) throw std::runtime_error("a generation job is already running");
    busy_ = true;
    pending_ = std::move(job);
    cancel_requested_ = false;
    steps_done_ = 0;
    steps_total_ = 0;
  }
  wake_.notify_all();
}

float GenerationWorker::progress() const {
  const int64_t total = steps_total_.load();
  if (total <= 0) return 0.0f;
  return std::clamp(static_cast<float>(steps_done_.load()) / static_cast<float>(total), 0.0f, 1.0f);
}

void GenerationWorker::cancel() {
  std::lock_guard<std::mutex> lock(mutex_);  // so no later job's run can be the one stopped
  if (!busy_ || result_) return;
  cancel_requested_ = true;
  // Stops the run in flight; between runs (or after the last step) it does
  // nothing, and the job then ends as cancelled through cancel_requested_.
  c2g2_session_cancel(session_.get());
}

std::optional<GenerationResult> GenerationWorker::poll() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!result_) return std::nullopt;
  std::optional<GenerationResult> result = std::move(result_);
  result_.reset();
  busy_ = false;
  return result;
}

void GenerationWorker::thread_main() {
  for (;;) {
    GenerationJob job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || pending_.has_value(); });
      if (stopping_) return;
      job = std::move(*pending_);
      pending_.reset();
    }
    GenerationResult result = run(job);
    std::lock_guard<std::mutex> lock(mutex_);
    result_ = std::move(result);
  }
}

GenerationResult GenerationWorker::run(const GenerationJob& job) {
  try {
    use_speech(job.audio_path);
    const int64_t frames = take_shape().frames;
    if (job.expected_frames != 0 && frames != job.expected_frames)
      throw std::runtime_error("the speech " + job.audio_path + " gives takes of " + std::to_string(frames) +
                               " frames, the document's have " + std::to_string(job.expected_frames) +
                               " (has the file changed?)");
    configure_session(session_.get(), model_.get(), job);
    const c2g2_run_options options = run_options(job);
    if (cancel_requested_) return cancelled_result();
    c2g2_motion* unit = nullptr;
    c2g2_motion* real = nullptr;
    const c2g2_status status =
        job.kind == GenerationJob::Kind::kGenerate
            ? c2g2_session_generate_with_options(session_.get(), &options, &unit, &real)
            : c2g2_session_inbetween_with_options(session_.get(), &options, job.source_unit.get(), job.begin, job.end,
                                                  &unit, &real);
    const std::string message = status == C2G2_OK ? "" : c2g2_last_error_message();
    MotionHandle unit_motion = adopt(unit);
    MotionHandle real_motion = real ? adopt(real) : MotionHandle();
    if (cancel_requested_ || status == C2G2_CANCELLED) return cancelled_result();
    if (status != C2G2_OK) throw std::runtime_error(job_description(job) + ": " + message);

    steps_total_ = std::max<int64_t>(steps_total_.load(), 1);  // a finished job reads as complete
    steps_done_ = steps_total_.load();
    GenerationResult result;
    result.status = GenerationResult::Status::kFinished;
    result.take.name = job.take_name;
    result.take.unit = std::move(unit_motion);
    result.take.real = std::move(real_motion);
    result.take.settings = job.settings;
    if (job.kind == GenerationJob::Kind::kInbetween)
      result.take.origin = TakeOrigin{TakeOrigin::Kind::kInbetween, job.source_take, job.begin, job.end};
    return result;
  } catch (const std::exception& error) {
    GenerationResult result;
    result.status = GenerationResult::Status::kFailed;
    result.error = error.what();
    return result;
  }
}

// Runs on whoever holds busy_; the lock is only taken to publish the result.
void GenerationWorker::use_speech(const std::string& path) {
  if (path.empty()) throw std::runtime_error("no speech file is open");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (path == speech_path_) return;
    speech_path_.clear();  // the session's speech is in doubt until the new one is in
  }
  check(c2g2_session_set_speech_file(session_.get(), path.c_str()), "loading speech " + path);
  size_t count = 0;
  check(c2g2_session_copy_speech(session_.get(), nullptr, 0, &count), "reading the samples of " + path);
  auto samples = std::make_shared<std::vector<float>>(count);
  check(c2g2_session_copy_speech(session_.get(), samples->data(), samples->size(), &count),
        "reading the samples of " + path);
  int64_t frames = 0;
  check(c2g2_session_take_frame_count(session_.get(), &frames), "counting the take frames of " + path);
  std::lock_guard<std::mutex> lock(mutex_);
  speech_path_ = path;
  speech_samples_ = std::move(samples);
  take_frames_ = frames;
}

int32_t GenerationWorker::on_progress(int64_t done, int64_t total, void* user_data) {
  auto* worker = static_cast<GenerationWorker*>(user_data);
  worker->steps_total_ = total;
  worker->steps_done_ = done;
  // Also stops a run that began just after a cancel() found none in flight.
  return worker->cancel_requested_ ? 1 : 0;
}

}  // namespace c2g2::viewer
