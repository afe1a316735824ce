// Absurd values in and out of the model: damaged weights and a mean pose of
// 1e39 are refused when the pack loads (through the C++ loader and the C
// ABI), speech beyond full scale reaches a session clipped with a logged
// warning, and NaN that a run produces anyway is reported as the model's
// fault, naming the pack.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "c2g2/c2g2.h"
#include "core/error.h"
#include "engine/gesture_engine.h"
#include "file_state.h"
#include "model/model_pack.h"
#include "test_paths.h"

namespace c2g2 {
namespace {
namespace fs = std::filesystem;

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A copy of models/default in a fresh folder, for editing.
std::string copy_of_default_pack(const std::string& tag) {
  const std::string dir = test::temp_dir(tag) + "/pack";
  fs::create_directories(dir);
  for (const char* name : {"manifest.json", "weights.safetensors"})
    fs::copy_file(fs::path(test::default_model_dir()) / name, fs::path(dir) / name);
  return dir;
}

// Sets element `element` of F32 tensor `tensor` in a safetensors file to `value`.
void set_weight(const std::string& path, const std::string& tensor, size_t element, float value) {
  std::string bytes = read_bytes(path);
  uint64_t header_size = 0;
  std::memcpy(&header_size, bytes.data(), sizeof header_size);
  const nlohmann::json header = nlohmann::json::parse(bytes.substr(8, header_size));
  const size_t at = 8 + header_size + header.at(tensor).at("data_offsets")[0].get<size_t>() + element * 4;
  std::memcpy(&bytes[at], &value, sizeof value);
  test::write_bytes(path, bytes);
}

constexpr const char* kWeight = "vqvae.decoder.conv_out.bias";

TEST(BadValues, DamagedWeightsAreRefusedAtLoadNamingTheTensor) {
  const std::pair<float, const char*> cases[] = {{std::numeric_limits<float>::quiet_NaN(), "NaN"},
                                                 {-std::numeric_limits<float>::infinity(), "infinite"},
                                                 {3e38f, "beyond the limit of ±1e+10"}};
  for (const auto& [value, problem] : cases) {
    SCOPED_TRACE(problem);
    const std::string dir = copy_of_default_pack("values_weights");
    const std::string weights = dir + "/weights.safetensors";
    set_weight(weights, kWeight, 17, value);
    try {
      model::load_model_pack(dir);
      ADD_FAILURE() << "a pack with a weight of " << value << " was loaded";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kParse);
      for (const std::string part : {weights, std::string(kWeight), std::string("element 17"), std::string(problem)})
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
    c2g2_model* model = nullptr;
    EXPECT_EQ(c2g2_model_load_from_file(dir.c_str(), &model), C2G2_PARSE);
    EXPECT_EQ(model, nullptr);
    EXPECT_NE(std::string(c2g2_last_error_message()).find(kWeight), std::string::npos) << c2g2_last_error_message();
  }
}

TEST(BadValues, MeanPoseOf1e39IsRefusedThroughTheCApi) {
  const std::string dir = copy_of_default_pack("values_mean");
  nlohmann::json manifest = nlohmann::json::parse(read_bytes(dir + "/manifest.json"));
  manifest["mean_dir_vec"][0] = 1e39;
  const std::string text = manifest.dump();
  const std::string weights = read_bytes(dir + "/weights.safetensors");
  c2g2_model* model = nullptr;
  EXPECT_EQ(c2g2_model_load_from_memory(text.data(), text.size(), weights.data(), weights.size(), "hostile", &model),
            C2G2_PARSE);
  EXPECT_EQ(model, nullptr);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("mean_dir_vec"), std::string::npos)
      << c2g2_last_error_message();
}

TEST(BadValues, LoudSamplesReachASessionClippedWithALoggedWarning) {
  c2g2_model* model = nullptr;
  ASSERT_EQ(c2g2_model_load_from_file(test::default_model_dir().c_str(), &model), C2G2_OK) << c2g2_last_error_message();
  c2g2_session* session = nullptr;
  ASSERT_EQ(c2g2_session_create(model, &session), C2G2_OK);
  std::vector<std::string> warnings;
  c2g2_set_log_callback(
      [](int32_t level, const char* message, void* user) {
        if (level == C2G2_LOG_WARNING) static_cast<std::vector<std::string>*>(user)->push_back(message);
      },
      &warnings);
  std::vector<float> samples(16000, 0.1f);
  samples[100] = 3e38f;
  EXPECT_EQ(c2g2_session_set_speech_samples(session, samples.data(), int64_t(samples.size()), 1, 16000), C2G2_OK);
  samples[100] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(c2g2_session_set_speech_samples(session, samples.data(), int64_t(samples.size()), 1, 16000),
            C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("NaN"), std::string::npos) << c2g2_last_error_message();
  c2g2_set_log_callback(nullptr, nullptr);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("speech samples: 1 samples lie beyond full scale"), std::string::npos) << warnings[0];
  std::vector<float> speech(16000);
  size_t written = 0;
  ASSERT_EQ(c2g2_session_copy_speech(session, speech.data(), speech.size(), &written), C2G2_OK);
  EXPECT_EQ(speech[100], 1.0f);
  c2g2_session_destroy(session);
  c2g2_model_destroy(model);
}

TEST(BadValues, NaNOutOfTheSamplerIsTheModelsFault) {
  std::shared_ptr<model::ModelPack> pack = model::load_model_pack(test::default_model_dir());
  {
    torch::NoGradGuard no_grad;
    pack->vqvae->named_parameters()[std::string(kWeight).substr(6)].fill_(std::numeric_limits<float>::quiet_NaN());
  }
  const GestureModel model(pack);
  Waveform speech;
  speech.samples.assign(16000, 0.0f);
  for (size_t i = 0; i < speech.samples.size(); ++i) speech.samples[i] = 0.3f * std::sin(0.02f * float(i));
  GenerationOptions options;
  options.sampler = SamplerKind::kDdim;
  options.steps = 2;
  options.threads = 1;
  try {
    generate(model, speech, options);
    FAIL() << "NaN motion was returned";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kModelIncompatible);
    for (const std::string part : {"model pack '" + pack->manifest.name + "'", std::string("NaN")})
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace c2g2
