// c2g2_soak: one model shared by many sessions, each on its own thread,
// generating takes for a fixed time while another thread cancels runs at
// random points. Uses the C ABI only, as a game linking libc2g2.so does.
//
//   c2g2_soak [--model DIR] [--sessions N] [--seconds S] [--warmup S] [--steps K] [--seeds K] [--wav FILE]...
//
// Checks: every completed take equals its serial run bit for bit (same
// speech, options and seed); a cancelled run returns C2G2_CANCELLED with no
// take and its session generates again afterwards; resident memory does not
// grow by more than 1% after warm-up (default: the first fifth). Prints a summary; exit status 1 when a
// check fails, 2 when the arguments or the setup are wrong.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <malloc.h>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "c2g2/c2g2.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Settings {
  std::string model_dir = C2G2_DEFAULT_MODEL_DIR;
  int sessions = 8;
  double seconds = 600;
  double warmup = -1;  // negative: a fifth of `seconds`
  int64_t steps = 4;
  int seeds = 3;
  std::vector<std::string> wavs;
};

// One speech input: generated samples (16 kHz mono) or a file.
struct Speech {
  std::string name;
  std::vector<float> samples;
  std::string path;
};

// A take the soak asks for, and the motion its serial run made.
struct Case {
  const Speech* speech;
  uint64_t seed;
  std::vector<float> reference;
};

// Voiced syllables at about four per second with short pauses: a pulse-like
// harmonic tone whose pitch glides, under a syllable envelope. Enough for
// the audio features to vary like speech; `f0` and `seconds` tell inputs apart.
std::vector<float> speech_like(double seconds, double f0) {
  const int rate = 16000;
  std::vector<float> out(size_t(seconds * rate));
  double phase = 0;
  for (size_t i = 0; i < out.size(); ++i) {
    const double t = double(i) / rate;
    const double pitch = f0 * (1.0 + 0.15 * std::sin(2 * M_PI * 0.7 * t));
    phase += 2 * M_PI * pitch / rate;
    const double syllable = std::fmod(t * 4.2, 1.0);
    const double envelope = syllable < 0.75 ? std::pow(std::sin(M_PI * syllable / 0.75), 2) : 0.0;
    double voice = 0;
    for (int h = 1; h <= 6; ++h) voice += std::sin(h * phase) / h;
    out[i] = float(0.25 * envelope * voice);
  }
  return out;
}

[[noreturn]] void usage_error(const std::string& message) {
  std::fprintf(stderr, "c2g2_soak: %s\n", message.c_str());
  std::exit(2);
}

Settings parse(int argc, char** argv) {
  Settings s;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) usage_error(arg + " needs a value");
    const char* value = argv[++i];
    if (arg == "--model") s.model_dir = value;
    else if (arg == "--sessions") s.sessions = std::atoi(value);
    else if (arg == "--seconds") s.seconds = std::atof(value);
    else if (arg == "--warmup") s.warmup = std::atof(value);
    else if (arg == "--steps") s.steps = std::atoll(value);
    else if (arg == "--seeds") s.seeds = std::atoi(value);
    else if (arg == "--wav") s.wavs.push_back(value);
    else usage_error("unknown option " + arg);
  }
  if (s.sessions < 1 || s.seconds <= 0 || s.steps < 1 || s.seeds < 1) usage_error("counts and times must be positive");
  if (s.warmup < 0) s.warmup = s.seconds / 5;
  if (s.warmup >= s.seconds) usage_error("--warmup must be shorter than --seconds");
  return s;
}

// Resident memory of this process in kB (VmRSS of /proc/self/status).
long resident_kb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

// Heap bytes the program holds (glibc's count over all arenas), in kB: tells
// a leak (this grows) from the allocator touching more of its arenas (RSS
// grows, this does not).
long heap_in_use_kb() {
  const struct mallinfo2 m = mallinfo2();
  return long((m.uordblks + m.hblkhd) / 1024);
}

c2g2_run_options run_options(const Settings& s, uint64_t seed) {
  c2g2_run_options o;
  c2g2_run_options_init(&o);
  o.sampler = C2G2_SAMPLER_DDIM;
  o.steps = s.steps;
  o.threads = 1;  // eight sessions on two cores: one compute thread each
  o.seed = seed;
  return o;
}

c2g2_status set_speech(c2g2_session* session, const Speech& speech) {
  if (!speech.path.empty()) return c2g2_session_set_speech_file(session, speech.path.c_str());
  return c2g2_session_set_speech_samples(session, speech.samples.data(), int64_t(speech.samples.size()), 1, 16000);
}

std::vector<float> copy_dirs(const c2g2_motion* take) {
  size_t count = 0;
  c2g2_motion_copy_dirs(take, nullptr, 0, &count);
  std::vector<float> dirs(count);
  if (c2g2_motion_copy_dirs(take, dirs.data(), dirs.size(), &count) != C2G2_OK) dirs.clear();
  return dirs;
}

// What the session threads and the canceller count together.
struct Tally {
  std::atomic<long> completed{0};
  std::atomic<long> cancelled{0};
  std::atomic<long> completed_after_cancel{0};  // a session's next take after a cancelled run
  std::atomic<long> mismatches{0};
  std::atomic<long> failures{0};  // any other status, or a cancelled run that returned a take
  std::atomic<long> cancels_issued{0};
  std::mutex first_problem_mutex;
  std::string first_problem;

  void problem(const std::string& what) {
    std::lock_guard<std::mutex> lock(first_problem_mutex);
    if (first_problem.empty()) first_problem = what;
  }
};

std::string describe(const Case& c) { return c.speech->name + " seed " + std::to_string(c.seed); }

// One session's loop: random cases until `stop`, each checked against its reference.
void session_loop(c2g2_session* session, const Settings& s, const std::vector<Case>& cases, unsigned rng_seed,
                  const std::atomic<bool>& stop, Tally& tally) {
  std::mt19937 rng(rng_seed);
  const Speech* current = nullptr;
  bool after_cancel = false;
  while (!stop.load()) {
    const Case& c = cases[rng() % cases.size()];
    if (c.speech != current) {
      if (set_speech(session, *c.speech) != C2G2_OK) {
        tally.failures++;
        tally.problem("set speech " + c.speech->name + ": " + c2g2_last_error_message());
        return;
      }
      current = c.speech;
    }
    const c2g2_run_options o = run_options(s, c.seed);
    c2g2_motion* take = nullptr;
    const c2g2_status status = c2g2_session_generate_with_options(session, &o, &take, nullptr);
    if (status == C2G2_CANCELLED) {
      tally.cancelled++;
      if (take) {
        tally.failures++;
        tally.problem("a cancelled run of " + describe(c) + " returned a take");
      }
      after_cancel = true;
    } else if (status != C2G2_OK) {
      tally.failures++;
      tally.problem(describe(c) + ": " + c2g2_status_string(status) + ": " + c2g2_last_error_message());
    } else {
      tally.completed++;
      if (after_cancel) tally.completed_after_cancel++;
      after_cancel = false;
      const std::vector<float> dirs = copy_dirs(take);
      if (dirs.size() != c.reference.size() ||
          std::memcmp(dirs.data(), c.reference.data(), dirs.size() * sizeof(float)) != 0) {
        tally.mismatches++;
        tally.problem(describe(c) + ": the take differs from its serial run");
      }
    }
    c2g2_motion_destroy(take);
  }
}

// Cancels a random session after a random pause of up to `max_pause`.
void cancel_loop(const std::vector<c2g2_session*>& sessions, Clock::duration max_pause, const std::atomic<bool>& stop,
                 Tally& tally) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<long> pause_us(0, std::chrono::duration_cast<std::chrono::microseconds>(max_pause).count());
  while (!stop.load()) {
    std::this_thread::sleep_for(std::chrono::microseconds(pause_us(rng)));
    if (c2g2_session_cancel(sessions[rng() % sessions.size()]) == C2G2_OK) tally.cancels_issued++;
  }
}

[[noreturn]] void setup_error(const std::string& what) {
  std::fprintf(stderr, "c2g2_soak: %s: %s\n", what.c_str(), c2g2_last_error_message());
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  const Settings s = parse(argc, argv);
  if (C2G2_CHECK_ABI() != C2G2_OK) setup_error("ABI check");
  c2g2_model* model = nullptr;
  if (c2g2_model_load_from_file(s.model_dir.c_str(), &model) != C2G2_OK) setup_error("loading " + s.model_dir);

  std::vector<Speech> speeches;
  for (const std::string& wav : s.wavs) speeches.push_back({wav, {}, wav});
  if (speeches.empty()) {
    speeches.push_back({"speech 1.2 s", speech_like(1.2, 120), ""});
    speeches.push_back({"speech 2.0 s", speech_like(2.0, 180), ""});
    speeches.push_back({"speech 2.8 s", speech_like(2.8, 150), ""});
  }

  // Serial references first: one session, one run per case.
  std::vector<Case> cases;
  c2g2_session* serial = nullptr;
  if (c2g2_session_create(model, &serial) != C2G2_OK) setup_error("session");
  const Clock::time_point serial_start = Clock::now();
  for (const Speech& speech : speeches) {
    if (set_speech(serial, speech) != C2G2_OK) setup_error("speech " + speech.name);
    for (int k = 0; k < s.seeds; ++k) {
      Case c{&speech, uint64_t(1000 + k), {}};
      const c2g2_run_options o = run_options(s, c.seed);
      c2g2_motion* take = nullptr;
      if (c2g2_session_generate_with_options(serial, &o, &take, nullptr) != C2G2_OK) setup_error(describe(c));
      c.reference = copy_dirs(take);
      c2g2_motion_destroy(take);
      cases.push_back(std::move(c));
    }
  }
  const Clock::duration serial_run = (Clock::now() - serial_start) / cases.size();
  c2g2_session_destroy(serial);

  std::vector<c2g2_session*> sessions(size_t(s.sessions), nullptr);
  for (c2g2_session*& session : sessions)
    if (c2g2_session_create(model, &session) != C2G2_OK) setup_error("session");

  Tally tally;
  std::atomic<bool> stop{false};
  std::vector<std::thread> threads;
  for (size_t i = 0; i < sessions.size(); ++i)
    threads.emplace_back(session_loop, sessions[i], std::cref(s), std::cref(cases), unsigned(i + 1), std::cref(stop),
                         std::ref(tally));
  // A cancel about every one and a half serial runs: with two cores running
  // two runs at a time, roughly one run in three is cancelled.
  std::thread canceller(cancel_loop, std::cref(sessions), 3 * serial_run, std::cref(stop), std::ref(tally));

  // Resident memory, sampled while the sessions run. A sample's value depends
  // on the runs in flight, so the highest sample of the warm-up is compared
  // with the highest after it.
  const auto duration = std::chrono::duration<double>(s.seconds);
  const auto warmup = std::chrono::duration<double>(s.warmup);
  const auto sample_every = std::clamp(duration / 100, std::chrono::duration<double>(0.25),
                                       std::chrono::duration<double>(5.0));
  long rss_warmup = 0, rss_max = 0, rss_end = 0, heap_warmup = 0, heap_end = 0;
  const Clock::time_point start = Clock::now();
  while (Clock::now() - start < duration) {
    std::this_thread::sleep_for(sample_every);
    rss_end = resident_kb();
    heap_end = heap_in_use_kb();
    if (Clock::now() - start <= warmup) {
      rss_warmup = std::max(rss_warmup, rss_end);
      heap_warmup = heap_end;
    } else {
      rss_max = std::max(rss_max, rss_end);
    }
  }
  stop = true;
  canceller.join();
  for (std::thread& t : threads) t.join();
  for (c2g2_session* session : sessions) c2g2_session_destroy(session);
  c2g2_model_destroy(model);

  const double growth = rss_warmup > 0 ? 100.0 * double(rss_max - rss_warmup) / double(rss_warmup) : 0.0;
  std::printf("c2g2_soak: %d sessions (1 compute thread each), %u hardware threads, %.0f s (%.0f s warm-up), "
              "DDIM %lld steps, %zu cases\n",
              s.sessions, std::thread::hardware_concurrency(), s.seconds, s.warmup, static_cast<long long>(s.steps),
              cases.size());
  std::printf("runs: %ld completed, %ld cancelled (%ld cancels issued), %ld completed after a cancel\n",
              tally.completed.load(), tally.cancelled.load(), tally.cancels_issued.load(),
              tally.completed_after_cancel.load());
  std::printf("mismatches: %ld, other failures: %ld\n", tally.mismatches.load(), tally.failures.load());
  std::printf("rss_kb: warm-up %ld, max after warm-up %ld, end %ld, growth %.2f%%\n", rss_warmup, rss_max, rss_end,
              growth);
  std::printf("heap_in_use_kb: warm-up end %ld, end %ld\n", heap_warmup, heap_end);

  bool ok = true;
  auto check = [&](bool passed, const char* what) {
    if (!passed) std::printf("FAILED: %s\n", what);
    ok = ok && passed;
  };
  check(tally.mismatches == 0, "every completed take equals its serial run");
  check(tally.failures == 0, "no run fails other than by a cancel");
  check(tally.completed > 0 && tally.cancelled > 0, "runs both completed and were cancelled");
  check(tally.completed_after_cancel > 0, "a session generates again after a cancelled run");
  check(growth <= 1.0, "resident memory grows by at most 1% after warm-up");
  if (!tally.first_problem.empty()) std::printf("first problem: %s\n", tally.first_problem.c_str());
  return ok ? 0 : 1;
}
