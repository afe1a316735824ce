// c2g2 stream: a speech file fed to a live stream in chunks, as a live
// source would deliver it (with --realtime at the clock's pace, a game
// thread reading poses at 60 Hz meanwhile), then the motion written (with
// --real-length its real-length frames, as c2g2 generate writes them) and a
// report of what the stream did: latency, speed, joins, underruns.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "audio/audio_windows.h"
#include "commands.h"
#include "core/error.h"
#include "core/percentile.h"
#include "engine/gesture_engine.h"
#include "sampler/isa_setting.h"
#include "sampler/precision_setting.h"
#include "io/atomic_file.h"
#include "io/output_location.h"
#include "motion/frame_steps.h"
#include "motion/motion_io.h"
#include "pipeline/retarget_job.h"
#include "shared_options.h"
#include "stream/gesture_stream.h"

namespace c2g2::cli {
namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kReportFormat = "c2g2-stream-report";
constexpr double kGameFrameSeconds = 1.0 / 60;

struct StreamArgs {
  std::string model, audio, text, out, report, character, reference;
  double lookahead = kDefaultStreamLookaheadSeconds;
  int64_t hop = 0, steps = 0, reference_frame = 0;
  int chunk_ms = 20, threads = 1;
  std::string isa;
  std::string precision;
  std::string device;
  std::optional<uint64_t> seed;
  bool realtime = false, quiet = false, allow_outside_uris = false, real_length = false;
};

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// When each chunk arrived and when each count of frames became readable,
// in seconds from the start of the feed.
struct Timeline {
  std::vector<int64_t> chunk_end;  // 16 kHz samples pushed after each chunk
  std::vector<double> chunk_arrival;
  std::mutex ready_mutex;
  std::vector<std::pair<int64_t, double>> ready;  // (frames ready, when)

  // Per frame: from the arrival of its first sample to its pose being readable.
  std::vector<double> latencies(int64_t frames) {
    std::vector<double> out;
    size_t chunk = 0, hop = 0;
    for (int64_t f = 0; f < frames; ++f) {
      const int64_t sample = (f * kSpeechSampleRate + kMotionFps - 1) / kMotionFps;
      while (chunk + 1 < chunk_end.size() && chunk_end[chunk] <= sample) ++chunk;
      while (hop + 1 < ready.size() && ready[hop].first <= f) ++hop;
      out.push_back(std::max(0.0, ready[hop].second - chunk_arrival[chunk]));
    }
    return out;
  }
};

// The game thread of a --realtime run: reads the pose of the playback time
// (the clock less the stream's playback delay) at 60 Hz;
// returns the reads that found no pose ready.
int64_t play(const GestureStream& stream, Clock::time_point start, double delay, double duration) {
  std::vector<float> pose(size_t(stream.pose_dim()));
  int64_t underruns = 0;
  for (int64_t tick = 0;; ++tick) {
    std::this_thread::sleep_until(start + std::chrono::duration<double>(double(tick) * kGameFrameSeconds));
    const double t = double(tick) * kGameFrameSeconds - delay;
    if (t > duration) break;
    if (t < 0) continue;
    try {
      stream.read_time(t, pose.data());
    } catch (const Error& e) {
      if (e.code() != ErrorCode::kNotReady) throw;
      ++underruns;
    }
  }
  return underruns;
}

nlohmann::json milliseconds(const std::vector<double>& seconds) {
  return {{"p50", percentile(seconds, 50) * 1000}, {"p95", percentile(seconds, 95) * 1000},
          {"max", percentile(seconds, 100) * 1000}};
}

void run_stream(const StreamArgs& a) {
  const bool animate = is_retarget_output(a.out);
  if (!animate && !a.character.empty()) fail(ErrorCode::kInvalidArgument, "--character needs a .glb, .gltf or .bvh --out");
  if (a.chunk_ms < 1 || a.chunk_ms > 10000)
    fail(ErrorCode::kInvalidArgument, "--chunk-ms " + std::to_string(a.chunk_ms) + " is outside 1 .. 10000");
  RetargetJob job;
  job.character = a.character;
  job.character_files.allow_outside_folder = a.allow_outside_uris;
  job.out = a.out;
  // Every output location is checked before the stream runs.
  if (animate) check_retarget_job(job);
  else check_output_location(a.out);
  check_output_location(a.report);
  check_distinct_outputs({a.out, a.report});

  auto model = GestureModel::load(a.model.empty() ? default_model_dir() : a.model);
  const std::optional<SpeakerProfile> speaker = real_length_speaker(a.real_length, a.reference, a.reference_frame);
  const Waveform speech = input_speech(a.audio, a.text, a.quiet).waveform;
  StreamOptions options;
  options.lookahead_seconds = a.lookahead;
  options.hop_frames = a.hop;
  options.steps = a.steps;
  options.seed = a.seed;
  options.threads = a.threads;
  options.isa = parse_isa(a.isa, "--isa");
  options.precision = parse_precision(a.precision, "--precision");
  options.device = device_option(a.device);
  options.history_seconds = std::min(kMaxStreamHistorySeconds, std::max(kDefaultStreamHistorySeconds, speech.duration_seconds() + 10));
  GestureStream stream(model, options);
  if (speaker) stream.set_reference(*speaker);

  Timeline timeline;
  const Clock::time_point start = Clock::now();
  stream.set_ready_callback([&](int64_t frames) {
    std::lock_guard<std::mutex> lock(timeline.ready_mutex);
    timeline.ready.emplace_back(frames, since(start));
  });
  stream.start_worker();
  const double duration = speech.duration_seconds();
  const double latency_setting = stream.plan().latency_seconds();
  double playback_delay = 0;
  int64_t underruns = 0;
  std::thread game;

  const int64_t chunk = std::max<int64_t>(1, int64_t(a.chunk_ms) * kSpeechSampleRate / 1000);
  for (int64_t at = 0, i = 0; at < speech.size(); at += chunk, ++i) {
    if (a.realtime) std::this_thread::sleep_until(start + std::chrono::milliseconds(int64_t(a.chunk_ms) * i));
    const int64_t n = std::min(chunk, speech.size() - at);
    stream.push(speech.samples.data() + at, n, kSpeechSampleRate, 1);
    timeline.chunk_end.push_back(at + n);
    timeline.chunk_arrival.push_back(since(start));
    if (a.realtime && i == 0) {  // the delay counts the chunks' length
      playback_delay = stream.playback_delay_seconds();
      game = std::thread([&] { underruns = play(stream, start, playback_delay, duration); });
    }
  }
  stream.end_speech();
  while (!stream.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (game.joinable()) game.join();
  stream.stop_worker();

  const int64_t frames = stream.frames_ready(), pose_dim = stream.pose_dim();
  Motion motion;
  motion.skeleton = model->skeleton();
  motion.representation = DirRepresentation::kUnit;
  motion.fps = model->manifest().fps;
  motion.frames = frames;
  motion.dirs.resize(size_t(frames * pose_dim));
  for (int64_t f = 0; f < frames; ++f) stream.read_frame(f, motion.dirs.data() + f * pose_dim);
  const StreamPlan& plan = stream.plan();
  motion.provenance = {{"generator", "c2g2 stream"},
                       {"model", model->manifest().name},
                       {"sampler", "ddim"},
                       {"steps", std::to_string(plan.generation.steps)},
                       {"seed", std::to_string(plan.generation.seed)},
                       {"lookahead_samples", std::to_string(plan.lookahead_samples)},
                       {"hop_frames", std::to_string(plan.hop_frames)},
                       {"kernels", planned_kernels(plan.generation.device, plan.generation.fast_kernels, plan.generation.kernel_isa)},
                       {"precision", precision_name(plan.generation.precision)},
                       {a.text.empty() ? "audio" : "text", a.text.empty() ? a.audio : a.text}};
  Motion real;
  if (speaker) {
    real = motion;
    real.representation = DirRepresentation::kRealLength;
    for (int64_t f = 0; f < frames; ++f) stream.read_frame_real(f, real.dirs.data() + f * pose_dim);
  }
  const Motion& written_motion = speaker ? real : motion;

  // The same speech offline, with the same steps and seed, for the join comparison.
  GenerationOptions offline;
  offline.sampler = SamplerKind::kDdim;
  offline.steps = plan.generation.steps;
  offline.seed = plan.generation.seed;
  offline.threads = a.threads;
  offline.isa = options.isa;
  offline.precision = options.precision;
  offline.device = options.device;
  const Motion offline_motion = generate(*model, speech, offline).unit;
  const double offline_p99 =
      percentile(frame_step_degrees(offline_motion.dirs.data(), offline_motion.frames, pose_dim), 99);
  const std::vector<double> steps = frame_step_degrees(motion.dirs.data(), frames, pose_dim);
  double join_max = 0;
  for (int64_t f = plan.hop_frames; f < frames; f += plan.hop_frames) join_max = std::max(join_max, steps[size_t(f - 1)]);

  nlohmann::json events = nlohmann::json::array();
  while (const std::optional<StreamEvent> event = stream.poll_event())
    events.push_back({{"kind", event_kind_name(event->kind)}, {"seconds", event->seconds}, {"frame", event->frame}});
  const StreamStats stats = stream.stats();
  nlohmann::json report = {
      {"format", kReportFormat},
      {"format_version", 1},
      {"speech", a.text.empty() ? a.audio : a.text},
      {"speech_seconds", duration},
      {"model", model->manifest().name},
      {"settings",
       {{"lookahead_s", double(plan.lookahead_samples) / kSpeechSampleRate},
        {"hop_frames", plan.hop_frames},
        {"steps", plan.generation.steps},
        {"threads", plan.generation.threads},
        {"kernels", planned_kernels(plan.generation.device, plan.generation.fast_kernels, plan.generation.kernel_isa)},
        {"precision", precision_name(plan.generation.precision)},
        {"chunk_ms", a.chunk_ms},
        {"realtime", a.realtime},
        {"real_length", speaker.has_value()}}},
      {"latency_setting_ms", latency_setting * 1000},
      {"latency_ms", milliseconds(timeline.latencies(frames))},
      {"realtime_factor", stats.compute_seconds > 0 ? duration / stats.compute_seconds : 0.0},
      {"compute_ms_per_hop", stats.hops ? stats.compute_seconds * 1000 / double(stats.hops) : 0.0},
      {"join_max_step_deg", join_max},
      {"offline_p99_step_deg", offline_p99},
      {"chunks", timeline.chunk_end.size()},
      {"hops", stats.hops},
      {"frames", frames},
      {"underruns", underruns},
      {"events", events},
      {"playback_delay_ms", a.realtime ? nlohmann::json(playback_delay * 1000) : nlohmann::json(nullptr)},
  };
  if (animate) {
    for (const nlohmann::json& event : events)
      job.animation.markers.push_back({event["seconds"].get<double>(), event["kind"].get<std::string>(), ""});
    sort_markers_by_time(job.animation.markers);
    const RetargetJobReport written = run_retarget_job(job, written_motion);
    if (!a.quiet) std::fputs(written.text().c_str(), stderr);
  } else {
    write_motion(a.out, written_motion, {});
  }
  write_file_atomic(a.report, report.dump(2) + "\n");
  if (!a.quiet)
    std::fprintf(stderr,
                 "c2g2: streamed %.2f s in %lld chunks: latency p95 %.0f ms (setting %.0f ms), %.1fx real time, "
                 "joins %.1f deg (offline p99 %.1f), %lld underruns\n",
                 duration, static_cast<long long>(timeline.chunk_end.size()),
                 report["latency_ms"]["p95"].get<double>(), latency_setting * 1000,
                 report["realtime_factor"].get<double>(), join_max, offline_p99, static_cast<long long>(underruns));
}

}  // namespace

void add_stream_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("stream", "Feed speech to a live stream in chunks and report its latency and joins");
  auto a = std::make_shared<StreamArgs>();
  add_speech_options(*cmd, a->model, a->audio, a->text);
  add_output_options(*cmd, a->out, a->character, a->allow_outside_uris);
  cmd->add_option("--report", a->report, "The stream's report (JSON: latency, speed, joins, underruns)")->required();
  cmd->add_option("--lookahead", a->lookahead, "Seconds of speech a hop hears past its first frame, 0 .. 2 (default 0.5)");
  cmd->add_option("--hop", a->hop, "Frames computed at a time, 1 .. 30 (default 2)");
  cmd->add_option("--chunk-ms", a->chunk_ms, "Milliseconds of speech per pushed chunk (default 20)");
  cmd->add_flag("--realtime", a->realtime, "Push chunks at the clock's pace and read poses at 60 Hz meanwhile");
  cmd->add_option("--steps", a->steps, "DDIM steps per hop (default 10)");
  cmd->add_option("--seed", a->seed, "Random seed: same seed, same motion (default: the model's)");
  add_real_length_options(*cmd, a->real_length, a->reference, a->reference_frame);
  cmd->add_option("--threads", a->threads, "Compute threads of the stream (default 1)");
  add_isa_option(*cmd, a->isa);
  add_precision_option(*cmd, a->precision);
  add_device_option(*cmd, a->device);
  cmd->add_flag("-q,--quiet", a->quiet, "No summary or warnings");
  cmd->callback([a] { run_stream(*a); });
}

}  // namespace c2g2::cli
