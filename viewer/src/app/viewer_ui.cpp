#include "app/viewer_ui.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>

#include "app/viewer_script_reader.h"  // kMaxLiveLookaheadSeconds
#include "document/motion_data.h"
#include "document/precision_words.h"
#include "document/run_precision.h"

namespace c2g2::viewer {
namespace {

constexpr float kPanelWidth = 330.0f;
// The guidance slider's span: where the useful scales lie (scripts may go on to the model's maximum).
constexpr double kGuidanceSliderMax = 6.0;
// A live stream's hop: at most one window stride (docs/streaming.md).
constexpr int kMaxLiveHopFrames = 30;

using Limits = std::optional<c2g2_option_limits>;

std::string sampler_name(Sampler s, const Limits& limits) {
  if (s == Sampler::kDdim) return "DDIM (fast)";
  return limits ? "DDPM (official, " + std::to_string(limits->default_ddpm_steps) + " steps)" : "DDPM (official)";
}

// A precision choice as the UI names it, with what it computes in on this
// machine where that is not the choice itself: "Default (fp32)", "bf16 (fp32
// here)". A bad $C2G2_PRECISION, which every run refuses naming it, is said
// as such.
std::string precision_label(Precision choice) {
  const std::string name = choice == Precision::kDefault ? "Default" : precision_word(choice);
  try {
    const Precision runs = kernel_precision(choice);
    if (choice == Precision::kDefault) return name + " (" + precision_word(runs) + ")";
    return runs == choice ? name : name + " (" + precision_word(runs) + " here)";
  } catch (const std::runtime_error&) {
    return name + " (bad $C2G2_PRECISION)";
  }
}

const char* layout_name(ViewportLayout layout) {
  switch (layout) {
    case ViewportLayout::kCharacter: return "Character";
    case ViewportLayout::kStickFigure: return "Stick figure";
    case ViewportLayout::kOverlaid: return "Overlaid";
    case ViewportLayout::kSideBySide: return "Side by side";
  }
  return "";
}

// "Speech: jfk.wav", the whole path in a tooltip.
void source_line(const char* what, const std::string& path, const char* none) {
  const std::string name = std::filesystem::path(path).filename().string();
  ImGui::Text("%s: %s", what, path.empty() ? none : name.empty() ? path.c_str() : name.c_str());
  if (!path.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", path.c_str());
}

// The timeline's height for `lanes` lanes (at least one, so an empty one shows).
float timeline_height_for(size_t lanes) {
  return timeline_height(TimelineStyle(), static_cast<int>(std::max<size_t>(lanes, 1)));
}

// The take lanes and, once live mode has run, its lane.
size_t timeline_lanes(const ViewerController& c) {
  return c.document().data().takes.size() + (c.live() ? 1 : 0);
}

// "640 ms", or "-" before anything was measured.
std::string milliseconds_text(double seconds) {
  if (!std::isfinite(seconds)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.0f ms", seconds * 1000.0);
  return text;
}

bool key_pressed(ImGuiKey key) { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), false); }

}  // namespace

ViewerUi::ViewerUi(ViewerController& controller) : controller_(controller) {}

ViewerUi::~ViewerUi() = default;

void ViewerUi::act(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::exception& e) {
    error_ = e.what();
    show_error_ = true;
    controller_.set_status(std::string("Error: ") + e.what());
  }
}

void ViewerUi::ask_path(const std::string& title, std::string initial, std::function<void(const std::string&)> then) {
  path_request_ = {title, std::move(initial), std::move(then), true};
}

void ViewerUi::draw() {
  if (auto error = controller_.update()) {
    error_ = *error;
    show_error_ = true;
  }
  controller_.advance_playhead();

  const ImGuiViewport* main = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(main->WorkPos);
  ImGui::SetNextWindowSize(main->WorkSize);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_MenuBar |
                                 ImGuiWindowFlags_NoSavedSettings;
  ImGui::Begin("c2g2-viewer", nullptr, flags);
  menu_bar();

  const float timeline_height =
      std::max(140.0f, timeline_height_for(timeline_lanes(controller_)));
  const float status_height = ImGui::GetFrameHeightWithSpacing();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float top_height = std::max(100.0f, avail.y - timeline_height - status_height);

  ImGui::BeginChild("panels", ImVec2(kPanelWidth, top_height), true);
  ImGui::PushItemWidth(kPanelWidth * 0.55f);
  sources_panel();
  generation_panel();
  takes_panel();
  pins_panel();
  speaker_panel();
  view_panel();
  live_panel();
  ImGui::PopItemWidth();
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("viewport", ImVec2(0, top_height), true, ImGuiWindowFlags_NoScrollbar);
  viewport();
  ImGui::EndChild();

  timeline();
  ImGui::TextUnformatted(controller_.status().c_str());
  shortcuts();
  path_popup();
  error_popup();
  ImGui::End();
}

void ViewerUi::menu_bar() {
  if (!ImGui::BeginMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open speech...")) ask_path("Open speech (WAV, FLAC, OGG)", "", [this](const std::string& p) { controller_.open_audio(p); });
    if (ImGui::MenuItem("Open character...")) ask_path("Open character (.glb, .gltf; empty: mannequin)", "", [this](const std::string& p) { controller_.open_character(p); });
    if (ImGui::MenuItem("Open model...")) ask_path("Open model pack (folder)", controller_.document().data().model_path, [this](const std::string& p) { controller_.open_model(p); });
    ImGui::Separator();
    if (ImGui::MenuItem("Open session...")) ask_path("Open session (.json)", controller_.session_path(), [this](const std::string& p) { controller_.load_session(p); });
    if (ImGui::MenuItem("Save session", "Ctrl+S", false, !controller_.session_path().empty()))
      act([this] { controller_.save_session(controller_.session_path()); });
    if (ImGui::MenuItem("Save session as...")) ask_path("Save session as (.json)", controller_.session_path(), [this](const std::string& p) { controller_.save_session(p); });
    ImGui::Separator();
    const TakeId current = controller_.document().data().current_take;
    if (ImGui::MenuItem("Export take...", nullptr, false, current != kNoTake))
      ask_path("Export the current take (.glb, .gltf, .bvh, .json, .c2m)", "take.glb",
               [this, current](const std::string& p) { controller_.export_take(current, p); });
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) quit_requested_ = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const History& h = controller_.history();
    if (ImGui::MenuItem(("Undo " + h.undo_label()).c_str(), "Ctrl+Z", false, h.can_undo())) act([this] { controller_.undo(); });
    if (ImGui::MenuItem(("Redo " + h.redo_label()).c_str(), "Ctrl+Y", false, h.can_redo())) act([this] { controller_.redo(); });
    ImGui::EndMenu();
  }
  ImGui::EndMenuBar();
}

void ViewerUi::sources_panel() {
  if (!ImGui::CollapsingHeader("Sources", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const DocumentData& d = controller_.document().data();
  source_line("Model", d.model_path, "(none)");
  source_line("Speech", d.audio_path, "(none: File > Open speech)");
  source_line("Character", d.character_path, "built-in mannequin");
  ImGui::TextUnformatted(controller_.character().map_summary.c_str());
  ImGui::Text("%lld frames at %.0f fps", static_cast<long long>(controller_.frame_count()), controller_.fps());
}

void ViewerUi::generation_panel() {
  if (!ImGui::CollapsingHeader("Generate", ImGuiTreeNodeFlags_DefaultOpen)) return;
  SamplerSettings& s = controller_.settings;
  // The open model's ranges and defaults; without a model only the format's bounds.
  const Limits& limits = controller_.option_limits();
  if (ImGui::BeginCombo("Sampler", sampler_name(s.sampler, limits).c_str())) {
    for (Sampler option : {Sampler::kDdim, Sampler::kDdpm})
      if (ImGui::Selectable(sampler_name(option, limits).c_str(), s.sampler == option)) s.sampler = option;
    ImGui::EndCombo();
  }
  ImGui::InputScalar("Steps", ImGuiDataType_S64, &s.steps);
  if (limits && ImGui::IsItemHovered())
    ImGui::SetTooltip("0: the sampler's default (DDPM %lld, DDIM %lld); this model's DDIM takes at most %lld",
                      static_cast<long long>(limits->default_ddpm_steps),
                      static_cast<long long>(limits->default_ddim_steps),
                      static_cast<long long>(limits->max_ddim_steps));
  const int64_t max_steps =
      !limits ? INT64_MAX : s.sampler == Sampler::kDdim ? limits->max_ddim_steps : limits->max_ddpm_steps;
  s.steps = std::clamp<int64_t>(s.steps, 0, max_steps);
  ImGui::InputScalar("Seed", ImGuiDataType_U64, &s.seed);
  s.seed = std::min<uint64_t>(s.seed, uint64_t(kMaxSeed));
  if (s.sampler == Sampler::kDdim) {
    float eta = static_cast<float>(s.ddim_eta);
    if (ImGui::SliderFloat("DDIM eta", &eta, 0.0f, 1.0f)) s.ddim_eta = eta;
  }
  const double guidance_max = limits ? std::min(kGuidanceSliderMax, limits->max_guidance_scale) : kGuidanceSliderMax;
  float guidance = static_cast<float>(s.guidance_scale.value_or(limits ? limits->default_guidance_scale : 0.0));
  if (ImGui::SliderFloat("Guidance", &guidance, 0.0f, static_cast<float>(guidance_max),
                         s.guidance_scale ? "%.2f" : "%.2f (model's)", ImGuiSliderFlags_AlwaysClamp))
    s.guidance_scale = guidance;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("How strongly the speech steers the motion: 0 ignores it, 1 follows it plainly, more follows it "
                      "harder. Right-click: the model's own");
  if (ImGui::IsItemClicked(ImGuiMouseButton_Right)) s.guidance_scale.reset();
  if (ImGui::BeginCombo("Precision", precision_label(s.precision).c_str())) {
    for (Precision option : {Precision::kDefault, Precision::kFp32, Precision::kBf16})
      if (ImGui::Selectable(precision_label(option).c_str(), s.precision == option)) s.precision = option;
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("What the noise predictor's matrix products compute in. bf16 is faster and needs AVX-512 bf16 "
                      "or AMX; elsewhere it runs in fp32. Default: $C2G2_PRECISION, else fp32. Each take records "
                      "what ran");
  const bool busy = controller_.busy();
  if (busy) {
    ImGui::ProgressBar(controller_.progress(), ImVec2(-1, 0));
    if (ImGui::Button("Cancel")) controller_.cancel();
    return;
  }
  if (ImGui::Button("Generate take (G)")) act([this] { controller_.generate(); });
  ImGui::SameLine();
  const FrameInterval sel = controller_.view.selection;
  const bool can_inbetween = !sel.empty() && controller_.document().data().current_take != kNoTake;
  if (!can_inbetween) ImGui::BeginDisabled();
  if (ImGui::Button("In-between (I)")) act([this] { controller_.inbetween_selection(); });
  if (!can_inbetween) ImGui::EndDisabled();
  if (sel.empty())
    ImGui::TextDisabled("Drag on a take lane to select frames");
  else
    ImGui::Text("Selected frames %lld-%lld", static_cast<long long>(sel.begin), static_cast<long long>(sel.end - 1));
}

void ViewerUi::takes_panel() {
  if (!ImGui::CollapsingHeader("Takes", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const DocumentData& d = controller_.document().data();
  if (d.takes.empty()) ImGui::TextDisabled("No takes yet");
  for (const Take& take : d.takes) {
    std::string label = take.name;
    if (take.origin.kind == TakeOrigin::Kind::kInbetween)
      label += "  (in-between " + std::to_string(take.origin.begin) + "-" + std::to_string(take.origin.end - 1) + ")";
    if (take.real) label += "  [real length]";
    ImGui::PushID(static_cast<int>(take.id));
    if (ImGui::Selectable(label.c_str(), take.id == d.current_take)) act([&] { controller_.set_current_take(take.id); });
    ImGui::PopID();
  }
  if (d.current_take == kNoTake) return;
  const Take& current = controller_.document().take(d.current_take);
  // What ran, which is not what was asked for where bf16 is not available.
  if (const std::optional<std::string> ran = motion_provenance(current.unit.get(), "precision"))
    ImGui::TextDisabled("Computed in %s (asked for: %s)", ran->c_str(), precision_word(current.settings.precision));
  if (ImGui::BeginCombo("Compare with", d.comparison_take == kNoTake ? "(none)" : controller_.document().take(d.comparison_take).name.c_str())) {
    if (ImGui::Selectable("(none)", d.comparison_take == kNoTake)) act([this] { controller_.set_comparison_take(kNoTake); });
    for (const Take& take : d.takes)
      if (take.id != d.current_take && ImGui::Selectable(take.name.c_str(), take.id == d.comparison_take))
        act([&] { controller_.set_comparison_take(take.id); });
    ImGui::EndCombo();
  }
  if (ImGui::Button("Rename")) {
    rename_buffer_ = current.name;
    ImGui::OpenPopup("rename take");
  }
  ImGui::SameLine();
  if (ImGui::Button("Remove")) act([&] { controller_.remove_take(current.id); });
  ImGui::SameLine();
  if (ImGui::Button("Export..."))
    ask_path("Export " + current.name + " (.glb, .gltf, .bvh, .json, .c2m)", current.name + ".glb",
             [this, id = current.id](const std::string& p) { controller_.export_take(id, p); });
  if (ImGui::BeginPopup("rename take")) {
    ImGui::InputText("Name", &rename_buffer_);
    if (ImGui::Button("OK")) {
      act([&] { controller_.rename_take(current.id, rename_buffer_); });
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

void ViewerUi::pins_panel() {
  if (!ImGui::CollapsingHeader("Keyframe pins")) return;
  const DocumentData& d = controller_.document().data();
  for (const auto& pin : d.pins) {
    ImGui::PushID(static_cast<int>(pin.first));
    ImGui::Text("Frame %lld", static_cast<long long>(pin.first));
    ImGui::SameLine();
    if (ImGui::SmallButton("Go")) controller_.seek(double(pin.first) / controller_.fps());
    ImGui::SameLine();
    if (ImGui::SmallButton("Remove")) act([&] { controller_.remove_pin(pin.first); });
    ImGui::PopID();
  }
  // 0 in the document is the model's default; the field shows the radius a run uses.
  const Limits& limits = controller_.option_limits();
  const int64_t shown = d.pin_radius == 0 && limits ? limits->default_pin_radius : d.pin_radius;
  int64_t radius = shown;
  if (ImGui::InputScalar("Radius (frames)", ImGuiDataType_S64, &radius) && radius != shown)
    act([&] {
      controller_.set_pin_radius(limits ? std::clamp(radius, limits->min_pin_radius, limits->max_pin_radius)
                                        : std::max<int64_t>(radius, 0));
    });
  if (limits && ImGui::IsItemHovered())
    ImGui::SetTooltip("Frames regenerated on each side of a pin: %lld .. %lld for this model",
                      static_cast<long long>(limits->min_pin_radius), static_cast<long long>(limits->max_pin_radius));
  if (d.current_take == kNoTake) {
    ImGui::TextDisabled("Generate a take to pin its poses");
    return;
  }
  ImGui::InputScalar("At frame", ImGuiDataType_S64, &pin_frame_);
  ImGui::InputScalar("Pose of frame", ImGuiDataType_S64, &pin_source_frame_);
  if (ImGui::Button("Pin the current take's pose"))
    act([this, &d] { controller_.pin_take_pose(pin_frame_, d.current_take, pin_source_frame_); });
  ImGui::TextDisabled("Or right-click a take lane. Pins apply to the next run.");
}

void ViewerUi::speaker_panel() {
  if (!ImGui::CollapsingHeader("Speaker (real length)")) return;
  const SpeakerChoice& current = controller_.document().data().speaker;
  int kind = static_cast<int>(speaker_edit_.kind);
  ImGui::RadioButton("None", &kind, static_cast<int>(SpeakerChoice::Kind::kNone));
  ImGui::RadioButton("The character's own bone lengths", &kind, static_cast<int>(SpeakerChoice::Kind::kCharacterBones));
  ImGui::RadioButton("A frame of a real-length motion", &kind, static_cast<int>(SpeakerChoice::Kind::kMotionFrame));
  ImGui::RadioButton("A speaker profile", &kind, static_cast<int>(SpeakerChoice::Kind::kProfile));
  speaker_edit_.kind = static_cast<SpeakerChoice::Kind>(kind);
  if (speaker_edit_.kind == SpeakerChoice::Kind::kMotionFrame || speaker_edit_.kind == SpeakerChoice::Kind::kProfile)
    ImGui::InputText("File", &speaker_edit_.path);
  if (speaker_edit_.kind == SpeakerChoice::Kind::kMotionFrame)
    ImGui::InputScalar("Frame", ImGuiDataType_S64, &speaker_edit_.frame);
  const bool changed = speaker_edit_ != current;
  if (!changed) ImGui::BeginDisabled();
  if (ImGui::Button("Use for the next takes")) act([this] { controller_.set_speaker(speaker_edit_); });
  if (!changed) ImGui::EndDisabled();
  ImGui::Checkbox("Show real-length output", &controller_.view.real_length);
}

void ViewerUi::view_panel() {
  if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ViewState& v = controller_.view;
  if (ImGui::BeginCombo("Layout", layout_name(v.layout))) {
    for (ViewportLayout l : {ViewportLayout::kCharacter, ViewportLayout::kStickFigure, ViewportLayout::kOverlaid,
                             ViewportLayout::kSideBySide})
      if (ImGui::Selectable(layout_name(l), v.layout == l)) {
        v.layout = l;
        frame_camera_ = true;
      }
    ImGui::EndCombo();
  }
  ImGui::Checkbox("Grid", &v.show_grid);
  ImGui::SameLine();
  ImGui::Checkbox("Body capsules", &v.show_body_capsules);
  ImGui::SameLine();
  if (ImGui::Button("Frame camera")) frame_camera_ = true;
  AudioPlayer& audio = controller_.audio();
  if (audio.playing()) {
    if (ImGui::Button("Pause (Space)")) controller_.pause();
  } else if (ImGui::Button("Play (Space)")) {
    controller_.play();
  }
  ImGui::SameLine();
  float volume = audio.volume();
  ImGui::SetNextItemWidth(120);
  if (ImGui::SliderFloat("Volume", &volume, 0.0f, 1.0f)) audio.set_volume(volume);
  if (!audio.available()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("No audio device (%s): playback is silent", audio.unavailable_reason().c_str());
    ImGui::PopStyleColor();
  }
}

void ViewerUi::live_panel() {
  if (!ImGui::CollapsingHeader("Live mode", ImGuiTreeNodeFlags_DefaultOpen)) return;
  LiveStreamSettings& s = controller_.live_settings;
  const double fps = controller_.fps();
  const bool playing = controller_.live_playing();
  if (playing) ImGui::BeginDisabled();
  int hop = s.hop_frames;
  if (ImGui::SliderInt("Hop (frames)", &hop, 1, kMaxLiveHopFrames)) s.hop_frames = hop;
  float lookahead = static_cast<float>(s.lookahead_seconds);
  if (ImGui::SliderFloat("Look-ahead (s)", &lookahead, 0.0f, static_cast<float>(kMaxLiveLookaheadSeconds), "%.2f"))
    s.lookahead_seconds = lookahead;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Speech a hop hears past its first frame: more listens further ahead, and the poses come later");
  ImGui::InputScalar("Steps per hop", ImGuiDataType_S64, &s.steps);
  const Limits& limits = controller_.option_limits();
  s.steps = std::clamp<int64_t>(s.steps, 1, limits ? limits->max_ddim_steps : INT64_MAX);
  // As c2g2_stream_latency_seconds will say: the look-ahead, and at least the hop.
  ImGui::Text("Latency setting %s", milliseconds_text(std::max(s.lookahead_seconds, hop / fps)).c_str());
  // Generate's, taken when the line starts.
  const Precision precision = playing ? controller_.live()->job().settings().precision : controller_.settings.precision;
  ImGui::Text("Precision %s (Generate's)", precision_label(precision).c_str());
  if (playing) ImGui::EndDisabled();
  if (playing) {
    if (ImGui::Button("Stop live (L)")) controller_.stop_live();
  } else {
    const bool has_speech = controller_.frame_count() > 0;
    if (!has_speech) ImGui::BeginDisabled();
    if (ImGui::Button("Start live (L)")) act([this] { controller_.start_live(); });
    if (!has_speech) ImGui::EndDisabled();
  }
  const LivePlayback* live = controller_.live();
  if (!live) {
    ImGui::TextDisabled("Streams the speech in 20 ms chunks as if it were live");
    return;
  }
  const LiveStreamProgress& p = live->progress();
  const LatencySummary latency = live->latency();
  ImGui::Text("Speech %.1f / %.1f s, poses %.1f s", p.received_seconds, live->job().duration_seconds(),
              double(p.frames_ready) / fps);
  ImGui::Text("Latency now %s, p95 %s", milliseconds_text(latency.now).c_str(), milliseconds_text(latency.p95).c_str());
  ImGui::Text("Playing %s behind; %zu strokes, %zu speech onsets, %lld underruns",
              milliseconds_text(live->delay_seconds()).c_str(), p.strokes.size(), p.onsets.size(),
              static_cast<long long>(live->underruns()));
}

void ViewerUi::viewport() {
  const ImVec2 size = ImGui::GetContentRegionAvail();
  const int width = std::max(1, static_cast<int>(size.x)), height = std::max(1, static_cast<int>(size.y));
  if (!viewport_target_)
    viewport_target_ = std::make_unique<RenderTarget>(width, height);
  else if (viewport_target_->width() != width || viewport_target_->height() != height)
    viewport_target_->resize(width, height);
  if (character_revision_ != controller_.character_revision()) {
    const CharacterPreview& c = controller_.character();
    renderer_.set_character(c.mesh, c.joint_names, c.body_capsules);
    character_revision_ = controller_.character_revision();
    frame_camera_ = true;
  }
  ViewportScene scene;
  act([&] { scene = controller_.viewport_scene(); });
  if (frame_camera_) {
    controller_.view.camera.frame(renderer_.scene_bounds(scene), viewport_target_->aspect());
    scene.camera = controller_.view.camera;
    frame_camera_ = false;
  }
  act([&] { renderer_.render(scene, *viewport_target_); });
  ImGui::Image(viewport_target_->imgui_texture_id(), size, ImVec2(0, 1), ImVec2(1, 0));
  if (ImGui::IsItemHovered()) {
    const ImGuiIO& io = ImGui::GetIO();
    OrbitCamera& camera = controller_.view.camera;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
      if (io.KeyShift)
        camera.pan(-io.MouseDelta.x / size.y, io.MouseDelta.y / size.y);
      else
        camera.orbit(-io.MouseDelta.x * 0.4f, io.MouseDelta.y * 0.4f);
    }
    if (io.MouseWheel != 0.0f) camera.zoom(io.MouseWheel > 0 ? 0.9f : 1.0f / 0.9f);
  }
}

void ViewerUi::timeline() {
  if (controller_.frame_count() == 0) {
    ImGui::BeginChild("timeline", ImVec2(0, timeline_height_for(0)), true);
    ImGui::TextDisabled("Open speech (File > Open speech) to see its timeline");
    ImGui::EndChild();
    return;
  }
  if (timeline_frames_ != uint64_t(controller_.frame_count())) {
    timeline_state_.fit_requested = true;
    timeline_frames_ = uint64_t(controller_.frame_count());
  }
  const DocumentData& d = controller_.document().data();
  TimelineEvents events;
  act([&] {
    events = draw_timeline("timeline", controller_.timeline_input(), &timeline_state_, TimelineStyle(),
                           ImVec2(0, timeline_height_for(timeline_lanes(controller_))));
  });
  if (events.playhead_moved) controller_.seek(events.playhead_seconds);
  if (events.selection_changed) controller_.view.selection = events.selection;
  if (events.take_chosen && events.take >= 0 && size_t(events.take) < d.takes.size())
    act([&] { controller_.set_current_take(d.takes[size_t(events.take)].id); });
  if (events.pin_requested && events.pin_request_take >= 0 && size_t(events.pin_request_take) < d.takes.size())
    act([&] {
      controller_.pin_take_pose(events.pin_request_frame, d.takes[size_t(events.pin_request_take)].id,
                                events.pin_request_frame);
    });
  if (events.pin_moved) act([&] { controller_.move_pin(events.pin_moved_from, events.pin_moved_to); });
  if (events.pin_removed) act([&] { controller_.remove_pin(events.pin_removed_frame); });
}

void ViewerUi::shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  if (io.KeyCtrl && key_pressed(ImGuiKey_Z)) act([this] { controller_.undo(); });
  if (io.KeyCtrl && key_pressed(ImGuiKey_Y)) act([this] { controller_.redo(); });
  if (key_pressed(ImGuiKey_Space)) controller_.audio().playing() ? controller_.pause() : controller_.play();
  if (!io.KeyCtrl && ImGui::IsKeyPressed('L', false))
    act([this] { controller_.live_playing() ? controller_.stop_live() : controller_.start_live(); });
  if (controller_.busy()) return;
  if (!io.KeyCtrl && ImGui::IsKeyPressed('G', false)) act([this] { controller_.generate(); });
  if (!io.KeyCtrl && ImGui::IsKeyPressed('I', false)) act([this] { controller_.inbetween_selection(); });
}

void ViewerUi::path_popup() {
  if (path_request_.open) {
    ImGui::OpenPopup("path");
    path_request_.open = false;
  }
  if (!ImGui::BeginPopupModal("path", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::TextUnformatted(path_request_.title.c_str());
  ImGui::SetNextItemWidth(480);
  const bool entered = ImGui::InputText("##path", &path_request_.path, ImGuiInputTextFlags_EnterReturnsTrue);
  if (ImGui::Button("OK") || entered) {
    ImGui::CloseCurrentPopup();
    const auto then = path_request_.then;
    const std::string path = path_request_.path;
    act([&] { then(path); });
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void ViewerUi::error_popup() {
  if (show_error_) {
    ImGui::OpenPopup("Error");
    show_error_ = false;
  }
  if (!ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::PushTextWrapPos(560);
  ImGui::TextUnformatted(error_.c_str());
  ImGui::PopTextWrapPos();
  if (ImGui::Button("OK")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace c2g2::viewer
