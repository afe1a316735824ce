#include "dataset/clip_dataset.h"

#include <cmath>
#include <cstring>
#include <regex>
#include <set>

#include "audio/audio_windows.h"
#include "audio/waveform.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/json_document.h"
#include "io/safetensors.h"
#include "motion/motion.h"

namespace c2g2 {
namespace {

using json = nlohmann::json;
using ordered_json = nlohmann::ordered_json;

const std::regex kShardName("clips-[0-9]{5}\\.safetensors");
const std::regex kSplitName("[a-z0-9_]{1,32}");
const std::set<std::string> kKnownFields = {"format",      "version",       "skeleton",          "fps",
                                            "clip_frames", "dir_vec_width", "audio_sample_rate", "audio_samples",
                                            "mean_dir_vec", "clip_count",   "splits",            "speakers",
                                            "sources",     "shards",        "provenance"};

[[noreturn]] void bad(const std::string& label, const std::string& where, const std::string& problem) {
  fail(ErrorCode::kParse, label + ": " + where + ": " + problem);
}

const json& field(const json& obj, const std::string& name, const std::string& label, const std::string& where) {
  const auto it = obj.find(name);
  if (it == obj.end()) bad(label, where, "missing field '" + name + "'");
  return *it;
}

int64_t integer(const json& v, const std::string& label, const std::string& where, int64_t min) {
  if (!v.is_number_integer() || v.get<int64_t>() < min)
    bad(label, where, "expected an integer >= " + std::to_string(min) + ", got " + v.dump());
  return v.get<int64_t>();
}

std::string text(const json& v, const std::string& label, const std::string& where) {
  if (!v.is_string() || v.get<std::string>().empty()) bad(label, where, "expected a non-empty string");
  return v.get<std::string>();
}

void expect_constant(const json& doc, const std::string& name, int64_t expected, const std::string& label) {
  const int64_t got = integer(field(doc, name, label, "/"), label, "/" + name, 0);
  if (got != expected)
    bad(label, "/" + name, "is " + std::to_string(got) + ", this format requires " + std::to_string(expected));
}

std::vector<std::string> names(const json& doc, const std::string& key, const std::string& label) {
  const json& arr = field(doc, key, label, "/");
  if (!arr.is_array()) bad(label, "/" + key, "expected an array");
  std::vector<std::string> out;
  for (size_t i = 0; i < arr.size(); ++i) out.push_back(text(arr[i], label, "/" + key + "/" + std::to_string(i)));
  return out;
}

// A tensor of the shard with exactly this dtype and shape.
const TensorView& tensor(const SafetensorsFile& file, const std::string& name, DType dtype,
                         const std::vector<int64_t>& shape) {
  const TensorView* view = file.find(name);
  if (!view) fail(ErrorCode::kParse, file.label() + ": tensor '" + name + "' is missing");
  TensorView expected;
  expected.shape = shape;
  if (view->dtype != dtype || view->shape != shape)
    fail(ErrorCode::kParse, file.label() + ": tensor '" + name + "' is " + dtype_name(view->dtype) + " " +
                                view->shape_string() + ", expected " + dtype_name(dtype) + " " +
                                expected.shape_string());
  return *view;
}

template <typename T>
std::vector<T> copy_of(const TensorView& view) {
  std::vector<T> out(size_t(view.numel()));
  if (!out.empty()) std::memcpy(out.data(), view.data, view.nbytes);
  return out;
}

std::vector<float> finite_floats(const SafetensorsFile& file, const std::string& name,
                                 const std::vector<int64_t>& shape) {
  std::vector<float> out = copy_of<float>(tensor(file, name, DType::kF32, shape));
  for (size_t i = 0; i < out.size(); ++i)
    if (!std::isfinite(out[i]))
      fail(ErrorCode::kParse, file.label() + ": tensor '" + name + "' element " + std::to_string(i) + " is not finite");
  return out;
}

std::vector<int64_t> ids(const SafetensorsFile& file, const std::string& name, int64_t clips, int64_t limit) {
  std::vector<int64_t> out = copy_of<int64_t>(tensor(file, name, DType::kI64, {clips}));
  for (size_t i = 0; i < out.size(); ++i)
    if (out[i] < 0 || out[i] >= limit)
      fail(ErrorCode::kParse, file.label() + ": tensor '" + name + "' clip " + std::to_string(i) + " is " +
                                  std::to_string(out[i]) + ", outside [0, " + std::to_string(limit) + ")");
  return out;
}

}  // namespace

bool is_valid_split_name(const std::string& name) { return std::regex_match(name, kSplitName); }

int64_t ClipDatasetIndex::clip_count() const {
  int64_t n = 0;
  for (const ClipShardInfo& s : shards) n += s.clips;
  return n;
}

std::map<std::string, int64_t> ClipDatasetIndex::split_counts() const {
  std::map<std::string, int64_t> counts;
  for (const ClipShardInfo& s : shards) counts[s.split] += s.clips;
  return counts;
}

ordered_json encode_clip_dataset_index(const ClipDatasetIndex& index) {
  ordered_json doc;
  doc["format"] = kClipDatasetFormat;
  doc["version"] = kClipDatasetVersion;
  doc["skeleton"] = index.spec().name;
  doc["fps"] = kMotionFps;
  doc["clip_frames"] = kWindowFrames;
  doc["dir_vec_width"] = index.spec().dir_vec_width();
  doc["audio_sample_rate"] = kSpeechSampleRate;
  doc["audio_samples"] = kTrainingClipSamples;
  ordered_json mean;
  mean["source"] = mean_dir_vec_source_name(index.mean_source);
  mean["values"] = ordered_json::array();
  for (float v : index.mean_dir_vec) mean["values"].push_back(double(v));
  doc["mean_dir_vec"] = mean;
  doc["clip_count"] = index.clip_count();
  doc["splits"] = ordered_json::object();
  for (const auto& [split, n] : index.split_counts()) doc["splits"][split] = n;
  doc["speakers"] = ordered_json::array();
  for (size_t i = 0; i < index.speakers.size(); ++i)
    doc["speakers"].push_back({{"id", i}, {"name", index.speakers[i]}});
  doc["sources"] = index.sources;
  doc["shards"] = ordered_json::array();
  for (const ClipShardInfo& s : index.shards)
    doc["shards"].push_back({{"file", s.file}, {"split", s.split}, {"clips", s.clips}});
  doc["provenance"] = index.provenance;
  return doc;
}

ClipDatasetIndex parse_clip_dataset_index(const json& doc, const std::string& label) {
  if (!doc.is_object()) bad(label, "/", "expected a JSON object");
  for (const auto& item : doc.items())
    if (!kKnownFields.count(item.key())) bad(label, "/" + item.key(), "unknown field");
  if (field(doc, "format", label, "/") != kClipDatasetFormat)
    bad(label, "/format", "is not \"" + std::string(kClipDatasetFormat) + "\"");
  const int64_t version = integer(field(doc, "version", label, "/"), label, "/version", 1);
  if (version != kClipDatasetVersion)
    bad(label, "/version", "version " + std::to_string(version) + " is not supported (this reader knows " +
                               std::to_string(kClipDatasetVersion) + ")");
  ClipDatasetIndex index;
  const std::string skeleton = text(field(doc, "skeleton", label, "/"), label, "/skeleton");
  const auto kind = find_skeleton_kind(skeleton);
  if (!kind) bad(label, "/skeleton", "unknown skeleton '" + skeleton + "' (known: " + known_skeleton_names() + ")");
  index.skeleton = *kind;
  expect_constant(doc, "fps", kMotionFps, label);
  expect_constant(doc, "clip_frames", kWindowFrames, label);
  expect_constant(doc, "dir_vec_width", index.spec().dir_vec_width(), label);
  expect_constant(doc, "audio_sample_rate", kSpeechSampleRate, label);
  expect_constant(doc, "audio_samples", kTrainingClipSamples, label);

  const json& mean = field(doc, "mean_dir_vec", label, "/");
  if (!mean.is_object()) bad(label, "/mean_dir_vec", "expected an object");
  const std::string source = text(field(mean, "source", label, "/mean_dir_vec"), label, "/mean_dir_vec/source");
  const auto mean_source = find_mean_dir_vec_source(source);
  if (!mean_source) bad(label, "/mean_dir_vec/source", "'" + source + "' is neither \"official\" nor \"computed\"");
  index.mean_source = *mean_source;
  const json& values = field(mean, "values", label, "/mean_dir_vec");
  if (!values.is_array() || values.size() != size_t(index.spec().dir_vec_width()))
    bad(label, "/mean_dir_vec/values", "expected " + std::to_string(index.spec().dir_vec_width()) + " numbers");
  for (size_t i = 0; i < values.size(); ++i) {
    if (!values[i].is_number() || !std::isfinite(values[i].get<double>()) || std::fabs(values[i].get<double>()) > 1.0)
      bad(label, "/mean_dir_vec/values/" + std::to_string(i), "expected a number in [-1, 1]");
    index.mean_dir_vec.push_back(values[i].get<float>());
  }

  const json& speakers = field(doc, "speakers", label, "/");
  if (!speakers.is_array()) bad(label, "/speakers", "expected an array");
  std::set<std::string> seen;
  for (size_t i = 0; i < speakers.size(); ++i) {
    const std::string where = "/speakers/" + std::to_string(i);
    if (!speakers[i].is_object()) bad(label, where, "expected an object");
    if (integer(field(speakers[i], "id", label, where), label, where + "/id", 0) != int64_t(i))
      bad(label, where + "/id", "speaker ids must be 0, 1, 2, ... in order");
    index.speakers.push_back(text(field(speakers[i], "name", label, where), label, where + "/name"));
    if (!seen.insert(index.speakers.back()).second) bad(label, where + "/name", "duplicate speaker name");
  }
  index.sources = names(doc, "sources", label);

  const json& shards = field(doc, "shards", label, "/");
  if (!shards.is_array()) bad(label, "/shards", "expected an array");
  seen.clear();
  for (size_t i = 0; i < shards.size(); ++i) {
    const std::string where = "/shards/" + std::to_string(i);
    if (!shards[i].is_object()) bad(label, where, "expected an object");
    ClipShardInfo s;
    s.file = text(field(shards[i], "file", label, where), label, where + "/file");
    // The name pattern also keeps readers inside the dataset directory.
    if (!std::regex_match(s.file, kShardName)) bad(label, where + "/file", "'" + s.file + "' is not clips-NNNNN.safetensors");
    if (!seen.insert(s.file).second) bad(label, where + "/file", "'" + s.file + "' is listed twice");
    s.split = text(field(shards[i], "split", label, where), label, where + "/split");
    if (!is_valid_split_name(s.split)) bad(label, where + "/split", "'" + s.split + "' is not [a-z0-9_]{1,32}");
    s.clips = integer(field(shards[i], "clips", label, where), label, where + "/clips", 1);
    index.shards.push_back(s);
  }
  const int64_t count = integer(field(doc, "clip_count", label, "/"), label, "/clip_count", 0);
  if (count != index.clip_count())
    bad(label, "/clip_count", std::to_string(count) + " does not match the shards' " +
                                  std::to_string(index.clip_count()) + " clips");
  const json& splits = field(doc, "splits", label, "/");
  if (!splits.is_object()) bad(label, "/splits", "expected an object");
  const auto counts = index.split_counts();
  if (splits.size() != counts.size()) bad(label, "/splits", "does not list exactly the shards' splits");
  for (const auto& [split, n] : counts)
    if (!splits.contains(split) || integer(splits[split], label, "/splits/" + split, 0) != n)
      bad(label, "/splits/" + split, "does not match the shards' " + std::to_string(n) + " clips");

  if (doc.contains("provenance")) {
    if (!doc["provenance"].is_object()) bad(label, "/provenance", "expected an object");
    index.provenance = ordered_json::parse(doc["provenance"].dump());
  }
  return index;
}

ClipDatasetIndex read_clip_dataset_index(const std::string& dir) {
  const std::string path = dir + "/" + kClipDatasetIndexFile;
  const std::string bytes = read_file(path, ClipDatasetIndex::kMaxIndexBytes);
  return parse_clip_dataset_index(parse_json_document(bytes, path), path);
}

ClipShard read_clip_shard(const std::string& dir, const ClipDatasetIndex& index, size_t shard) {
  if (shard >= index.shards.size())
    fail(ErrorCode::kInvalidArgument, dir + ": no shard " + std::to_string(shard) + " (the dataset has " +
                                          std::to_string(index.shards.size()) + ")");
  return decode_clip_shard(SafetensorsFile::open(dir + "/" + index.shards[shard].file), index, shard);
}

ClipShard decode_clip_shard(const SafetensorsFile& file, const ClipDatasetIndex& index, size_t shard) {
  const ClipShardInfo& info = index.shards.at(shard);
  const auto& meta = file.metadata();
  const auto format = meta.find("format");
  const auto split = meta.find("split");
  if (format == meta.end() || format->second != kClipShardFormat)
    fail(ErrorCode::kParse, file.label() + ": metadata 'format' is not \"" + kClipShardFormat + "\"");
  if (split == meta.end() || split->second != info.split)
    fail(ErrorCode::kParse, file.label() + ": metadata 'split' does not match the index's \"" + info.split + "\"");
  if (file.tensors().size() != 6)
    fail(ErrorCode::kParse, file.label() + ": has " + std::to_string(file.tensors().size()) +
                                " tensors, a shard has exactly dir_vec, real, audio, speaker, source, start_frame");
  const int64_t n = info.clips;
  const int64_t width = index.spec().dir_vec_width();
  ClipShard out;
  out.clips = n;
  out.dir_vec = finite_floats(file, "dir_vec", {n, kWindowFrames, width});
  out.real = finite_floats(file, "real", {n, kWindowFrames, width});
  out.audio = finite_floats(file, "audio", {n, kTrainingClipSamples});
  out.speaker = ids(file, "speaker", n, int64_t(index.speakers.size()));
  out.source = ids(file, "source", n, int64_t(index.sources.size()));
  out.start_frame = ids(file, "start_frame", n, Motion::kMaxFrames);
  return out;
}

void verify_clip_dataset(const std::string& dir) {
  const ClipDatasetIndex index = read_clip_dataset_index(dir);
  for (size_t i = 0; i < index.shards.size(); ++i) read_clip_shard(dir, index, i);
}

}  // namespace c2g2
