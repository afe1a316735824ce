// End-to-end generation speed: one 34-frame window with guided DDPM-500 (the
// official settings) and with DDIM-50, 60 s of speech end to end, model-pack
// load time and peak memory. Weights are random (speed does not depend on
// them); widths are the official TED Expressive ones.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>

#include <cmath>
#include <filesystem>
#include <string>
#include <thread>

#include "engine/gesture_engine.h"
#include "model/model_pack.h"
#include "sampler/isa_setting.h"
#include "sampler/precision_setting.h"

namespace {

using namespace c2g2;

ModelPackManifest expressive_manifest() {
  ModelPackManifest m;
  m.name = "benchmark-random";
  m.skeleton = "ted_expressive";
  m.has_srd = true;
  m.mean_dir_vec.assign(126, 0.f);
  m.licence = "benchmark";
  return m;
}

const GestureModel& model() {
  static const std::shared_ptr<GestureModel> m = [] {
    auto pack = model::ModelPack::create(expressive_manifest());
    pack->vqvae->eval();
    pack->ldm->eval();
    pack->srd->eval();
    return std::make_shared<GestureModel>(pack);
  }();
  return *m;
}

Waveform speech(double seconds) {
  Waveform w;
  w.samples.resize(static_cast<size_t>(seconds * 16000));
  for (size_t i = 0; i < w.samples.size(); ++i) w.samples[i] = 0.3f * std::sin(0.02f * static_cast<float>(i));
  return w;
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

// args: threads, fast kernels (1) or plain libtorch modules (0), the fused
// kernels' ISA cap (2 AVX-512, 1 AVX2: sampler/kernels/kernel_set.h Isa;
// -1 none; $C2G2_ISA caps every row as well), precision (1 fp32, 2 bf16; 0
// $C2G2_PRECISION's). The label says what ran, e.g. "avx512 bf16".
void run_take(benchmark::State& state, SamplerKind sampler, int64_t steps, double seconds) {
  const Waveform w = speech(seconds);
  GenerationOptions o;
  o.sampler = sampler;
  o.steps = steps;
  o.threads = static_cast<int>(state.range(0));
  o.fast_kernels = state.range(1) != 0;
  if (state.range(1) != 0 && state.range(2) >= 0) o.isa = static_cast<Isa>(state.range(2));
  if (state.range(3) != 0) o.precision = state.range(3) == 2 ? Precision::kBf16 : Precision::kFp32;
  for (auto _ : state) benchmark::DoNotOptimize(generate(model(), w, o));
  state.counters["threads"] = o.threads;
  state.counters["fast_kernels"] = static_cast<double>(o.fast_kernels);
  const Isa isa = effective_isa(o.isa);
  state.SetLabel(std::string(planned_kernels(o.device, o.fast_kernels, isa)) + " " +
                 precision_name(effective_precision(o.precision, o.fast_kernels, isa)));
  state.counters["audio_s"] = seconds;
  state.counters["realtime_x"] =
      benchmark::Counter(seconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["peak_rss_MB"] = peak_rss_mb();
}

void BM_Window_DDPM500_Guided(benchmark::State& state) { run_take(state, SamplerKind::kDdpm, 500, 2.0); }
void BM_Window_DDIM50_Guided(benchmark::State& state) { run_take(state, SamplerKind::kDdim, 50, 2.0); }
void BM_Speech60s_DDIM50(benchmark::State& state) { run_take(state, SamplerKind::kDdim, 50, 60.0); }

double current_rss_mb() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// A warm load (the file in the page cache, as on every load but a machine's
// first); weights_MB and the resident memory the loaded model adds.
void BM_ModelPackLoad(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "c2g2_bench_pack";
  model::save_model_pack(model().pack(), dir.string());
  const double weights_mb = double(std::filesystem::file_size(dir / "weights.safetensors")) / (1024.0 * 1024.0);
  // The first load, kept: what a model holds once loaded.
  const double before = current_rss_mb();
  std::shared_ptr<const GestureModel> kept = GestureModel::load(dir.string());
  state.counters["rss_added_MB"] = current_rss_mb() - before;
  for (auto _ : state) benchmark::DoNotOptimize(GestureModel::load(dir.string()));
  state.counters["weights_MB"] = weights_mb;
  state.counters["peak_rss_MB"] = peak_rss_mb();
  std::filesystem::remove_all(dir);
}

// A cold load: the weights dropped from the page cache before each one
// (posix_fadvise, which needs no privileges), so they come from the disk.
void BM_ModelPackLoadCold(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "c2g2_bench_pack_cold";
  model::save_model_pack(model().pack(), dir.string());
  const std::string weights = (dir / "weights.safetensors").string();
  for (auto _ : state) {
    state.PauseTiming();
    const int fd = ::open(weights.c_str(), O_RDONLY);
    if (fd >= 0) {
      ::fdatasync(fd);
      ::posix_fadvise(fd, 0, 0, POSIX_FADV_DONTNEED);
      ::close(fd);
    }
    state.ResumeTiming();
    benchmark::DoNotOptimize(GestureModel::load(dir.string()));
  }
  std::filesystem::remove_all(dir);
}

const int kCores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

constexpr int64_t kAvx2 = static_cast<int64_t>(Isa::kAvx2), kAvx512 = static_cast<int64_t>(Isa::kAvx512);

// The precision argument 0 leaves the rows to $C2G2_PRECISION; the AVX-512
// rows also run in bf16 (float32 where the CPU has no bf16: see the label).
BENCHMARK(BM_Window_DDPM500_Guided)
    ->ArgNames({"threads", "fast", "isa", "precision"})
    ->Args({1, 0, -1, 0})->Args({kCores, 0, -1, 0})
    ->Args({1, 1, kAvx512, 0})->Args({kCores, 1, kAvx512, 0})->Args({1, 1, kAvx512, 2})->Args({kCores, 1, kAvx512, 2})
    ->Args({1, 1, kAvx2, 0})->Args({kCores, 1, kAvx2, 0})
    ->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_Window_DDIM50_Guided)
    ->ArgNames({"threads", "fast", "isa", "precision"})
    ->Args({kCores, 0, -1, 0})->Args({kCores, 1, kAvx512, 0})->Args({kCores, 1, kAvx512, 2})->Args({kCores, 1, kAvx2, 0})
    ->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();
BENCHMARK(BM_Speech60s_DDIM50)
    ->ArgNames({"threads", "fast", "isa", "precision"})
    ->Args({kCores, 1, kAvx512, 0})->Args({kCores, 1, kAvx512, 2})->Args({kCores, 1, kAvx2, 0})
    ->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_ModelPackLoad)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();
BENCHMARK(BM_ModelPackLoadCold)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
