// What a game needs from a library inside its process, checked on
// libc2g2.so: a whole load -> generate -> retarget -> export cycle and its
// error paths write nothing to stdout, and allocation failure comes back as
// C2G2_OUT_OF_MEMORY with a message instead of a crash. (That it imports
// nothing that ends the process or prints to stdout: test_capi.cpp.)
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "c2g2/c2g2.h"
#include "c2g2/c2g2_plugin.h"
#include "test_paths.h"

namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// Sanitizer runtimes reserve terabytes of address space, preloaded or built in.
bool sanitizer_runtime_present() {
  const char* preload = std::getenv("LD_PRELOAD");
  return kSanitized || (preload && std::strstr(preload, "san"));
}

std::vector<float> speech(double seconds) {
  std::vector<float> s(size_t(seconds * 16000));
  for (size_t i = 0; i < s.size(); ++i) {
    const double t = double(i) / 16000;
    s[i] = float(0.3 * (0.5 + 0.5 * std::sin(2 * M_PI * 4 * t)) * std::sin(2 * M_PI * (140 + 40 * std::sin(t)) * t));
  }
  return s;
}

c2g2_run_options fast_options() {
  c2g2_run_options o;
  c2g2_run_options_init(&o);
  o.sampler = C2G2_SAMPLER_DDIM;
  o.steps = 2;
  o.threads = 1;
  return o;
}

// Runs `body` with file descriptor 1 sent to a file, and returns what was written there.
template <class Body>
std::string stdout_of(Body&& body) {
  std::fflush(stdout);
  std::cout.flush();
  const std::string path = c2g2::test::temp_dir("host_safety_stdout") + "/stdout.txt";
  FILE* capture = std::fopen(path.c_str(), "w");
  const int saved = dup(1);
  dup2(fileno(capture), 1);
  body();
  std::fflush(stdout);
  std::cout.flush();
  dup2(saved, 1);
  close(saved);
  std::fclose(capture);
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(HostSafety, AWholeCycleAndItsErrorsWriteNothingToStdout) {
  const std::string out_dir = c2g2::test::temp_dir("host_safety_cycle");
  std::vector<std::string> failed;  // reported after stdout is back
  auto expect = [&](bool ok, const char* what) {
    if (!ok) failed.push_back(std::string(what) + ": " + c2g2_last_error_message());
  };
  const std::string printed = stdout_of([&] {
    c2g2_model* model = nullptr;
    c2g2_session* session = nullptr;
    c2g2_motion *take = nullptr, *edited = nullptr, *decoded = nullptr;
    c2g2_character* character = nullptr;
    c2g2_clip* clip = nullptr;
    c2g2_retarget_map* map = nullptr;
    const std::vector<float> voice = speech(2.0), silence(16000, 0.0f);
    const c2g2_run_options o = fast_options();

    expect(c2g2_model_load_from_file(C2G2_DEFAULT_MODEL_DIR, &model) == C2G2_OK, "load");
    expect(c2g2_session_create(model, &session) == C2G2_OK, "session");
    expect(c2g2_session_set_speech_samples(session, silence.data(), int64_t(silence.size()), 1, 16000) == C2G2_OK,
           "silent speech (a warning, on stderr)");
    expect(c2g2_session_set_speech_samples(session, voice.data(), int64_t(voice.size()), 1, 16000) == C2G2_OK,
           "speech");
    expect(c2g2_session_generate_with_options(session, &o, &take, nullptr) == C2G2_OK, "generate");
    int64_t frames = 0;
    c2g2_motion_frame_count(take, &frames);
    expect(c2g2_session_inbetween_with_options(session, &o, take, frames / 3, frames / 2, &edited, nullptr) ==
               C2G2_OK,
           "inbetween");
    expect(c2g2_motion_write_file(edited, (out_dir + "/take.json").c_str(), 1) == C2G2_OK, "write json");
    expect(c2g2_character_create_mannequin(1, &character) == C2G2_OK, "mannequin");
    expect(c2g2_retarget(character, nullptr, edited, nullptr, &clip) == C2G2_OK, "retarget");
    expect(c2g2_clip_export_file(clip, (out_dir + "/take.glb").c_str(), nullptr) == C2G2_OK, "export glb");
    expect(c2g2_clip_export_file(clip, (out_dir + "/take.bvh").c_str(), nullptr) == C2G2_OK, "export bvh");
    expect(c2g2_clip_export_preview_png(clip, (out_dir + "/take.png").c_str(), nullptr, 0) == C2G2_OK, "preview");

    // Error paths: each must fail, and say nothing on stdout.
    const char garbage[] = "\x01\x02not a file at all{[\"";
    c2g2_model* no_model = nullptr;
    c2g2_session* no_session = nullptr;
    c2g2_character* no_character = nullptr;
    expect(c2g2_model_load_from_file((out_dir + "/missing").c_str(), &no_model) != C2G2_OK, "missing pack");
    expect(c2g2_model_load_from_memory(garbage, sizeof garbage, garbage, sizeof garbage, "garbage", &no_model) !=
               C2G2_OK,
           "garbage pack");
    expect(c2g2_session_create(nullptr, &no_session) != C2G2_OK, "NULL model");
    expect(c2g2_session_set_speech_encoded(session, garbage, sizeof garbage) != C2G2_OK, "garbage audio");
    expect(c2g2_session_set_speech_file(session, (out_dir + "/missing.wav").c_str()) != C2G2_OK, "missing audio");
    c2g2_run_options too_many = o;
    too_many.steps = 1000000000;
    expect(c2g2_session_generate_with_options(session, &too_many, &decoded, nullptr) != C2G2_OK, "too many steps");
    expect(c2g2_session_inbetween_with_options(session, &o, take, frames / 2, frames / 3, &decoded, nullptr) !=
               C2G2_OK,
           "empty interval");
    expect(c2g2_motion_decode(garbage, sizeof garbage, C2G2_MOTION_FORMAT_JSON, &decoded) != C2G2_OK,
           "garbage json motion");
    expect(c2g2_motion_decode(garbage, sizeof garbage, C2G2_MOTION_FORMAT_C2M, &decoded) != C2G2_OK,
           "garbage c2m motion");
    expect(c2g2_motion_read_file((out_dir + "/missing.c2m").c_str(), &decoded) != C2G2_OK, "missing motion");
    expect(c2g2_character_load_glb(garbage, sizeof garbage, "garbage", &no_character) != C2G2_OK, "garbage glb");
    expect(c2g2_character_load_file((out_dir + "/missing.gltf").c_str(), &no_character) != C2G2_OK, "missing gltf");
    expect(c2g2_retarget_map_decode(garbage, sizeof garbage, "garbage", &map) != C2G2_OK, "garbage map");
    expect(c2g2_retarget(character, nullptr, nullptr, nullptr, &clip) != C2G2_OK, "NULL motion");
    expect(c2g2_clip_export_file(clip, (out_dir + "/missing/take.glb").c_str(), nullptr) != C2G2_OK,
           "export into a missing folder");
    expect(c2g2_session_set_progress_callback(
               session, [](int64_t, int64_t, void*) -> int32_t { return 1; }, nullptr) == C2G2_OK,
           "progress callback");
    expect(c2g2_session_generate_with_options(session, &o, &decoded, nullptr) == C2G2_CANCELLED, "cancelled run");

    c2g2_clip_destroy(clip);
    c2g2_character_destroy(character);
    c2g2_motion_destroy(edited);
    c2g2_motion_destroy(take);
    c2g2_session_destroy(session);
    c2g2_model_destroy(model);
  });
  EXPECT_EQ(printed, "") << "libc2g2.so wrote to stdout";
  for (const std::string& f : failed) ADD_FAILURE() << f;
}

// Caps this process's address space at what it maps now plus `headroom` bytes.
void limit_address_space(size_t headroom) {
  std::ifstream status("/proc/self/status");
  std::string line;
  size_t mapped_kb = 0;
  while (std::getline(status, line))
    if (line.rfind("VmSize:", 0) == 0) mapped_kb = std::strtoull(line.c_str() + 7, nullptr, 10);
  const rlimit limit{mapped_kb * 1024 + headroom, RLIM_INFINITY};
  setrlimit(RLIMIT_AS, &limit);
}

// Ends the process with "<status>: <message>" of a C2G2 call on stderr, for EXPECT_EXIT.
[[noreturn]] void exit_reporting(c2g2_status status) {
  std::fprintf(stderr, "%s: %s\n", c2g2_status_string(status), c2g2_last_error_message());
  _exit(0);
}

// The address-space tests run in a fresh process: the threadsafe death-test
// style re-executes this test alone, so no memory freed by earlier tests is
// there to satisfy the capped allocations.
class HostSafetyOutOfMemory : public ::testing::Test {
 protected:
  void SetUp() override {
    if (sanitizer_runtime_present()) GTEST_SKIP() << "an address-space limit cannot hold under a sanitizer";
    GTEST_FLAG_SET(death_test_style, "threadsafe");
  }
};

[[noreturn]] void load_capped() {
  limit_address_space(4 << 20);  // less than the 16 MB of weights
  c2g2_model* model = nullptr;
  exit_reporting(c2g2_model_load_from_file(C2G2_DEFAULT_MODEL_DIR, &model));
}

[[noreturn]] void generate_capped() {
  const c2g2_run_options o = fast_options();
  const std::vector<float> short_voice = speech(1.0), long_voice = speech(120.0);
  c2g2_model* model = nullptr;
  c2g2_session* session = nullptr;
  c2g2_motion* take = nullptr;
  if (c2g2_model_load_from_file(C2G2_DEFAULT_MODEL_DIR, &model) != C2G2_OK ||
      c2g2_session_create(model, &session) != C2G2_OK ||
      c2g2_session_set_speech_samples(session, short_voice.data(), int64_t(short_voice.size()), 1, 16000) !=
          C2G2_OK ||
      c2g2_session_generate_with_options(session, &o, &take, nullptr) != C2G2_OK ||
      c2g2_session_set_speech_samples(session, long_voice.data(), int64_t(long_voice.size()), 1, 16000) != C2G2_OK)
    exit_reporting(C2G2_INTERNAL);
  // The short run has made the compute thread pools (their stacks stay
  // cached), so the cap meets the long take's own buffers.
  limit_address_space(1 << 20);
  exit_reporting(c2g2_session_generate_with_options(session, &o, &take, nullptr));
}

TEST_F(HostSafetyOutOfMemory, LoadingAModelWithoutTheMemoryForItIsOutOfMemory) {
  EXPECT_EXIT(load_capped(), ::testing::ExitedWithCode(0), "^out of memory: c2g2_model_load_from_file: ");
}

TEST_F(HostSafetyOutOfMemory, GeneratingWithoutTheMemoryForItIsOutOfMemory) {
  EXPECT_EXIT(generate_capped(), ::testing::ExitedWithCode(0),
              "^out of memory: c2g2_session_generate_with_options: ");
}

}  // namespace
