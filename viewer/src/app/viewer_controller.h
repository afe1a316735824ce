// What the viewer does, without any UI: the sources it opened (model, speech,
// character), the undoable document, background generation, playback and
// the view state (playhead, selection, layout, camera). The ImGui panels and
// the headless script runner both drive it, so a scripted session exercises
// exactly what a user's clicks do.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/live_playback.h"
#include "app/take_preview.h"
#include "audio/audio_player.h"
#include "document/generation_worker.h"
#include "document/history.h"
#include "render/orbit_camera.h"
#include "render/viewport_scene.h"
#include "timeline/timeline_hit_test.h"
#include "timeline/timeline_widget.h"
#include "timeline/waveform_summary.h"

namespace c2g2::viewer {

// What the user looks at; not part of the document (not undone, not saved).
struct ViewState {
  double playhead_seconds = 0.0;
  FrameInterval selection;
  ViewportLayout layout = ViewportLayout::kOverlaid;
  bool show_grid = true;
  bool show_body_capsules = false;  // what retargeting keeps the hands out of
  // Show the take's real-length output (the speaker decoder's, when the take
  // has one) as the stick figure instead of its unit vectors.
  bool real_length = false;
  OrbitCamera camera;
};

class ViewerController {
 public:
  // `threads`: compute threads of each generation run (0 = all cores).
  explicit ViewerController(int32_t threads = 0);
  ~ViewerController();
  ViewerController(const ViewerController&) = delete;
  ViewerController& operator=(const ViewerController&) = delete;

  // Sources. Each throws std::runtime_error naming the file and problem and
  // then changes nothing. New speech or a model of another shape drops the
  // takes and pins (an undoable step).
  void open_model(const std::string& pack_dir);
  void open_audio(const std::string& path);
  void open_character(const std::string& path);  // "" = the built-in mannequin
  void load_session(const std::string& path);
  void save_session(const std::string& path);
  const std::string& session_path() const { return session_path_; }

  // Generation, on the worker thread. The sampler settings apply to the next run.
  SamplerSettings settings;
  void generate();
  // Regenerates the selected frames of the current take into a new take.
  void inbetween_selection();
  void cancel();
  bool busy() const;
  float progress() const;
  // Call once per frame: a finished run, or a live line streamed to its end,
  // becomes the current take (an undoable step); returns the error of a
  // failed one (a cancelled one only sets the status line).
  std::optional<std::string> update();
  // Blocks until the running job has ended and update()s (scripts); returns
  // the error of a failed run.
  std::optional<std::string> wait();

  // Live mode: the document's speech streamed as if it were live, the
  // character playing the stream's poses behind it. The stream's own
  // settings apply to the next start; its seed, DDIM eta, guidance and
  // precision are the sampler settings'. When the line has streamed, it
  // becomes the current take ("Live 1", an undoable step); a line stopped
  // early leaves no take. Opening other sources stops it.
  LiveStreamSettings live_settings;
  // Throws std::runtime_error without model or speech, while live mode
  // runs, or with the stream's message when it refuses the settings.
  void start_live();
  void stop_live();
  // From start_live() until the playhead has played the line (or stop_live()).
  bool live_playing() const { return live_ && live_->playing(); }
  // The last live run, kept (for the timeline and the readouts) until the
  // next one or other speech; null before the first.
  const LivePlayback* live() const { return live_.get(); }
  // The take the last live run made; kNoTake until its line has streamed.
  TakeId live_take() const { return live_take_; }

  // Undoable edits; each throws std::runtime_error (changing nothing) when it
  // does not apply.
  const Document& document() const { return history_.document(); }
  const History& history() const { return history_; }
  void undo();
  void redo();
  void set_current_take(TakeId id);
  void set_comparison_take(TakeId id);
  void rename_take(TakeId id, const std::string& name);
  void remove_take(TakeId id);
  // Pins `frame` to the pose take `source` has at `source_frame`.
  void pin_take_pose(int64_t frame, TakeId source, int64_t source_frame);
  void move_pin(int64_t from, int64_t to);
  void remove_pin(int64_t frame);
  void set_pin_radius(int64_t frames);
  void set_speaker(SpeakerChoice speaker);

  // .glb / .gltf (the character with the take as its animation), .bvh (the
  // character's skeleton) or .json / .c2m (the generated motion itself),
  // written atomically.
  void export_take(TakeId id, const std::string& path);

  // Playback: the audio clock drives the playhead while playing.
  AudioPlayer& audio() { return *audio_; }
  void play();
  void pause();
  void seek(double seconds);
  // While playing, moves the playhead to the audio position (in live mode
  // update() moves it, behind the speech by the stream's latency).
  void advance_playhead();

  ViewState view;
  // Take frames (0 without speech or model) and motion frames per second.
  int64_t frame_count() const { return document().data().take_shape.frames; }
  double fps() const { return fps_; }
  // The open model's option ranges and defaults (c2g2_model_option_limits):
  // what the UI offers; empty without a model.
  const std::optional<c2g2_option_limits>& option_limits() const { return option_limits_; }
  int64_t playhead_frame() const;
  const WaveformSummary* waveform() const { return waveform_.get(); }
  const std::vector<int64_t>& onset_frames() const { return onset_frames_; }
  TimelineInput timeline_input() const;

  // The character being shown (its mesh and joint names): the renderer
  // reloads it whenever character_revision() changes.
  const CharacterPreview& character() const { return *character_; }
  uint64_t character_revision() const { return character_revision_; }
  // The scene at the playhead: the current take on the character, the stick
  // figure of the current take (or of the comparison take, beside it).
  ViewportScene viewport_scene();

  // Status line text ("Generated Take 3 in 2.1 s", errors).
  const std::string& status() const { return status_; }
  void set_status(std::string text) { status_ = std::move(text); }

 private:
  void refresh_speech_views();
  std::optional<std::string> update_live();
  // Other sources: the last live run no longer belongs to the document.
  void forget_live();
  void edit(const std::string& label, const std::function<void(Document&)>& change);
  const Take& current_take() const;
  TakePreview& preview_of(const Take& take);

  int32_t threads_;
  double fps_ = 15.0;
  std::optional<c2g2_option_limits> option_limits_;
  History history_;
  ModelHandle model_;
  std::unique_ptr<GenerationWorker> worker_;
  std::unique_ptr<LivePlayback> live_;
  TakeId live_take_ = kNoTake;
  std::unique_ptr<AudioPlayer> audio_;
  std::unique_ptr<CharacterPreview> character_;
  uint64_t character_revision_ = 0;
  std::unique_ptr<WaveformSummary> waveform_;
  std::vector<double> onset_seconds_;  // of the speech, what an export marks
  std::vector<int64_t> onset_frames_;
  TakePreviewCache previews_;
  std::string session_path_;
  std::string status_;
  double job_started_ = 0.0;
};

}  // namespace c2g2::viewer
