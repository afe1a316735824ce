#include "document_test_support.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>
#include <vector>

namespace c2g2::viewer::test {
namespace {

std::vector<float> unit_vectors(size_t bones, std::mt19937& random) {
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::vector<float> values;
  for (size_t bone = 0; bone < bones; ++bone) {
    float x = normal(random), y = normal(random), z = normal(random);
    const float length = std::sqrt(x * x + y * y + z * z);
    values.insert(values.end(), {x / length, y / length, z / length});
  }
  return values;
}

uint32_t read_u32(const std::string& bytes, size_t at) {
  uint32_t value = 0;
  std::memcpy(&value, bytes.data() + at, 4);
  return value;
}

uint16_t read_u16(const std::string& bytes, size_t at) {
  uint16_t value = 0;
  std::memcpy(&value, bytes.data() + at, 2);
  return value;
}

void append_u32(std::string& out, uint32_t value) { out.append(reinterpret_cast<const char*>(&value), 4); }

}  // namespace

MotionHandle make_motion(int64_t frames, uint32_t seed, int32_t representation) {
  std::mt19937 random(seed);
  const std::vector<float> dirs = unit_vectors(static_cast<size_t>(frames) * kPoseDim / 3, random);
  c2g2_motion* motion = nullptr;
  check(c2g2_motion_create(kSkeleton, representation, 15.0, frames, dirs.data(), dirs.size(), &motion),
        "making a test motion");
  return adopt(motion);
}

Pose make_pose(uint32_t seed) {
  std::mt19937 random(seed);
  return unit_vectors(kPoseDim / 3, random);
}

Take make_take(const std::string& name, int64_t frames, uint32_t seed) {
  Take take;
  take.name = name;
  take.unit = make_motion(frames, seed);
  take.settings.seed = seed;
  return take;
}

Document document_with_shape(int64_t frames, const std::string& folder) {
  Document document;
  document.set_model(folder + "/models/default", TakeShape{0, kPoseDim});
  document.set_audio(folder + "/speech/talk.wav", TakeShape{frames, kPoseDim});
  return document;
}

Document full_document(const std::string& folder) {
  Document document = document_with_shape(kSessionFrames, folder);
  document.set_character((std::filesystem::path(folder).parent_path() / "characters/hero.glb").string());
  Take first = make_take("Take 1", kSessionFrames, 1);
  first.real = make_motion(kSessionFrames, 2, C2G2_REPRESENTATION_REAL_LENGTH);
  first.settings = SamplerSettings{Sampler::kDdpm, 0, 0.0, (uint64_t{1} << 62) + 5};
  document.add_take(first);
  Take second = make_take("Take 1 in-between 1", kSessionFrames, 3);
  second.settings = SamplerSettings{Sampler::kDdim, 7, 0.25, 3, 2.5, Precision::kBf16};
  second.origin = TakeOrigin{TakeOrigin::Kind::kInbetween, 1, 5, 15};
  document.set_current_take(document.add_take(second));
  document.set_comparison_take(1);
  document.set_pin(3, make_pose(4));
  document.set_pin(20, make_pose(5));
  document.set_pin_radius(6);
  document.set_speaker({SpeakerChoice::Kind::kMotionFrame, folder + "/speakers/reference.c2m", 4});
  return document;
}

ScratchFolder::ScratchFolder() {
  std::string pattern = std::string(C2G2_TEST_BINARY_DIR) + "/scratch_XXXXXX";
  if (!::mkdtemp(&pattern[0])) throw std::runtime_error("cannot make a scratch folder under " C2G2_TEST_BINARY_DIR);
  path_ = pattern;
}

ScratchFolder::~ScratchFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

void write_wav_prefix(const std::string& source, const std::string& target, double seconds) {
  const std::string bytes = read_text(source);
  if (bytes.size() < 12 || bytes.compare(0, 4, "RIFF") != 0 || bytes.compare(8, 4, "WAVE") != 0)
    throw std::runtime_error(source + ": not a RIFF WAVE file");
  std::string format_chunk, data;
  for (size_t at = 12; at + 8 <= bytes.size();) {
    const std::string id = bytes.substr(at, 4);
    const uint32_t size = read_u32(bytes, at + 4);
    if (at + 8 + size > bytes.size()) throw std::runtime_error(source + ": chunk '" + id + "' runs past the end");
    if (id == "fmt ") format_chunk = bytes.substr(at + 8, size);
    if (id == "data") data = bytes.substr(at + 8, size);
    at += 8 + size + (size & 1);
  }
  if (format_chunk.size() < 16 || read_u16(format_chunk, 0) != 1)
    throw std::runtime_error(source + ": not a PCM WAV file");
  const uint32_t byte_rate = read_u32(format_chunk, 8);
  const uint16_t block_align = read_u16(format_chunk, 12);
  size_t keep = static_cast<size_t>(seconds * byte_rate);
  keep -= keep % block_align;
  if (keep > data.size()) throw std::runtime_error(source + ": shorter than " + std::to_string(seconds) + " s");

  std::string out = "RIFF";
  append_u32(out, static_cast<uint32_t>(4 + 8 + 16 + 8 + keep));
  out += "WAVEfmt ";
  append_u32(out, 16);
  out += format_chunk.substr(0, 16);
  out += "data";
  append_u32(out, static_cast<uint32_t>(keep));
  out += data.substr(0, keep);
  write_text(target, out);
}

ModelHandle DefaultModelTest::model_;

const std::string& DefaultModelTest::model_dir() {
  static const std::string dir = std::string(C2G2_TEST_SOURCE_DIR) + "/models/default";
  return dir;
}

void DefaultModelTest::SetUpTestSuite() {
  if (std::filesystem::exists(model_dir() + "/manifest.json")) model_ = load_model(model_dir());
}

void DefaultModelTest::TearDownTestSuite() { model_.reset(); }

void DefaultModelTest::SetUp() {
  if (!model_) GTEST_SKIP() << "no default model at " << model_dir();
}

std::string schema_errors(const std::string& schema_path, const nlohmann::json& document) {
  const nlohmann::json schema_json = nlohmann::json::parse(read_text(schema_path));
  valijson::Schema schema;
  valijson::SchemaParser parser;
  parser.populateSchema(valijson::adapters::NlohmannJsonAdapter(schema_json), schema);
  valijson::Validator validator;
  valijson::ValidationResults results;
  if (validator.validate(schema, valijson::adapters::NlohmannJsonAdapter(document), &results)) return "";
  std::string errors;
  valijson::ValidationResults::Error error;
  while (results.popError(error)) {
    for (const std::string& part : error.context) errors += part;
    errors += ": " + error.description + "\n";
  }
  return errors;
}

}  // namespace c2g2::viewer::test
