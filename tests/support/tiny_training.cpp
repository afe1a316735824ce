#include "tiny_training.h"

#include <cmath>
#include <sstream>

#include "dataset/clip_dataset_writer.h"
#include "dataset/mean_dir_vec.h"
#include "io/atomic_file.h"
#include "io/safetensors.h"

namespace c2g2::test {

// A small TED Gesture dataset: smooth swinging bones over a gated tone (the
// motion does not depend on the sound), two speakers with different bone
// lengths.
std::string make_tiny_dataset(const std::string& dir, int train_clips, int val_clips, int test_clips) {
  const SkeletonSpec& spec = skeleton_spec(SkeletonKind::kTedGesture);
  const int bones = spec.bone_count();
  auto clip_for = [&](int i) {
    SampledClip c;
    const double phase = 0.37 * i, length = i % 2 ? 1.0 : 1.3;
    for (int f = 0; f < 34; ++f)
      for (int b = 0; b < bones; ++b) {
        // Neighbouring bones swing against each other at a varying speed, so
        // the ground truth has motion beats (BC is defined on it).
        const double a = phase + 0.2 * f + 0.5 * b + 0.3 * std::sin(0.9 * f + b);
        const double v[3] = {std::cos(a) * 0.6, std::sin(a) * 0.6 - 0.5, 0.4 + 0.1 * b};
        const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        for (int k = 0; k < 3; ++k) c.real.push_back(static_cast<float>(v[k] / n * length * (1 + 0.1 * b)));
      }
    for (int64_t s = 0; s < 36267; ++s)
      c.audio.push_back(static_cast<float>(0.3 * std::sin(0.05 * s + phase) * (std::sin(s * 1e-3 + phase) > 0)));
    return c;
  };
  MeanDirVecAccumulator mean(spec);
  for (int i = 0; i < train_clips + val_clips + test_clips; ++i) mean.add_real(clip_for(i).real.data(), 34);
  ClipDatasetWriter writer(dir, SkeletonKind::kTedGesture, MeanDirVecSource::kComputed, mean.mean());
  const int64_t speakers[2] = {writer.speaker_id("tall"), writer.speaker_id("short")};
  const int64_t source = writer.source_id("generated");
  for (int i = 0; i < train_clips + val_clips + test_clips; ++i)
    writer.add(i < train_clips ? "train" : i < train_clips + val_clips ? "val" : "test", clip_for(i),
               speakers[i % 2], source);
  writer.finish(nlohmann::ordered_json{{"made_by", "test_training"}});
  return dir;
}

std::string write_tiny_recipe(const std::string& path, const std::string& stage, int steps, const std::string& extra,
                              double lr) {
  std::ostringstream r;
  r << R"({"format": "c2g2-training-recipe", "format_version": 1, "name": "tiny-)" << stage << R"(", "stage": ")"
    << stage << R"(", "model": {"vq_hidden": 16, "latent_dim": 16, "codebook_size": 64, "diff_hidden": 32,
    "diff_depth": 1, "diff_decoder_depth": 1, "diff_heads": 2, "fgd_latent_dim": 8},
    "optimizer": {"lr": )" << lr << R"(, "betas": [0.5, 0.9], "grad_clip_norm": 10}, "batch_size": 8, "steps": )"
    << steps << R"(, "seed": 7, "checkpoint_every_steps": 2, "log_every_steps": 2, "diffusion_steps": 50)" << extra
    << "}";
  write_file_atomic(path, r.str());
  return path;
}

TrainOutcome train_tiny(TrainingStage stage, const std::string& data, const std::string& recipe, const std::string& out,
                   const std::string& from, int64_t stop_after) {
  TrainRequest r;
  r.stage = stage;
  r.data_dir = data;
  r.recipe_path = recipe;
  r.out_dir = out;
  r.from_pack = from;
  r.threads = 1;
  r.run.stop_after_steps = stop_after;
  return train_stage(r);
}

std::map<std::string, std::vector<float>> weights_under(const std::string& pack, const std::string& prefix) {
  const SafetensorsFile file = SafetensorsFile::open(pack + "/weights.safetensors");
  std::map<std::string, std::vector<float>> out;
  for (const TensorView& t : file.tensors())
    if (t.name.rfind(prefix, 0) == 0 && t.dtype == DType::kF32) out[t.name] = file.floats(t.name);
  return out;
}

}  // namespace c2g2::test
