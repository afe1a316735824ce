// What a viewer session edits: the sources (speech, character, model), the
// takes generated from them, the keyframe pins and the speaker conditioning.
// A value type without GL: copying one is cheap because motions are immutable
// shared handles, which is what lets the undo history keep whole snapshots.
// View state (playhead, timeline selection, zoom, camera) is not part of it.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "document/sdk_handles.h"

namespace c2g2::viewer {

// Takes are numbered 1, 2, ... in the order they are added; a number is never
// reused within a document, so an in-between's origin keeps naming its source.
using TakeId = int64_t;
constexpr TakeId kNoTake = 0;

enum class Sampler { kDdpm, kDdim };

// What the noise predictor's matrix products compute in (C2G2_PRECISION_*).
// kDefault follows $C2G2_PRECISION, else fp32; bf16 runs only where the CPU
// has AVX-512 bf16 or AMX, and elsewhere the run computes in fp32 (its
// motion's provenance says which ran).
enum class Precision { kDefault, kFp32, kBf16 };

// The sampler options a take was made with.
struct SamplerSettings {
  Sampler sampler = Sampler::kDdim;
  // The upper bounds of steps and guidance are the model's (c2g2_option_limits):
  // the UI keeps to them and a run refuses what exceeds them.
  int64_t steps = 50;     // 0: the sampler's default
  double ddim_eta = 0.0;  // [0, 1]; used by DDIM only
  uint64_t seed = 10;  // at most kMaxSeed
  std::optional<double> guidance_scale;  // at least 0; empty: the model's own
  Precision precision = Precision::kDefault;  // asked for; the take's provenance says what ran
};
bool operator==(const SamplerSettings& a, const SamplerSettings& b);
inline bool operator!=(const SamplerSettings& a, const SamplerSettings& b) { return !(a == b); }

struct TakeOrigin {
  enum class Kind { kGenerated, kInbetween };
  Kind kind = Kind::kGenerated;
  // kInbetween only (zero otherwise): the take it was made from (which may
  // since have been removed) and the regenerated frames [begin, end).
  TakeId source = kNoTake;
  int64_t begin = 0;
  int64_t end = 0;
};
bool operator==(const TakeOrigin& a, const TakeOrigin& b);
inline bool operator!=(const TakeOrigin& a, const TakeOrigin& b) { return !(a == b); }

struct Take {
  TakeId id = kNoTake;
  std::string name;
  MotionHandle unit;  // unit direction vectors, take_shape() frames
  MotionHandle real;  // real-length output made alongside; empty without a speaker reference
  SamplerSettings settings;
  TakeOrigin origin;
};
// Motions compare by content (bit for bit), not by handle.
bool operator==(const Take& a, const Take& b);
inline bool operator!=(const Take& a, const Take& b) { return !(a == b); }

// pose_dim floats: one unit direction vector per bone.
using Pose = std::vector<float>;

// The reference that conditions real-length output.
struct SpeakerChoice {
  enum class Kind {
    kNone,            // no real-length output
    kCharacterBones,  // the character's own bone lengths
    kMotionFrame,     // frame `frame` of the real-length motion file `path`
    kProfile,         // the speaker profile file `path` (format "c2g2-speaker")
  };
  Kind kind = Kind::kNone;
  std::string path;
  int64_t frame = 0;
};
bool operator==(const SpeakerChoice& a, const SpeakerChoice& b);
inline bool operator!=(const SpeakerChoice& a, const SpeakerChoice& b) { return !(a == b); }

// The size every take and pin of the document has: the frames a take of the
// speech has (c2g2_session_take_frame_count) and the model's pose_dim. Zero
// while there is no speech or no model.
struct TakeShape {
  int64_t frames = 0;
  int32_t pose_dim = 0;
};
inline bool operator==(const TakeShape& a, const TakeShape& b) {
  return a.frames == b.frames && a.pose_dim == b.pose_dim;
}
inline bool operator!=(const TakeShape& a, const TakeShape& b) { return !(a == b); }

// Limits that keep a document (and a session file) a sane size. The ranges
// of the generation options are not among them: they are the model's.
constexpr size_t kMaxTakes = 1000;
constexpr int64_t kMaxTakeFrames = 540000;  // ten hours at 15 fps, the motion format's limit
constexpr int32_t kMaxPoseDim = 3000;
constexpr size_t kMaxTakeNameBytes = 128;
// Seeds stay within int64 so every JSON tool reads them back exactly.
constexpr int64_t kMaxSeed = std::numeric_limits<int64_t>::max();

// Everything a document holds, as plain data. Document guards its invariants.
struct DocumentData {
  std::string audio_path;
  std::string character_path;  // empty: the built-in mannequin
  std::string model_path;
  TakeShape take_shape;
  std::vector<Take> takes;  // ascending ids
  TakeId next_take_id = 1;  // larger than every id ever given
  TakeId current_take = kNoTake;
  TakeId comparison_take = kNoTake;  // shown beside the current take; kNoTake: none
  std::map<int64_t, Pose> pins;      // frame → pose, as given (the SDK hits it exactly)
  int64_t pin_radius = 0;  // 0: the model's default; else its range (c2g2_option_limits)
  SpeakerChoice speaker;
};

class Document {
 public:
  Document() = default;
  // Throws std::runtime_error naming the first invariant `data` breaks.
  explicit Document(DocumentData data);

  const DocumentData& data() const { return data_; }

  // Sources. New speech makes every take and pin obsolete, so they are
  // removed; a model with another take shape removes them too.
  void set_audio(const std::string& path, TakeShape shape);
  void set_model(const std::string& path, TakeShape shape);
  void set_character(const std::string& path);

  // Takes. Every edit throws std::runtime_error, and changes nothing, when
  // its arguments would break an invariant (unknown id, duplicate name, a
  // motion of the wrong shape, ...).
  const Take* find_take(TakeId id) const;
  const Take& take(TakeId id) const;
  // Numbers the take with the next id (any id it carries, e.g. as a copy of
  // another take, is replaced) and appends it; returns the id.
  TakeId add_take(Take take);
  // The current take moves to the next one (or the previous, at the end).
  void remove_take(TakeId id);
  void rename_take(TakeId id, const std::string& name);
  void set_current_take(TakeId id);     // kNoTake allowed
  void set_comparison_take(TakeId id);  // kNoTake: no comparison
  // `base` followed by the first number that gives an unused name ("Take 3").
  std::string unused_take_name(const std::string& base) const;

  // Keyframe pins. A pin on a frame that has one replaces it; poses are kept
  // as given (every bone finite and not zero).
  void set_pin(int64_t frame, Pose pose);
  void move_pin(int64_t from_frame, int64_t to_frame);
  void remove_pin(int64_t frame);
  void clear_pins();
  void set_pin_radius(int64_t frames);  // 0: the model's default

  void set_speaker(SpeakerChoice speaker);

 private:
  DocumentData data_;
};

bool operator==(const Document& a, const Document& b);
inline bool operator!=(const Document& a, const Document& b) { return !(a == b); }

}  // namespace c2g2::viewer
