// The SDK's C++ entry point, free of torch types: load a model pack, turn
// 16 kHz speech into a take, regenerate an interval of a take. Each run
// checks its options once into a GenerationPlan before sampling. The C ABI and
// the command line reach these through GestureSession (engine/gesture_session.h).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "audio/waveform.h"
#include "io/model_pack_manifest.h"
#include "motion/motion.h"
#include "motion/speaker_profile.h"
#include "sampler/generation_plan.h"

namespace c2g2 {

namespace model {
struct ModelPack;
}

// Immutable once loaded; share one instance between threads and sessions.
class GestureModel {
 public:
  static std::shared_ptr<const GestureModel> load(const std::string& pack_dir);
  static std::shared_ptr<const GestureModel> load_from_memory(const std::string& manifest_json, std::string weights,
                                                              const std::string& label);
  explicit GestureModel(std::shared_ptr<model::ModelPack> pack);

  const ModelPackManifest& manifest() const;
  SkeletonKind skeleton() const;
  bool has_speaker_decoder() const;
  int64_t parameter_count() const;
  const model::ModelPack& pack() const { return *pack_; }

 private:
  std::shared_ptr<model::ModelPack> pack_;
};

struct GenerationResult {
  Motion unit;                 // unit direction vectors, mean pose added back
  std::optional<Motion> real;  // real-length bone vectors (with a reference frame)
  std::vector<int64_t> sampled_windows;
  int threads = 0;  // the compute threads the run used
};

// Throws kInvalidArgument unless `speech` is 16 kHz mono, not empty, and
// every sample finite and within ±kMaxSpeechSample (audio/waveform.h).
void check_speech(const Waveform& speech);

// `options` checked against this model and the take of `speech`.
GenerationPlan plan_run(const GestureModel& model, const Waveform& speech, const GenerationOptions& options);

GenerationResult generate(const GestureModel& model, const Waveform& speech, const GenerationOptions& options);

// Regenerates frames [begin, end) of `keep` (a unit motion of this speech's
// take length) and keeps the rest; see sampler/take_generator.h.
GenerationResult inbetween(const GestureModel& model, const Waveform& speech, const Motion& keep, int64_t begin,
                           int64_t end, const GenerationOptions& options);

// `speaker`'s bone vectors as this model's reference frame for real-length
// output: a speaker of the model's skeleton, usable values (kInvalidArgument),
// and a model with a speaker decoder (kModelIncompatible).
std::vector<float> checked_reference(const GestureModel& model, const SpeakerProfile& speaker);

// The calling thread's compute threads (libtorch's intra-op count), which a
// run sets to its plan's for its duration and then restores.
int compute_threads();

}  // namespace c2g2
