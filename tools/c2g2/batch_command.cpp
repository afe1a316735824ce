// c2g2 batch: a game's dialogue, one manifest row a line, onto characters or
// into motion files: resumable (a finished line is skipped), every output
// written all or none, a failing line reported without stopping the others,
// N local workers sharing one loaded model, and --shard I/N for array jobs.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "audio/speech_audio.h"
#include "batch_manifest.h"
#include "commands.h"
#include "core/error.h"
#include "core/limits.h"
#include "engine/gesture_session.h"
#include "io/atomic_file.h"
#include "io/json_document.h"
#include "io/output_location.h"
#include "progress_bar.h"
#include "shared_options.h"
#include "take_output.h"

namespace c2g2::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// The hidden folder inside --out that holds a done marker a finished line.
constexpr const char* kMarkerFolder = ".c2g2-batch";
constexpr uint64_t kMaxMarkerBytes = 1 << 20;

struct BatchArgs {
  std::string manifest, out, model, shard = "0/1", isa;
  int workers = 1;
  int threads = 0;
  bool quiet = false;
};

struct Shard {
  int64_t index = 0, count = 1;
};

Shard parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  auto number = [](const std::string& digits) -> int64_t {
    if (digits.empty() || digits.size() > 7 || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stoll(digits);
  };
  const Shard s{slash == std::string::npos ? -1 : number(text.substr(0, slash)),
                slash == std::string::npos ? -1 : number(text.substr(slash + 1))};
  if (s.index < 0 || s.count < 1 || s.index >= s.count)
    fail(ErrorCode::kInvalidArgument,
         "--shard expects I/N with 0 <= I < N (at most 7 digits each), got '" + text + "'");
  return s;
}

enum class Status { kPending, kDone, kSkipped, kFailed, kCancelled };
const char* status_name(Status s) {
  switch (s) {
    case Status::kDone:
      return "done";
    case Status::kSkipped:
      return "skipped";
    case Status::kFailed:
      return "failed";
    case Status::kCancelled:
      return "cancelled";
    default:
      return "pending";
  }
}

struct LineOutcome {
  Status status = Status::kPending;
  std::string error;
  double seconds = 0;
  std::vector<std::string> files;  // names inside --out
};

// What a line's outputs depend on: its fields (paths resolved), the speech
// file's size and time, and the model. A done marker holding another key is
// stale and the line runs again.
json line_key(const BatchLine& line, const std::string& model) {
  json key = {{"speech", line.speech},
              {"character", line.character},
              {"map", line.map_file},
              {"out", line.out},
              {"model", model}};
  const SamplerSettings& s = line.sampler;
  key["seed"] = s.seed ? json(*s.seed) : json();
  key["sampler"] = s.sampler ? json(*s.sampler) : json();
  key["steps"] = s.steps;
  key["guidance"] = s.guidance ? json(*s.guidance) : json();
  key["eta"] = s.eta ? json(*s.eta) : json();
  std::error_code ec;
  const auto bytes = fs::file_size(fs::u8path(line.speech), ec);
  key["speech_bytes"] = ec ? json() : json(static_cast<uint64_t>(bytes));
  const auto time = fs::last_write_time(fs::u8path(line.speech), ec);
  key["speech_time"] = ec ? json() : json(static_cast<int64_t>(time.time_since_epoch().count()));
  return key;
}

std::string marker_path(const fs::path& out_dir, const BatchLine& line) {
  return (out_dir / kMarkerFolder / (line.out + ".done.json")).string();
}

// A line is finished when its marker (written after its outputs were moved
// into place) holds the line's key and every file it lists is there at the
// size it records.
bool is_finished(const fs::path& out_dir, const BatchLine& line, const json& key, std::vector<std::string>& files) {
  std::error_code ec;
  const std::string path = marker_path(out_dir, line);
  if (!fs::is_regular_file(path, ec)) return false;
  try {
    const json marker = parse_json_document(read_file(path, kMaxMarkerBytes), path);
    if (!marker.is_object() || marker.value("format", "") != "c2g2-batch-done" || marker.value("line", json()) != key ||
        !marker.contains("files") || !marker["files"].is_array())
      return false;
    files.clear();
    for (const json& f : marker["files"]) {
      const std::string name = f.value("name", "");
      if (name.empty() || name.find('/') != std::string::npos) return false;
      const auto size = fs::file_size(out_dir / name, ec);
      if (ec || !f.contains("bytes") || f["bytes"] != size) return false;
      files.push_back(name);
    }
    return !files.empty();
  } catch (const std::exception&) {
    return false;  // an unreadable marker: the line runs again
  }
}

std::atomic<bool> g_interrupted{false};
extern "C" void on_batch_interrupt(int) { g_interrupted.store(true); }

class LineRunner {
 public:
  LineRunner(std::shared_ptr<const GestureModel> model, fs::path out_dir, int threads, std::string isa)
      : session_(std::move(model)), out_dir_(std::move(out_dir)), threads_(threads), isa_(std::move(isa)) {}

  LineOutcome run(const BatchLine& line, const json& key) {
    LineOutcome outcome;
    const auto start = std::chrono::steady_clock::now();
    try {
      outcome.files = generate(line, key);
      outcome.status = Status::kDone;
    } catch (const Error& e) {
      outcome.status = e.code() == ErrorCode::kCancelled ? Status::kCancelled : Status::kFailed;
      outcome.error = e.what();
    } catch (const std::bad_alloc&) {
      outcome.status = Status::kFailed;
      outcome.error = "out of memory";
    } catch (const std::exception& e) {
      outcome.status = Status::kFailed;
      outcome.error = std::string("internal error: ") + e.what();
    }
    outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return outcome;
  }

 private:
  std::vector<std::string> generate(const BatchLine& line, const json& key) {
    const TakeOutput output{(out_dir_ / line.out).string(), line.character, line.map_file, "", false, false};
    check_take_output(output);
    SpeechAudio speech = load_speech(line.speech);
    const Waveform heard = output.animates() ? speech.waveform : Waveform{};
    session_.set_speech(std::move(speech.waveform));
    SamplerSettings settings = line.sampler;
    settings.threads = threads_;
    settings.isa = isa_;
    apply_sampler_settings(session_, settings);
    GenerationResult result = session_.generate(nullptr, [](int64_t, int64_t) { return !g_interrupted.load(); });
    result.unit.provenance["audio"] = line.speech;
    const WrittenTake written = write_take(output, result.unit, result.unit, heard);
    // The marker goes last: a line is finished only once all its files are in place.
    json marker = {{"format", "c2g2-batch-done"}, {"format_version", 1}, {"line", key}, {"files", json::array()}};
    std::vector<std::string> names;
    for (const std::string& file : written.files) {
      const std::string name = fs::path(file).filename().string();
      marker["files"].push_back({{"name", name}, {"bytes", static_cast<uint64_t>(fs::file_size(file))}});
      names.push_back(name);
    }
    write_file_atomic(marker_path(out_dir_, line), marker.dump(2) + "\n");
    return names;
  }

  GestureSession session_;
  fs::path out_dir_;
  int threads_;
  std::string isa_;
};

std::string summary_name(const Shard& shard) {
  if (shard.count == 1) return "batch_summary.json";
  return "batch_summary.shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".json";
}

std::string cut(const std::string& text, size_t width) {
  std::string one_line = text.substr(0, text.find('\n'));
  return one_line.size() <= width ? one_line : one_line.substr(0, width - 3) + "...";
}

void print_table(const std::vector<const BatchLine*>& lines, const std::vector<LineOutcome>& outcomes) {
  size_t out_width = 3;
  for (const BatchLine* line : lines) out_width = std::max(out_width, std::min<size_t>(line->out.size(), 40));
  std::printf("%6s  %-*s  %-9s  %8s  %s\n", "line", static_cast<int>(out_width), "out", "status", "seconds", "error");
  for (size_t i = 0; i < lines.size(); ++i)
    std::printf("%6lld  %-*s  %-9s  %8.2f  %s\n", static_cast<long long>(lines[i]->number), static_cast<int>(out_width),
                cut(lines[i]->out, 40).c_str(), status_name(outcomes[i].status), outcomes[i].seconds,
                cut(outcomes[i].error, 200).c_str());
}

void run_batch(const BatchArgs& a) {
  const Shard shard = parse_shard(a.shard);
  if (a.workers < 1 || a.workers > kMaxThreads)
    fail(ErrorCode::kInvalidArgument, "--workers must be from 1 to " + std::to_string(kMaxThreads));
  if (a.threads < 0 || a.threads > kMaxThreads)
    fail(ErrorCode::kInvalidArgument,
         "--threads must be from 1 to " + std::to_string(kMaxThreads) + " (0: shared out)");
  // The whole manifest is checked before anything is written.
  const std::vector<BatchLine> manifest = read_batch_manifest(a.manifest);
  std::vector<const BatchLine*> lines;  // this shard's: line k (from 0) when k mod N = I
  for (const BatchLine& line : manifest)
    if ((line.number - 1) % shard.count == shard.index) lines.push_back(&line);

  const fs::path out_dir = fs::u8path(a.out);
  std::error_code ec;
  if (fs::exists(out_dir, ec) && !fs::is_directory(out_dir, ec))
    fail(ErrorCode::kIo, a.out + ": exists and is not a folder");
  const std::string model_dir = a.model.empty() ? default_model_dir() : a.model;
  auto model = GestureModel::load(model_dir);
  fs::create_directories(out_dir / kMarkerFolder, ec);
  if (ec) fail(ErrorCode::kIo, a.out + ": cannot create the output folder: " + ec.message());
  const std::string summary_path = (out_dir / summary_name(shard)).string();
  check_output_location(summary_path);

  const int cores = std::max(1u, std::thread::hardware_concurrency());
  const int workers = static_cast<int>(std::min<size_t>(a.workers, std::max<size_t>(lines.size(), 1)));
  // Each worker computes with its own threads; together no more than the cores.
  const int threads = a.threads > 0 ? a.threads : std::max(1, cores / workers);

  std::vector<json> keys;
  std::vector<LineOutcome> outcomes(lines.size());
  std::vector<size_t> todo;
  for (size_t i = 0; i < lines.size(); ++i) {
    keys.push_back(line_key(*lines[i], model_dir));
    if (is_finished(out_dir, *lines[i], keys[i], outcomes[i].files))
      outcomes[i].status = Status::kSkipped;
    else
      todo.push_back(i);
  }

  const auto start = std::chrono::steady_clock::now();
  ProgressBar bar("batch", !a.quiet, "lines");
  std::mutex mutex;
  int64_t finished = static_cast<int64_t>(lines.size() - todo.size());
  bar.update(finished, static_cast<int64_t>(lines.size()));
  std::atomic<size_t> next{0};
  auto work = [&] {
    LineRunner runner(model, out_dir, threads, a.isa);
    for (size_t t; !g_interrupted.load() && (t = next.fetch_add(1)) < todo.size();) {
      const size_t i = todo[t];
      LineOutcome outcome = runner.run(*lines[i], keys[i]);
      std::lock_guard<std::mutex> lock(mutex);
      if (outcome.status == Status::kFailed && !a.quiet) {
        bar.finish();
        std::fprintf(stderr, "c2g2: line %lld (%s) failed: %s\n", static_cast<long long>(lines[i]->number),
                     lines[i]->out.c_str(), outcome.error.c_str());
      }
      outcomes[i] = std::move(outcome);
      bar.update(++finished, static_cast<int64_t>(lines.size()));
    }
  };
  std::signal(SIGINT, on_batch_interrupt);
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  std::signal(SIGINT, SIG_DFL);
  bar.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  int64_t counts[5] = {0, 0, 0, 0, 0};
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (size_t i = 0; i < lines.size(); ++i) {
    const LineOutcome& o = outcomes[i];
    ++counts[static_cast<int>(o.status)];
    rows.push_back({{"line", lines[i]->number},
                    {"out", lines[i]->out},
                    {"speech", lines[i]->speech},
                    {"status", status_name(o.status)},
                    {"error", o.error.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(o.error)},
                    {"seconds", o.seconds},
                    {"files", o.files}});
  }
  const int64_t failed = counts[static_cast<int>(Status::kFailed)];
  const int64_t unfinished = counts[static_cast<int>(Status::kPending)] + counts[static_cast<int>(Status::kCancelled)];
  const nlohmann::ordered_json summary = {{"format", "c2g2-batch-summary"},
                                          {"format_version", 1},
                                          {"manifest", a.manifest},
                                          {"model", model_dir},
                                          {"shard", {{"index", shard.index}, {"count", shard.count}}},
                                          {"workers", workers},
                                          {"threads_per_worker", threads},
                                          {"lines_in_manifest", manifest.size()},
                                          {"lines_in_shard", lines.size()},
                                          {"done", counts[static_cast<int>(Status::kDone)]},
                                          {"skipped", counts[static_cast<int>(Status::kSkipped)]},
                                          {"failed", failed},
                                          {"not_run", unfinished},
                                          {"seconds", seconds},
                                          {"lines", rows}};
  write_file_atomic(summary_path, summary.dump(2) + "\n");
  if (!a.quiet) {
    print_table(lines, outcomes);
    std::printf("%lld done, %lld skipped (finished before), %lld failed, %lld not run, in %.1f s; summary: %s\n",
                static_cast<long long>(counts[static_cast<int>(Status::kDone)]),
                static_cast<long long>(counts[static_cast<int>(Status::kSkipped)]), static_cast<long long>(failed),
                static_cast<long long>(unfinished), seconds, summary_path.c_str());
  }
  if (g_interrupted.load())
    fail(ErrorCode::kCancelled,
         "interrupted; " + std::to_string(unfinished) + " line(s) not run (run again to resume)");
  if (failed > 0)
    fail(ErrorCode::kInvalidArgument,
         std::to_string(failed) + " of " + std::to_string(lines.size()) + " line(s) failed; see " + summary_path);
}

}  // namespace

void add_batch_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("batch", "Generate gestures for every line of a dialogue manifest (resumable)");
  auto a = std::make_shared<BatchArgs>();
  cmd->add_option("--manifest", a->manifest, "Dialogue lines: a .csv or .json manifest (docs/batch.md)")->required();
  cmd->add_option("--out", a->out, "Output folder (made if missing); finished lines in it are skipped")->required();
  cmd->add_option("--model", a->model, "Model pack directory (default: the built-in model, or $C2G2_MODEL)");
  cmd->add_option("--workers", a->workers, "Lines generated at once, sharing one loaded model (default 1)");
  cmd->add_option("--threads", a->threads,
                  "Compute threads per worker (default: the cores shared out among the workers)");
  cmd->add_option("--shard", a->shard, "I/N: only line k (counting from 0) with k mod N = I (default 0/1)");
  add_isa_option(*cmd, a->isa);
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar or table (failed lines still print an error)");
  cmd->callback([a] { run_batch(*a); });
}

}  // namespace c2g2::cli
