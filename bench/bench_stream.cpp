// Live streams on the shipped model (models/default): 10 s of speech pushed in
// 20 ms chunks, every hop computed by process(); per look-ahead and hop, the
// speech seconds per compute second (realtime_x) and the compute per hop.
// args: look-ahead in ms, hop frames, fast kernels (1) or libtorch (0),
// threads, real-length output through the speaker decoder (1) or not (0).
#include <benchmark/benchmark.h>

#include <chrono>

#include <cmath>
#include <memory>
#include <vector>

#include "engine/gesture_engine.h"
#include "motion/skeleton.h"
#include "stream/gesture_stream.h"

namespace {

using namespace c2g2;

std::shared_ptr<const GestureModel> model() {
  static const std::shared_ptr<const GestureModel> m = GestureModel::load(C2G2_DEFAULT_MODEL_DIR);
  return m;
}

// A voiced, syllable-like signal.
std::vector<float> speech(double seconds) {
  std::vector<float> s(size_t(seconds * kSpeechSampleRate));
  for (size_t i = 0; i < s.size(); ++i) {
    const double t = double(i) / kSpeechSampleRate;
    s[i] = float(0.3 * (0.5 - 0.5 * std::cos(2 * M_PI * 4.0 * t)) * std::sin(2 * M_PI * (150 + 30 * std::sin(t)) * t));
  }
  return s;
}

// A speaker of the skeleton's table lengths, standing in the mean pose.
SpeakerProfile table_speaker() {
  SpeakerProfile speaker;
  speaker.name = "table lengths";
  speaker.skeleton = model()->skeleton();
  const SkeletonSpec& spec = skeleton_spec(speaker.skeleton);
  for (size_t b = 0; b < spec.bones.size(); ++b) {
    const float* m = spec.mean_dir_vec.data() + 3 * b;
    const double norm = std::sqrt(double(m[0]) * m[0] + double(m[1]) * m[1] + double(m[2]) * m[2]);
    for (int k = 0; k < 3; ++k) speaker.bone_vectors.push_back(float(m[k] / norm * spec.bones[b].length));
  }
  return speaker;
}

void BM_Stream(benchmark::State& state) {
  const double seconds = 10;
  const std::vector<float> audio = speech(seconds);
  StreamOptions o;
  o.lookahead_seconds = double(state.range(0)) / 1000;
  o.hop_frames = state.range(1);
  o.fast_kernels = state.range(2) != 0;
  o.threads = int(state.range(3));
  double compute = 0, latency_setting = 0;
  int64_t hops = 0;
  for (auto _ : state) {
    GestureStream stream(model(), o);
    if (state.range(4)) stream.set_reference(table_speaker());
    latency_setting = stream.plan().latency_seconds();
    for (size_t at = 0; at < audio.size(); at += 320) {
      stream.push(audio.data() + at, int64_t(std::min<size_t>(320, audio.size() - at)), kSpeechSampleRate, 1);
      stream.process();
    }
    stream.end_speech();
    stream.process();
    compute += stream.stats().compute_seconds;
    hops += stream.stats().hops;
  }
  state.counters["realtime_x"] = seconds * double(state.iterations()) / compute;
  state.counters["ms_per_hop"] = compute * 1000 / double(hops);
  state.counters["latency_setting_ms"] = latency_setting * 1000;
}

// Several characters at the defaults: `streams` streams of the same speech
// (each its own seed) pushed in 20 ms chunks, their hops computed together
// (GestureStream::process_together, one batch) or each stream's by its own
// process(). Args: streams, together (1) or one by one (0), precision (1
// fp32, 2 bf16). realtime_x: speech seconds of all streams per wall second.
void BM_Streams(benchmark::State& state) {
  const double seconds = 10;
  const std::vector<float> audio = speech(seconds);
  const int64_t count = state.range(0);
  const bool together = state.range(1) != 0;
  StreamOptions o;
  o.precision = state.range(2) == 2 ? sampler::kernels::Precision::kBf16 : sampler::kernels::Precision::kFp32;
  double wall = 0;
  for (auto _ : state) {
    std::vector<std::unique_ptr<GestureStream>> streams;
    std::vector<GestureStream*> all;
    for (int64_t i = 0; i < count; ++i) {
      o.seed = uint64_t(i + 1);
      streams.push_back(std::make_unique<GestureStream>(model(), o));
      all.push_back(streams.back().get());
    }
    const auto started = std::chrono::steady_clock::now();
    for (size_t at = 0; at <= audio.size(); at += 320) {
      for (GestureStream* s : all) {
        if (at < audio.size()) s->push(audio.data() + at, int64_t(std::min<size_t>(320, audio.size() - at)), kSpeechSampleRate, 1);
        else s->end_speech();
      }
      if (together) GestureStream::process_together(all);
      else
        for (GestureStream* s : all) s->process();
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }
  state.counters["realtime_x"] = seconds * double(count) * double(state.iterations()) / wall;
}

BENCHMARK(BM_Streams)
    ->ArgNames({"streams", "together", "precision"})
    ->ArgsProduct({{2, 4}, {0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->UseRealTime();

BENCHMARK(BM_Stream)
    ->ArgNames({"lookahead_ms", "hop", "fast", "threads", "real"})
    ->Args({0, 1, 1, 1, 0})->Args({0, 2, 1, 1, 0})->Args({500, 1, 1, 1, 0})->Args({500, 2, 1, 1, 0})
    ->Args({500, 2, 1, 2, 0})    ->Args({0, 1, 0, 1, 0})->Args({500, 2, 0, 1, 0})->Args({500, 2, 0, 2, 0})
    ->Args({500, 2, 1, 1, 1})->Args({500, 4, 1, 1, 0})->Args({500, 4, 1, 1, 1})
    ->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
