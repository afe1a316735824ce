// engine_host.cpp: the take of engine_host.c through the C++ wrapper
// (c2g2/c2g2_plugin.hpp), linked against libc2g2.so: speech -> gestures with
// per-run options, an in-between, retargeting onto a character, the pose of
// every 60 Hz engine frame, and export. Failures arrive as c2g2::Error.
//
//   engine_host_cpp MODEL_PACK OUT_DIR [CHARACTER.glb]
//
// The speech is made by code, so no audio file is needed; without CHARACTER
// the built-in mannequin is used. Exit status 0 on success, 1 with the SDK's
// message otherwise.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "c2g2/c2g2_plugin.hpp"

namespace {

// Six seconds of a vowel-like buzz whose pitch drifts and whose loudness
// rises and falls like syllables: enough for the model to gesture to.
std::vector<float> synthetic_speech(int32_t sample_rate) {
  const double pi = std::acos(-1.0);
  std::vector<float> samples(size_t(6 * sample_rate));
  double phase = 0.0;
  for (size_t i = 0; i < samples.size(); ++i) {
    const double t = double(i) / sample_rate;
    phase += 2 * pi * (120.0 + 30.0 * std::sin(0.7 * t)) / sample_rate;
    const double syllables = std::pow(std::sin(pi * 3.5 * t), 2.0);
    samples[i] = float(0.25 * syllables * (std::sin(phase) + 0.4 * std::sin(2 * phase)));
  }
  return samples;
}

int run(const std::string& pack, const std::string& out_dir, const std::string& character_path) {
  c2g2::check_plugin_abi();
  std::printf("c2g2 %s\n", c2g2::version_string().c_str());

  const c2g2::Model model = c2g2::Model::load(pack);
  c2g2::Session session(model);
  session.set_speech_samples(synthetic_speech(16000), 1, 16000);
  int64_t reports = 0;
  session.set_progress([&reports](int64_t, int64_t) {
    ++reports;
    return false;  // keep going
  });

  // One RunOptions per run instead of sticky setters.
  c2g2::RunOptions options;
  options.sampler = C2G2_SAMPLER_DDIM;
  options.steps = 4;
  options.seed = 1;
  const c2g2::Take take = session.generate(options);
  const int64_t frames = take.unit.frame_count();
  std::printf("generated %lld frames (%lld progress reports)\n", (long long)frames, (long long)reports);
  options.seed = 2;
  const c2g2::Take edited = session.inbetween(options, take.unit, frames / 3, frames / 2);
  std::printf("in-betweened frames %lld..%lld\n", (long long)(frames / 3), (long long)(frames / 2 - 1));

  const c2g2::Character character =
      character_path.empty() ? c2g2::Character::mannequin() : c2g2::Character::load_file(character_path);
  c2g2::RetargetOptions upper;
  upper.mask = "upper";
  const c2g2::Clip clip = c2g2::retarget(character, edited.unit, upper);

  // The engine's loop: the buffers are reused, so no frame allocates.
  std::vector<float> rotations, translations;
  const double duration = clip.duration();
  int64_t engine_frames = 0;
  for (double t = 0.0; t <= duration; t = double(++engine_frames) / 60.0) {
    clip.sample_pose(t, C2G2_PLAYBACK_CLAMP, rotations, translations);
    for (size_t q = 0; q < rotations.size(); q += 4) {
      const float* r = &rotations[q];
      const double norm =
          std::sqrt(double(r[0]) * r[0] + double(r[1]) * r[1] + double(r[2]) * r[2] + double(r[3]) * r[3]);
      if (std::fabs(norm - 1.0) > 1e-4) {
        std::fprintf(stderr, "engine_host_cpp: joint %zu at t=%.4f has a quaternion of norm %f\n", q / 4, t, norm);
        return 1;
      }
    }
  }
  std::printf("sampled %lld engine frames at 60 Hz over %.3f s, %zu joints\n", (long long)engine_frames, duration,
              rotations.size() / 4);

  const std::string glb = out_dir + "/engine_host_cpp.glb";
  clip.export_file(glb);
  std::printf("wrote %s\n", glb.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: engine_host_cpp MODEL_PACK OUT_DIR [CHARACTER.glb]\n");
    return 2;
  }
  try {
    return run(argv[1], argv[2], argc > 3 ? argv[3] : "");
  } catch (const c2g2::Error& error) {
    std::fprintf(stderr, "engine_host_cpp: %s (%s)\n", error.what(), c2g2_status_string(error.status()));
    return 1;
  }
}
