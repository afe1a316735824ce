// c2g2-fuzz-seeds ROOT CORPUS: writes each harness's seed corpus,
// CORPUS/<harness>/, with small valid files made by the project's own writers
// (a tiny generated motion, the mannequin, encoded safetensors, libsndfile and
// libzip output) and copies of the project's own presets, recipes and pack
// manifest from the source tree ROOT. Every seed is read back by the reader
// its harness drives, so a seed that stops being valid is reported.
#include <sndfile.h>
#include <zip.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "audio/audio_windows.h"
#include "audio/speech_audio.h"
#include "core/error.h"
#include "dataset/clip_dataset.h"
#include "gltf/gltf_character.h"
#include "io/atomic_file.h"
#include "io/json_document.h"
#include "io/model_pack_manifest.h"
#include "io/safetensors.h"
#include "mannequin/mannequin.h"
#include "mocap/bvh_reader.h"
#include "mocap/joint_map.h"
#include "mocap/npy_array.h"
#include "mocap/smplx_npz.h"
#include "motion/motion_io.h"
#include "motion/speaker_profile.h"
#include "retarget/retarget_map.h"
#include "training/training_recipe.h"
#include "app/viewer_script_reader.h"
#include "document/session_file_reader.h"

namespace fs = std::filesystem;
using namespace c2g2;

namespace {

fs::path corpus;
int refused = 0;

// Writes CORPUS/<harness>/<name> and reads it back with `check`.
void seed(const std::string& harness, const std::string& name, const std::string& bytes,
          const std::function<void(const std::string&)>& check) {
  const fs::path dir = corpus / harness;
  fs::create_directories(dir);
  write_file_atomic((dir / name).string(), bytes);
  try {
    check(bytes);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seed %s/%s is refused by its reader: %s\n", harness.c_str(), name.c_str(), e.what());
    ++refused;
  }
}

// Every file of `from` (a folder of the source tree) as seeds.
void seed_files(const std::string& harness, const fs::path& from, const std::function<void(const std::string&)>& check) {
  for (const auto& entry : fs::directory_iterator(from))
    if (entry.is_regular_file() && entry.path().extension() == ".json")
      seed(harness, entry.path().filename().string(), read_file(entry.path().string(), 1 << 20), check);
}

// A few frames of TED Expressive unit motion: every bone a unit vector that
// turns a little from frame to frame.
Motion tiny_motion(int64_t frames) {
  Motion m;
  m.frames = frames;
  m.provenance = {{"generator", "c2g2-fuzz-seeds"}};
  const int64_t bones = m.spec().dir_vec_width() / 3;
  for (int64_t f = 0; f < frames; ++f)
    for (int64_t b = 0; b < bones; ++b) {
      const double a = 0.1 * double(f) + 0.3 * double(b);
      m.dirs.insert(m.dirs.end(), {float(std::sin(a)), float(std::cos(a)), 0.0f});
    }
  return m;
}

ClipDatasetIndex one_shard_index() {
  ClipDatasetIndex index;
  index.mean_source = MeanDirVecSource::kComputed;
  index.mean_dir_vec.assign(size_t(index.spec().dir_vec_width()), 0.0f);
  for (size_t i = 1; i < index.mean_dir_vec.size(); i += 3) index.mean_dir_vec[i] = 1.0f;
  index.speakers = {"a", "b"};
  index.sources = {"take_a", "take_b"};
  index.shards = {{"clips-00000.safetensors", "train", 1}};
  return index;
}

std::string clip_shard_bytes() {
  const int64_t width = skeleton_spec(SkeletonKind::kTedExpressive).dir_vec_width();
  const std::vector<float> dirs(size_t(kWindowFrames * width), 0.5f), audio(size_t(kTrainingClipSamples), 0.0f);
  const int64_t speaker = 1, source = 0, start = 30;
  return encode_safetensors({{"dir_vec", DType::kF32, {1, kWindowFrames, width}, dirs.data()},
                         {"real", DType::kF32, {1, kWindowFrames, width}, dirs.data()},
                         {"audio", DType::kF32, {1, kTrainingClipSamples}, audio.data()},
                         {"speaker", DType::kI64, {1}, &speaker},
                         {"source", DType::kI64, {1}, &source},
                         {"start_frame", DType::kI64, {1}, &start}},
                        {{"format", kClipShardFormat}, {"split", "train"}});
}

// A version-1 .npy of little-endian doubles.
std::string npy(const std::string& shape, const std::vector<double>& values) {
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': " + shape + ", }";
  while ((10 + header.size() + 1) % 64) header += ' ';
  header += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  out += char(header.size() & 0xff);
  out += char(header.size() >> 8);
  return out + header + std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
}

// An SMPL-X take of `frames` frames as an .npz (members stored or deflated).
std::string smplx_npz(int64_t frames, bool deflate) {
  std::vector<double> poses(size_t(frames * 3 * kSmplxJoints));
  for (size_t i = 0; i < poses.size(); ++i) poses[i] = 0.01 * double(i % 17);
  const std::vector<std::pair<std::string, std::string>> members = {
      {"poses.npy", npy("(" + std::to_string(frames) + ", 165)", poses)},
      {"trans.npy", npy("(" + std::to_string(frames) + ", 3)", std::vector<double>(size_t(frames * 3), 0.1))},
      {"mocap_frame_rate.npy", npy("()", {30.0})}};
  const std::string path = (corpus / "npz.tmp").string();
  int error = 0;
  zip_t* zip = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  if (!zip) fail(ErrorCode::kIo, path + ": libzip cannot create it");
  for (const auto& [name, bytes] : members) {
    zip_source_t* source = zip_source_buffer(zip, bytes.data(), bytes.size(), 0);
    const zip_int64_t at = zip_file_add(zip, name.c_str(), source, ZIP_FL_OVERWRITE);
    zip_set_file_compression(zip, zip_uint64_t(at), deflate ? ZIP_CM_DEFLATE : ZIP_CM_STORE, 0);
  }
  if (zip_close(zip) != 0) fail(ErrorCode::kIo, path + ": libzip cannot write it");
  std::string out = read_file(path, 1 << 20);
  fs::remove(path);
  return out;
}

// A short 440 Hz tone through libsndfile in `format`.
std::string tone(int format, int rate, int channels) {
  const std::string path = (corpus / "tone.tmp").string();
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = channels;
  info.format = format;
  SNDFILE* file = sf_open(path.c_str(), SFM_WRITE, &info);
  if (!file) fail(ErrorCode::kIo, path + ": libsndfile cannot write this format: " + sf_strerror(nullptr));
  std::vector<float> samples(size_t(rate / 20 * channels));
  for (size_t i = 0; i < samples.size(); ++i) samples[i] = 0.5f * float(std::sin(double(i / channels) * 2 * M_PI * 440 / rate));
  sf_writef_float(file, samples.data(), sf_count_t(samples.size() / size_t(channels)));
  sf_close(file);
  std::string out = read_file(path, 1 << 20);
  fs::remove(path);
  return out;
}

// Two joints and an end site, three frames.
const char* kTinyBvh = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0.0 0.0 0.0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Spine
  {
    OFFSET 0.0 10.0 0.0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0.0 5.0 0.0
    }
  }
}
MOTION
Frames: 3
Frame Time: 0.0333333
0 90 0 0 0 0 0 0 0
0 90 0 10 5 0 20 0 0
0 91 1 20 10 5 40 0 10
)";

// A session of two takes (the second an in-between of the first), a pin and a
// speaker profile, as the viewer saves one (take_shape: 4 frames, 2 bones).
const char* kViewerSession = R"({
 "format": "c2g2-viewer-session", "format_version": 1,
 "audio": "speech.wav", "character": "", "model": "../models/default",
 "take_shape": {"frames": 4, "pose_dim": 6},
 "takes": [
  {"id": 1, "name": "Take 1", "unit_motion": "session.takes/take-1-unit-00ff.c2m", "real_motion": null,
   "settings": {"sampler": "ddim", "steps": 50, "ddim_eta": 0.0, "guidance_scale": null, "seed": 10},
   "origin": {"kind": "generated"}},
  {"id": 2, "name": "Take 2", "unit_motion": "session.takes/take-2-unit-01ff.c2m",
   "real_motion": "session.takes/take-2-real-02ff.c2m",
   "settings": {"sampler": "ddpm", "steps": 0, "ddim_eta": 0.5, "guidance_scale": 1.5, "seed": 3,
                "precision": "bf16"},
   "origin": {"kind": "inbetween", "source_take": 1, "begin": 1, "end": 3}}],
 "next_take_id": 3, "current_take": 2, "comparison_take": 1,
 "pins": [{"frame": 2, "pose": [[0, 1, 0], [0.6, 0.8, 0]]}],
 "pin_radius": 0,
 "speaker": {"kind": "profile", "path": "speaker.json"}
})";

// Every kind of action a script may hold.
const char* kViewerScript = R"({
 "format": "c2g2-viewer-script", "format_version": 1, "description": "seed",
 "actions": [
  {"action": "open_model", "path": "model"}, {"action": "open_audio", "path": "speech.wav"},
  {"action": "open_character", "path": "character.glb"},
  {"action": "settings", "sampler": "ddim", "steps": 4, "seed": 1, "eta": 0.5, "guidance": null,
   "precision": "fp32"},
  {"action": "generate"}, {"action": "select", "begin": 2, "end": 9}, {"action": "inbetween"},
  {"action": "pin", "frame": 3, "take": "Take 1", "source_frame": 4}, {"action": "remove_pin", "frame": 3},
  {"action": "pin_radius", "frames": 5}, {"action": "speaker", "kind": "motion_frame", "path": "m.c2m", "frame": 0},
  {"action": "current_take", "take": "Take 2"}, {"action": "compare", "take": "Take 1"}, {"action": "undo"},
  {"action": "redo"}, {"action": "playhead", "frame": 7}, {"action": "layout", "layout": "overlaid", "real_length": true},
  {"action": "save_session", "path": "s.json"}, {"action": "load_session", "path": "s.json"},
  {"action": "export", "path": "take.glb", "take": "Take 2"},
  {"action": "screenshot", "path": "ui.png", "width": 640, "height": 400},
  {"action": "live", "path": "speech.wav", "lookahead": 0.5, "hop": 2, "steps": 4, "speed": 4, "screenshot": "l.png",
   "screenshot_at": 1, "width": 640, "height": 400, "report": "live.json"}]
})";

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: c2g2-fuzz-seeds SOURCE_ROOT CORPUS_DIR\n");
    return 2;
  }
  const fs::path root = argv[1];
  corpus = argv[2];
  fs::create_directories(corpus);
  try {
    const Motion motion = tiny_motion(6);
    const auto motion_json = [](const std::string& b) { decode_motion_json(b, "seed"); };
    const auto motion_c2m = [](const std::string& b) { decode_motion_c2m(b, "seed"); };
    seed("motion_json", "tiny.json", encode_motion_json(motion), motion_json);
    seed("motion_json", "tiny_joints.json", encode_motion_json(motion, {true, 1.0}), motion_json);
    seed("motion_c2m", "tiny.c2m", encode_motion_c2m(motion), motion_c2m);
    seed("seed_pose_pin", "seed.json", encode_motion_json(motion), motion_json);
    seed("seed_pose_pin", "seed.c2m", encode_motion_c2m(motion), motion_c2m);

    SpeakerProfile speaker;
    speaker.name = "seed";
    speaker.bone_vectors.assign(motion.dirs.begin(), motion.dirs.begin() + motion.spec().dir_vec_width());
    for (float& v : speaker.bone_vectors) v *= 0.1f;
    seed("speaker_profile", "speaker.json", encode_speaker_profile(speaker),
         [](const std::string& b) { decode_speaker_profile(b, "seed"); });

    const std::vector<float> floats = {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f};
    const std::vector<int64_t> ints = {7, 8};
    const uint16_t halves[2] = {0x3c00, 0x4000};
    seed("safetensors", "tensors.safetensors",
         encode_safetensors({{"weight", DType::kF32, {2, 3}, floats.data()},
                         {"index", DType::kI64, {2}, ints.data()},
                         {"half", DType::kF16, {2}, halves}},
                        {{"format", "pt"}}),
         [](const std::string& b) { SafetensorsFile::from_bytes(b, "seed"); });
    seed("safetensors", "clips.safetensors", clip_shard_bytes(),
         [](const std::string& b) { SafetensorsFile::from_bytes(b, "seed"); });

    const ClipDatasetIndex index = one_shard_index();
    seed("clip_dataset_index", "dataset.json", encode_clip_dataset_index(index).dump(2),
         [](const std::string& b) { parse_clip_dataset_index(parse_json_document(b, "seed"), "seed"); });
    seed("clip_shard", "clips-00000.safetensors", clip_shard_bytes(), [&](const std::string& b) {
      decode_clip_shard(SafetensorsFile::from_bytes(b, "seed"), index, 0);
    });

    seed("model_pack_manifest", "manifest.json", read_file((root / "models/default/manifest.json").string(), 1 << 20),
         [](const std::string& b) { parse_model_pack_manifest(b, "seed"); });
    seed_files("retarget_map", root / "assets_schema/retarget_maps", [](const std::string& b) { parse_retarget_map(parse_json_document(b, "seed"), "seed"); });
    seed_files("joint_map", root / "assets_schema/joint_maps", [](const std::string& b) { parse_joint_map(parse_json_document(b, "seed"), "seed"); });
    for (const char* recipes : {"recipes/default", "recipes/official"})
      seed_files("training_recipe", root / recipes, [](const std::string& b) { parse_training_recipe(b, "seed"); });

    seed("bvh", "tiny.bvh", kTinyBvh, [](const std::string& b) { parse_bvh(b, "seed"); });
    seed("npy", "poses.npy", npy("(2, 3)", {1, 2, 3, 4, 5, 6}), [](const std::string& b) { parse_npy(b, "seed"); });
    const auto smplx = [](const std::string& b) {
      smplx_motion_from_npz(parse_npz(b, "seed", {"poses", "trans", "mocap_frame_rate"}), "seed");
    };
    seed("npz_smplx", "stored.npz", smplx_npz(1, false), smplx);
    seed("npz_smplx", "deflated.npz", smplx_npz(2, true), smplx);

    const auto character = [](const std::string& b) {
      load_gltf_character(b.rfind("glTF", 0) == 0 ? decode_glb(b, "/nonexistent/seed.glb") : decode_gltf_text(b, "/nonexistent/seed.gltf"),
                          "seed");
    };
    seed("gltf_character", "mannequin.glb", encode_glb(mannequin_document(false), corpus.string()), character);
    seed("gltf_character", "mannequin_mesh.glb", encode_glb(mannequin_document(true), corpus.string()), character);
    seed("gltf_character", "mannequin.gltf", encode_gltf_text(mannequin_document(false), corpus.string()), character);

    const auto speech = [](const std::string& b) { load_speech_from_memory(b.data(), b.size(), "seed"); };
    seed("speech_audio", "tone.wav", tone(SF_FORMAT_WAV | SF_FORMAT_PCM_16, 8000, 1), speech);
    seed("speech_audio", "tone_stereo.wav", tone(SF_FORMAT_WAV | SF_FORMAT_FLOAT, 22050, 2), speech);
    seed("speech_audio", "tone.flac", tone(SF_FORMAT_FLAC | SF_FORMAT_PCM_16, 16000, 1), speech);
    seed("speech_audio", "tone.ogg", tone(SF_FORMAT_OGG | SF_FORMAT_VORBIS, 16000, 1), speech);
    seed("speech_audio", "tone.aiff", tone(SF_FORMAT_AIFF | SF_FORMAT_ULAW, 11025, 1), speech);

    seed("viewer_session", "session.json", kViewerSession, [](const std::string& b) {
      viewer::read_session_data(b, "/seed/session.json", [](const std::string&) { return viewer::MotionHandle(); });
    });
    seed("viewer_script", "script.json", kViewerScript,
         [](const std::string& b) { viewer::read_viewer_script(b, "/seed/script.json"); });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "c2g2-fuzz-seeds: %s\n", e.what());
    return 1;
  }
  return refused ? 1 : 0;
}
