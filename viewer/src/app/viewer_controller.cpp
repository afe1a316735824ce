#include "app/viewer_controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "document/generation_job.h"
#include "document/motion_data.h"
#include "document/session_file.h"
#include "render/sdk_sources.h"
#include "timeline/onset_markers.h"

namespace c2g2::viewer {
namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string extension_of(const std::string& path) {
  const size_t dot = path.rfind('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// What the controller keeps of a model besides its worker.
struct ModelFacts {
  double fps = 15.0;
  c2g2_option_limits limits{};
};

ModelFacts read_model_facts(const ModelHandle& model) {
  ModelFacts facts;
  check(c2g2_model_fps(model.get(), &facts.fps), "c2g2_model_fps");
  c2g2_option_limits_init(&facts.limits);
  check(c2g2_model_option_limits(model.get(), &facts.limits), "c2g2_model_option_limits");
  return facts;
}

}  // namespace

ViewerController::ViewerController(int32_t threads)
    : threads_(threads), audio_(std::make_unique<AudioPlayer>()), character_(load_character_preview("")) {}

ViewerController::~ViewerController() = default;

void ViewerController::open_model(const std::string& pack_dir) {
  const ModelHandle model = load_model(pack_dir);
  auto worker = std::make_unique<GenerationWorker>(model);
  const std::string audio = document().data().audio_path;
  if (!audio.empty()) worker->load_speech(audio);
  const TakeShape shape = worker->take_shape();
  const ModelFacts facts = read_model_facts(model);
  edit("Open model", [&](Document& d) { d.set_model(pack_dir, shape); });
  forget_live();
  model_ = model;
  worker_ = std::move(worker);
  fps_ = facts.fps;
  option_limits_ = facts.limits;
  status_ = "Opened model " + pack_dir;
}

void ViewerController::open_audio(const std::string& path) {
  if (!worker_) throw std::runtime_error(path + ": open a model before the speech");
  if (worker_->busy()) throw std::runtime_error(path + ": wait for the running generation to finish or cancel it");
  worker_->load_speech(path);
  const TakeShape shape = worker_->take_shape();
  edit("Open speech", [&](Document& d) { d.set_audio(path, shape); });
  forget_live();
  refresh_speech_views();
  view.selection = {};
  seek(0.0);
  status_ = "Opened speech " + path + " (" + std::to_string(shape.frames) + " frames)";
}

void ViewerController::open_character(const std::string& path) {
  auto preview = load_character_preview(path);
  edit("Open character", [&](Document& d) { d.set_character(path); });
  character_ = std::move(preview);
  ++character_revision_;
  previews_.clear();
  status_ = "Opened character " + (path.empty() ? std::string("(built-in mannequin)") : path);
}

void ViewerController::refresh_speech_views() {
  const auto samples = worker_->speech_samples();
  if (!samples || samples->empty()) {
    waveform_.reset();
    onset_seconds_.clear();
    onset_frames_.clear();
    return;
  }
  waveform_ = std::make_unique<WaveformSummary>(*samples, GenerationWorker::kSpeechSampleRate);
  onset_seconds_ = detect_onset_seconds(*samples, GenerationWorker::kSpeechSampleRate);
  onset_frames_ = viewer::onset_frames(onset_seconds_, fps_, frame_count());
  audio_->load(*samples, GenerationWorker::kSpeechSampleRate);
}

void ViewerController::load_session(const std::string& path) {
  Document loaded = viewer::load_session(path);
  const DocumentData& data = loaded.data();
  const ModelHandle model = load_model(data.model_path);
  auto worker = std::make_unique<GenerationWorker>(model);
  if (!data.audio_path.empty()) worker->load_speech(data.audio_path);
  if (worker->take_shape() != data.take_shape)
    throw std::runtime_error(path + ": its takes have " + std::to_string(data.take_shape.frames) +
                             " frames, but its speech and model now make takes of " +
                             std::to_string(worker->take_shape().frames));
  auto character = load_character_preview(data.character_path);
  const ModelFacts facts = read_model_facts(model);
  fps_ = facts.fps;
  option_limits_ = facts.limits;
  forget_live();
  model_ = model;
  worker_ = std::move(worker);
  character_ = std::move(character);
  ++character_revision_;
  previews_.clear();
  history_.reset(std::move(loaded));
  history_.mark_saved();
  session_path_ = path;
  refresh_speech_views();
  view.selection = {};
  seek(0.0);
  status_ = "Loaded session " + path;
}

void ViewerController::save_session(const std::string& path) {
  viewer::save_session(document(), path);
  history_.mark_saved();
  session_path_ = path;
  status_ = "Saved session " + path;
}

void ViewerController::generate() {
  if (!worker_) throw std::runtime_error("open a model first");
  worker_->start(make_generate_job(document(), settings, character_->character, threads_));
  job_started_ = now_seconds();
  status_ = "Generating...";
}

void ViewerController::inbetween_selection() {
  if (!worker_) throw std::runtime_error("open a model first");
  const Take& source = current_take();
  if (view.selection.empty()) throw std::runtime_error("select the frames to in-between on the timeline first");
  worker_->start(make_inbetween_job(document(), source.id, view.selection.begin, view.selection.end, settings,
                                    character_->character, threads_));
  job_started_ = now_seconds();
  status_ = "In-betweening frames " + std::to_string(view.selection.begin) + "-" +
            std::to_string(view.selection.end - 1) + " of " + source.name + "...";
}

void ViewerController::cancel() {
  if (worker_) worker_->cancel();
}

bool ViewerController::busy() const { return worker_ && worker_->busy(); }

float ViewerController::progress() const { return worker_ ? worker_->progress() : 0.0f; }

void ViewerController::start_live() {
  if (!worker_) throw std::runtime_error("live mode: open a model first");
  if (frame_count() == 0) throw std::runtime_error("live mode: open speech first");
  if (live_playing()) throw std::runtime_error("live mode is already running: stop it first");
  LiveStreamSettings stream = live_settings;
  stream.seed = settings.seed;
  stream.ddim_eta = settings.ddim_eta;
  stream.guidance_scale = settings.guidance_scale;
  stream.precision = settings.precision;
  live_.reset();  // the last run's stream goes before the next one starts
  live_ = std::make_unique<LivePlayback>(model_, worker_->speech_samples(), stream);
  live_take_ = kNoTake;
  // At real time the speech is heard as it is fed; faster, it would be noise.
  if (stream.speed == 1.0) audio_->play_from(0.0);
  else audio_->pause();
  view.playhead_seconds = 0.0;
  status_ = "Live: streaming " + document().data().audio_path;
}

void ViewerController::forget_live() {
  live_.reset();
  live_take_ = kNoTake;
}

void ViewerController::stop_live() {
  if (!live_playing()) return;
  live_.reset();
  audio_->pause();
  status_ = "Live mode stopped: the line made no take";
}

std::optional<std::string> ViewerController::update_live() {
  if (!live_playing()) return std::nullopt;
  try {
    live_->update();
    view.playhead_seconds = std::min(live_->playhead_seconds(), double(std::max<int64_t>(0, frame_count() - 1)) / fps_);
    const LiveStreamProgress& p = live_->progress();
    if (!p.error.empty()) throw std::runtime_error(p.error);
    if (p.finished && live_take_ == kNoTake) {
      const LiveStreamSettings& s = live_->job().settings();
      Take take;
      take.name = document().unused_take_name("Live");
      take.unit = live_->job().motion(frame_count());
      take.settings = SamplerSettings{Sampler::kDdim, s.steps, s.ddim_eta, s.seed, s.guidance_scale, s.precision};
      const std::string name = take.name;
      edit("Add " + name, [&](Document& d) {
        live_take_ = d.add_take(std::move(take));
        d.set_current_take(live_take_);
      });
      char latency[96];
      std::snprintf(latency, sizeof latency, "latency p95 %.0f ms (setting %.0f ms)", live_->latency().p95 * 1000,
                    live_->job().latency_setting_seconds() * 1000);
      status_ = "Streamed " + name + ": " + latency;
    }
  } catch (const std::exception& e) {
    live_.reset();
    audio_->pause();
    status_ = std::string("Live mode failed: ") + e.what();
    return status_;
  }
  return std::nullopt;
}

std::optional<std::string> ViewerController::update() {
  if (auto error = update_live()) return error;
  if (!worker_) return std::nullopt;
  std::optional<GenerationResult> result = worker_->poll();
  if (!result) return std::nullopt;
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.2f s", now_seconds() - job_started_);
  switch (result->status) {
    case GenerationResult::Status::kFinished: {
      const std::string name = result->take.name;
      edit("Add " + name, [&](Document& d) { d.set_current_take(d.add_take(std::move(result->take))); });
      status_ = "Made " + name + " in " + seconds;
      return std::nullopt;
    }
    case GenerationResult::Status::kCancelled:
      status_ = "Cancelled";  // the user asked for it: nothing more to tell
      return std::nullopt;
    case GenerationResult::Status::kFailed:
      status_ = "Generation failed: " + result->error;
      return status_;
  }
  return std::nullopt;
}

std::optional<std::string> ViewerController::wait() {
  while (busy()) {
    if (auto error = update()) return error;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return std::nullopt;
}

void ViewerController::edit(const std::string& label, const std::function<void(Document&)>& change) {
  history_.apply(label, change);
  previews_.keep_only(document().data().takes);
}

void ViewerController::undo() {
  if (!history_.undo()) throw std::runtime_error("nothing to undo");
  previews_.keep_only(document().data().takes);
}

void ViewerController::redo() {
  if (!history_.redo()) throw std::runtime_error("nothing to redo");
}

const Take& ViewerController::current_take() const {
  const TakeId id = document().data().current_take;
  if (id == kNoTake) throw std::runtime_error("there is no take yet: generate one first");
  return document().take(id);
}

void ViewerController::set_current_take(TakeId id) {
  edit("Choose take", [&](Document& d) { d.set_current_take(id); });
}

void ViewerController::set_comparison_take(TakeId id) {
  edit("Compare takes", [&](Document& d) { d.set_comparison_take(id); });
}

void ViewerController::rename_take(TakeId id, const std::string& name) {
  edit("Rename take", [&](Document& d) { d.rename_take(id, name); });
}

void ViewerController::remove_take(TakeId id) {
  edit("Remove take", [&](Document& d) { d.remove_take(id); });
}

void ViewerController::pin_take_pose(int64_t frame, TakeId source, int64_t source_frame) {
  Pose pose = motion_pose(document().take(source).unit.get(), source_frame);
  edit("Pin frame " + std::to_string(frame), [&](Document& d) { d.set_pin(frame, std::move(pose)); });
}

void ViewerController::move_pin(int64_t from, int64_t to) {
  edit("Move pin", [&](Document& d) { d.move_pin(from, to); });
}

void ViewerController::remove_pin(int64_t frame) {
  edit("Remove pin", [&](Document& d) { d.remove_pin(frame); });
}

void ViewerController::set_pin_radius(int64_t frames) {
  edit("Pin radius", [&](Document& d) { d.set_pin_radius(frames); });
}

void ViewerController::set_speaker(SpeakerChoice speaker) {
  edit("Choose speaker", [&](Document& d) { d.set_speaker(std::move(speaker)); });
}

TakePreview& ViewerController::preview_of(const Take& take) { return previews_.get(take, *character_); }

void ViewerController::export_take(TakeId id, const std::string& path) {
  const Take& take = document().take(id);
  const std::string ext = extension_of(path);
  if (ext == ".json" || ext == ".c2m") {
    check(c2g2_motion_write_file(take.unit.get(), path.c_str(), 0), "export " + path);
  } else if (ext == ".glb" || ext == ".gltf" || ext == ".bvh") {
    // The take's strokes and the speech's onsets, as c2g2 generate marks them.
    size_t count = 0;
    check(c2g2_motion_strokes(take.unit.get(), nullptr, 0, &count), "export " + path);
    std::vector<double> strokes(count);
    check(c2g2_motion_strokes(take.unit.get(), strokes.data(), strokes.size(), &count), "export " + path);
    std::vector<c2g2_marker> markers;
    for (const double t : strokes) markers.push_back({t, "stroke", nullptr});
    for (const double t : onset_seconds_) markers.push_back({t, "speech_onset", nullptr});
    c2g2_export_options options;
    c2g2_export_options_init(&options);
    const std::string animation = take.name;
    options.animation_name = animation.c_str();
    options.markers = markers.data();
    options.marker_count = markers.size();
    check(c2g2_clip_export_file(preview_of(take).clip.get(), path.c_str(), &options), "export " + path);
  } else {
    throw std::runtime_error(path + ": export as .glb, .gltf, .bvh, .json or .c2m");
  }
  status_ = "Exported " + take.name + " to " + path;
}

void ViewerController::play() {
  if (frame_count() == 0) return;
  audio_->play_from(view.playhead_seconds);
}

void ViewerController::pause() { audio_->pause(); }

void ViewerController::seek(double seconds) {
  const double end = frame_count() > 0 ? double(frame_count() - 1) / fps_ : 0.0;
  view.playhead_seconds = std::clamp(seconds, 0.0, end);
  audio_->seek(view.playhead_seconds);
}

void ViewerController::advance_playhead() {
  if (live_playing()) return;  // update() moves it with the stream
  if (!audio_->playing()) return;
  const double end = frame_count() > 0 ? double(frame_count() - 1) / fps_ : 0.0;
  view.playhead_seconds = std::min(audio_->position(), end);
}

int64_t ViewerController::playhead_frame() const {
  if (frame_count() == 0) return 0;
  return std::clamp<int64_t>(std::llround(view.playhead_seconds * fps_), 0, frame_count() - 1);
}

TimelineInput ViewerController::timeline_input() const {
  const DocumentData& d = document().data();
  TimelineInput in;
  in.frame_count = d.take_shape.frames;
  in.fps = fps_;
  in.waveform = waveform_.get();
  in.onset_frames = onset_frames_;
  for (size_t i = 0; i < d.takes.size(); ++i) {
    const Take& take = d.takes[i];
    TimelineTake lane;
    lane.name = take.name;
    if (take.origin.kind == TakeOrigin::Kind::kInbetween) lane.edited_intervals.push_back({take.origin.begin, take.origin.end});
    in.takes.push_back(std::move(lane));
    if (take.id == d.current_take) in.current_take = int(i);
    if (take.id == d.comparison_take) in.compare_take = int(i);
  }
  for (const auto& pin : d.pins) in.pin_frames.push_back(pin.first);
  in.selection = view.selection;
  in.playhead_seconds = view.playhead_seconds;
  if (live_) {
    const LiveStreamProgress& p = live_->progress();
    in.live.shown = true;
    in.live.frames_ready = std::min(p.frames_ready, in.frame_count);
    in.live.received_seconds = p.received_seconds;
    in.live.stroke_seconds = p.strokes;
    in.live.onset_seconds = p.onsets;
    in.live.p95_latency_seconds = live_->latency().p95;
  }
  return in;
}

ViewportScene ViewerController::viewport_scene() {
  ViewportScene scene;
  scene.layout = view.layout;
  scene.show_grid = view.show_grid;
  scene.show_body_capsules = view.show_body_capsules;
  scene.camera = view.camera;
  if (live_playing()) {
    const LivePlayback::Pose& pose = live_->pose(*character_, character_revision_);
    scene.character_pose = pose.character;
    scene.stick_figure = pose.figure;
    return scene;
  }
  const DocumentData& d = document().data();
  if (d.current_take == kNoTake) return scene;
  const Take& current = document().take(d.current_take);
  scene.character_pose = sample_clip_pose(preview_of(current).clip.get(), view.playhead_seconds);
  const Take& figure_take = d.comparison_take != kNoTake ? document().take(d.comparison_take) : current;
  const TakePreview& figure = preview_of(figure_take);
  const StickFigureMotion& motion = view.real_length && figure.real ? *figure.real : figure.unit;
  scene.stick_figure = motion.frame_at_time(view.playhead_seconds);
  return scene;
}

}  // namespace c2g2::viewer
