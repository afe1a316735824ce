#include "document/document.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "document/motion_data.h"

namespace c2g2::viewer {
namespace {

[[noreturn]] void fail(const std::string& message) { throw std::runtime_error(message); }


std::string take_label(const Take& take) { return "take " + std::to_string(take.id) + " '" + take.name + "'"; }

void check_shape(const TakeShape& shape) {
  if (shape.frames < 0 || shape.frames > kMaxTakeFrames)
    fail("take shape: " + std::to_string(shape.frames) + " frames is outside 0.." + std::to_string(kMaxTakeFrames));
  if (shape.pose_dim < 0 || shape.pose_dim > kMaxPoseDim || shape.pose_dim % 3 != 0)
    fail("take shape: pose_dim " + std::to_string(shape.pose_dim) + " is not a multiple of 3 in 0.." +
         std::to_string(kMaxPoseDim));
}

void check_take_name(const std::string& name) {
  if (name.empty()) fail("a take name must not be empty");
  if (name.size() > kMaxTakeNameBytes)
    fail("take name '" + name.substr(0, 32) + "...' is longer than " + std::to_string(kMaxTakeNameBytes) + " bytes");
  for (const char c : name)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      fail("take name '" + name + "' contains a control character");
}

void check_settings(const SamplerSettings& settings, const std::string& owner) {
  if (settings.sampler != Sampler::kDdpm && settings.sampler != Sampler::kDdim)
    fail(owner + ": unknown sampler " + std::to_string(static_cast<int>(settings.sampler)));
  if (settings.precision != Precision::kDefault && settings.precision != Precision::kFp32 &&
      settings.precision != Precision::kBf16)
    fail(owner + ": unknown precision " + std::to_string(static_cast<int>(settings.precision)));
  if (settings.steps < 0) fail(owner + ": " + std::to_string(settings.steps) + " sampler steps is negative");
  if (settings.seed > static_cast<uint64_t>(kMaxSeed))
    fail(owner + ": seed " + std::to_string(settings.seed) + " is above " + std::to_string(kMaxSeed));
  if (!std::isfinite(settings.ddim_eta) || settings.ddim_eta < 0.0 || settings.ddim_eta > 1.0)
    fail(owner + ": DDIM eta " + std::to_string(settings.ddim_eta) + " is outside [0, 1]");
  if (settings.guidance_scale && !(std::isfinite(*settings.guidance_scale) && *settings.guidance_scale >= 0.0))
    fail(owner + ": guidance scale " + std::to_string(*settings.guidance_scale) + " is not a number of at least 0");
}

void check_take_motion(const MotionHandle& motion, int32_t representation, const TakeShape& shape,
                       const std::string& what) {
  const MotionInfo info = motion_info(motion.get());
  if (info.representation != representation)
    fail(what + " is " + (info.representation == C2G2_REPRESENTATION_UNIT ? "a unit" : "a real-length") +
         " motion, expected " + (representation == C2G2_REPRESENTATION_UNIT ? "a unit" : "a real-length") + " one");
  if (info.frames != shape.frames || info.pose_dim != shape.pose_dim)
    fail(what + " has " + std::to_string(info.frames) + " frames of " + std::to_string(info.pose_dim) +
         " floats, the takes of this speech and model have " + std::to_string(shape.frames) + " frames of " +
         std::to_string(shape.pose_dim));
}

void check_take(const Take& take, const TakeShape& shape) {
  const std::string label = take_label(take);
  if (take.id < 1) fail(label + ": take ids start at 1");
  check_take_name(take.name);
  if (shape.frames < 1 || shape.pose_dim < 3)
    fail(label + ": takes need speech and a model first (the document has no take shape)");
  if (!take.unit) fail(label + ": has no unit motion");
  check_take_motion(take.unit, C2G2_REPRESENTATION_UNIT, shape, label + ": unit motion");
  if (take.real) check_take_motion(take.real, C2G2_REPRESENTATION_REAL_LENGTH, shape, label + ": real-length motion");
  check_settings(take.settings, label);
  const TakeOrigin& origin = take.origin;
  if (origin.kind == TakeOrigin::Kind::kGenerated) {
    if (origin.source != kNoTake || origin.begin != 0 || origin.end != 0)
      fail(label + ": a generated take has no source take or interval");
  } else if (origin.kind == TakeOrigin::Kind::kInbetween) {
    if (origin.source < 1 || origin.source >= take.id)
      fail(label + ": in-betweened from take " + std::to_string(origin.source) + ", which is not an earlier take");
    if (origin.begin < 0 || origin.begin >= origin.end || origin.end > shape.frames)
      fail(label + ": in-between interval [" + std::to_string(origin.begin) + ", " + std::to_string(origin.end) +
           ") is not inside the take's " + std::to_string(shape.frames) + " frames");
  } else {
    fail(label + ": unknown origin kind " + std::to_string(static_cast<int>(origin.kind)));
  }
}

void check_pin_frame(int64_t frame, const TakeShape& shape) {
  if (shape.frames < 1) fail("pin at frame " + std::to_string(frame) + ": there is no speech to pin a take of");
  if (frame < 0 || frame >= shape.frames)
    fail("pin at frame " + std::to_string(frame) + " is outside the take's frames 0.." +
         std::to_string(shape.frames - 1));
}

// Bone lengths of a pose, after checking its size and numbers.
// A pose is used as given, as the SDK does: a pin taken from a take must
// reproduce that frame, and generated frames are not exactly unit length.
void check_pin_pose(int64_t frame, const Pose& pose, const TakeShape& shape) {
  const std::string label = "pin at frame " + std::to_string(frame);
  if (static_cast<int64_t>(pose.size()) != shape.pose_dim)
    fail(label + ": pose has " + std::to_string(pose.size()) + " floats, the model's pose_dim is " +
         std::to_string(shape.pose_dim));
  for (size_t i = 0; i < pose.size(); i += 3) {
    const double x = pose[i], y = pose[i + 1], z = pose[i + 2];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      fail(label + ": bone " + std::to_string(i / 3) + " is not a finite vector");
    if (std::sqrt(x * x + y * y + z * z) < 1e-6)
      fail(label + ": bone " + std::to_string(i / 3) + " has zero length, it has no direction");
  }
}

void check_pin(int64_t frame, const Pose& pose, const TakeShape& shape) {
  check_pin_frame(frame, shape);
  check_pin_pose(frame, pose, shape);
}

void check_pin_radius(int64_t frames) {
  if (frames < 0) fail("pin radius " + std::to_string(frames) + " is negative (0 is the model's default)");
}

void check_speaker(const SpeakerChoice& speaker) {
  switch (speaker.kind) {
    case SpeakerChoice::Kind::kNone:
    case SpeakerChoice::Kind::kCharacterBones:
      if (!speaker.path.empty() || speaker.frame != 0)
        fail("speaker: the chosen reference takes no file and no frame");
      return;
    case SpeakerChoice::Kind::kMotionFrame:
      if (speaker.path.empty()) fail("speaker: a motion frame reference needs a real-length motion file");
      if (speaker.frame < 0 || speaker.frame >= kMaxTakeFrames)
        fail("speaker: motion frame " + std::to_string(speaker.frame) + " is outside 0.." +
             std::to_string(kMaxTakeFrames - 1));
      return;
    case SpeakerChoice::Kind::kProfile:
      if (speaker.path.empty()) fail("speaker: a profile reference needs a speaker profile file");
      if (speaker.frame != 0) fail("speaker: a profile reference takes no frame");
      return;
  }
  fail("speaker: unknown reference kind " + std::to_string(static_cast<int>(speaker.kind)));
}

void check_take_reference(TakeId id, const DocumentData& data, const std::string& role) {
  if (id == kNoTake) return;
  const bool known =
      std::any_of(data.takes.begin(), data.takes.end(), [id](const Take& take) { return take.id == id; });
  if (!known) fail(role + " " + std::to_string(id) + " is not a take of the document");
}

void check_name_unused(const DocumentData& data, const std::string& name, TakeId except) {
  for (const Take& other : data.takes)
    if (other.id != except && other.name == name)
      fail("the name '" + name + "' is already used by take " + std::to_string(other.id));
}

void check_document(const DocumentData& data) {
  check_shape(data.take_shape);
  if (data.takes.size() > kMaxTakes)
    fail(std::to_string(data.takes.size()) + " takes is more than the limit of " + std::to_string(kMaxTakes));
  TakeId previous = kNoTake;
  std::map<std::string, TakeId> names;
  for (const Take& take : data.takes) {
    check_take(take, data.take_shape);
    if (take.id <= previous) fail(take_label(take) + ": take ids must be unique and ascending");
    const auto [earlier, unused] = names.emplace(take.name, take.id);
    if (!unused) fail(take_label(take) + ": the name is already used by take " + std::to_string(earlier->second));
    previous = take.id;
  }
  if (data.next_take_id <= previous || data.next_take_id < 1)
    fail("next take id " + std::to_string(data.next_take_id) + " is not larger than every take id");
  check_take_reference(data.current_take, data, "current take");
  check_take_reference(data.comparison_take, data, "comparison take");
  for (const auto& [frame, pose] : data.pins) check_pin(frame, pose, data.take_shape);
  check_pin_radius(data.pin_radius);
  check_speaker(data.speaker);
}

}  // namespace

bool operator==(const SamplerSettings& a, const SamplerSettings& b) {
  return a.sampler == b.sampler && a.steps == b.steps && a.ddim_eta == b.ddim_eta &&
         a.guidance_scale == b.guidance_scale && a.seed == b.seed && a.precision == b.precision;
}

bool operator==(const TakeOrigin& a, const TakeOrigin& b) {
  return a.kind == b.kind && a.source == b.source && a.begin == b.begin && a.end == b.end;
}

bool operator==(const Take& a, const Take& b) {
  return a.id == b.id && a.name == b.name && a.settings == b.settings && a.origin == b.origin &&
         motions_bit_equal(a.unit.get(), b.unit.get()) && motions_bit_equal(a.real.get(), b.real.get());
}

bool operator==(const SpeakerChoice& a, const SpeakerChoice& b) {
  return a.kind == b.kind && a.path == b.path && a.frame == b.frame;
}

bool operator==(const Document& a, const Document& b) {
  const DocumentData& x = a.data();
  const DocumentData& y = b.data();
  return x.audio_path == y.audio_path && x.character_path == y.character_path && x.model_path == y.model_path &&
         x.take_shape == y.take_shape && x.takes == y.takes && x.next_take_id == y.next_take_id &&
         x.current_take == y.current_take && x.comparison_take == y.comparison_take && x.pins == y.pins &&
         x.pin_radius == y.pin_radius && x.speaker == y.speaker;
}

Document::Document(DocumentData data) : data_(std::move(data)) { check_document(data_); }

namespace {

// Takes and pins of another shape than `shape` no longer fit: they go.
void reshape(DocumentData& data, TakeShape shape) {
  data.take_shape = shape;
  data.takes.clear();
  data.pins.clear();
  data.current_take = data.comparison_take = kNoTake;
  check_shape(data.take_shape);
}

}  // namespace

void Document::set_audio(const std::string& path, TakeShape shape) {
  DocumentData next = data_;
  next.audio_path = path;
  reshape(next, shape);  // new speech: every take is of other speech
  data_ = std::move(next);
}

void Document::set_model(const std::string& path, TakeShape shape) {
  DocumentData next = data_;
  next.model_path = path;
  if (shape != data_.take_shape) reshape(next, shape);
  data_ = std::move(next);
}

void Document::set_character(const std::string& path) { data_.character_path = path; }

const Take* Document::find_take(TakeId id) const {
  for (const Take& take : data_.takes)
    if (take.id == id) return &take;
  return nullptr;
}

const Take& Document::take(TakeId id) const {
  const Take* found = find_take(id);
  if (!found) fail("take " + std::to_string(id) + " is not a take of the document");
  return *found;
}

TakeId Document::add_take(Take take) {
  if (data_.takes.size() >= kMaxTakes)
    fail("cannot add a take: the document already has the limit of " + std::to_string(kMaxTakes));
  take.id = data_.next_take_id;
  check_take(take, data_.take_shape);
  check_name_unused(data_, take.name, kNoTake);
  data_.next_take_id = take.id + 1;
  data_.takes.push_back(std::move(take));
  return data_.takes.back().id;
}

void Document::remove_take(TakeId id) {
  const auto found =
      std::find_if(data_.takes.begin(), data_.takes.end(), [id](const Take& take) { return take.id == id; });
  if (found == data_.takes.end()) fail("cannot remove take " + std::to_string(id) + ": no such take");
  const auto position = data_.takes.erase(found);
  if (data_.current_take == id) {
    if (position != data_.takes.end())
      data_.current_take = position->id;
    else
      data_.current_take = data_.takes.empty() ? kNoTake : data_.takes.back().id;
  }
  if (data_.comparison_take == id) data_.comparison_take = kNoTake;
}

void Document::rename_take(TakeId id, const std::string& name) {
  take(id);
  check_take_name(name);
  check_name_unused(data_, name, id);
  for (Take& t : data_.takes)
    if (t.id == id) t.name = name;
}

void Document::set_current_take(TakeId id) {
  check_take_reference(id, data_, "current take");
  data_.current_take = id;
}

void Document::set_comparison_take(TakeId id) {
  check_take_reference(id, data_, "comparison take");
  data_.comparison_take = id;
}

std::string Document::unused_take_name(const std::string& base) const {
  for (size_t n = 1;; ++n) {
    const std::string name = base + " " + std::to_string(n);
    const bool used = std::any_of(data_.takes.begin(), data_.takes.end(),
                                  [&](const Take& take) { return take.name == name; });
    if (!used) return name;
  }
}

void Document::set_pin(int64_t frame, Pose pose) {
  check_pin(frame, pose, data_.take_shape);
  data_.pins[frame] = std::move(pose);
}

void Document::move_pin(int64_t from_frame, int64_t to_frame) {
  const auto found = data_.pins.find(from_frame);
  if (found == data_.pins.end()) fail("cannot move the pin at frame " + std::to_string(from_frame) + ": no pin there");
  check_pin_frame(to_frame, data_.take_shape);
  Pose pose = found->second;
  data_.pins.erase(found);
  data_.pins[to_frame] = std::move(pose);
}

void Document::remove_pin(int64_t frame) {
  if (data_.pins.erase(frame) == 0)
    fail("cannot remove the pin at frame " + std::to_string(frame) + ": no pin there");
}

void Document::clear_pins() { data_.pins.clear(); }

void Document::set_pin_radius(int64_t frames) {
  check_pin_radius(frames);
  data_.pin_radius = frames;
}

void Document::set_speaker(SpeakerChoice speaker) {
  check_speaker(speaker);
  data_.speaker = std::move(speaker);
}

}  // namespace c2g2::viewer
