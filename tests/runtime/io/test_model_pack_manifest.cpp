// The manifest writer's output is what assets_schema/model_pack.schema.json
// describes, and parsing it back gives the same manifest.
#include <gtest/gtest.h>

#include "io/model_pack_manifest.h"
#include "schema_validation.h"

namespace c2g2 {
namespace {

ModelPackManifest sample(bool srd) {
  ModelPackManifest m;
  m.name = "sample";
  m.skeleton = "ted_expressive";
  m.has_srd = srd;
  m.mean_dir_vec.assign(126, 0.25f);
  m.default_sampler = "ddim";
  m.default_steps = 50;
  m.provenance = {{"source", "unit test"}};
  m.licence = "CC0";
  return m;
}

TEST(ModelPackManifestSchema, WrittenManifestsValidate) {
  for (bool srd : {false, true}) {
    const auto doc = nlohmann::json::parse(model_pack_manifest_to_json(sample(srd)));
    EXPECT_EQ(test::joined(test::schema_errors("model_pack.schema.json", doc)), "") << "srd " << srd;
  }
  ModelPackManifest ted = sample(false);
  ted.skeleton = "ted_gesture";
  ted.pose_dim = 27;
  ted.latent_dim = ted.vq_hidden = 64;
  ted.mean_dir_vec.assign(27, 0.f);
  const auto doc = nlohmann::json::parse(model_pack_manifest_to_json(ted));
  EXPECT_EQ(test::joined(test::schema_errors("model_pack.schema.json", doc)), "");
}

TEST(ModelPackManifestSchema, SchemaRejectsWhatTheParserRejects) {
  auto doc = nlohmann::json::parse(model_pack_manifest_to_json(sample(true)));
  doc["skeleton"] = "smplx";
  EXPECT_FALSE(test::schema_errors("model_pack.schema.json", doc).empty());
  EXPECT_THROW(parse_model_pack_manifest(doc.dump(), "m.json"), std::exception);
}

TEST(ModelPackManifestSchema, ParseRoundTrip) {
  const ModelPackManifest m = sample(true);
  const ModelPackManifest back = parse_model_pack_manifest(model_pack_manifest_to_json(m), "m.json");
  EXPECT_EQ(back.name, m.name);
  EXPECT_EQ(back.mean_dir_vec, m.mean_dir_vec);
  EXPECT_EQ(back.has_srd, true);
  EXPECT_EQ(back.default_sampler, "ddim");
  EXPECT_EQ(back.default_steps, 50);
  EXPECT_EQ(back.provenance, m.provenance);
  EXPECT_EQ(model_pack_manifest_to_json(back), model_pack_manifest_to_json(m));
}

TEST(ModelPackManifestSchema, DiffusionParameterisationRoundTripsAndDefaultsToTheOfficial) {
  ModelPackManifest m = sample(true);
  m.time_input_scale = 50.0;
  m.prediction = DiffusionPrediction::kSample;
  const auto doc = nlohmann::json::parse(model_pack_manifest_to_json(m));
  EXPECT_EQ(test::joined(test::schema_errors("model_pack.schema.json", doc)), "");
  EXPECT_EQ(doc["diffusion"]["prediction"], "sample");
  const ModelPackManifest back = parse_model_pack_manifest(doc.dump(), "m.json");
  EXPECT_EQ(back.time_input_scale, 50.0);
  EXPECT_EQ(back.prediction, DiffusionPrediction::kSample);
  m.prediction = DiffusionPrediction::kVelocity;
  EXPECT_EQ(parse_model_pack_manifest(model_pack_manifest_to_json(m), "m.json").prediction,
            DiffusionPrediction::kVelocity);

  // Packs written before these fields existed (and converted official ones)
  // read as the official ε network with the raw β input.
  auto old = doc;
  old["diffusion"].erase("prediction");
  old["diffusion"].erase("time_input_scale");
  EXPECT_EQ(test::joined(test::schema_errors("model_pack.schema.json", old)), "");
  const ModelPackManifest official = parse_model_pack_manifest(old.dump(), "m.json");
  EXPECT_EQ(official.time_input_scale, 1.0);
  EXPECT_EQ(official.prediction, DiffusionPrediction::kEpsilon);

  for (const auto& [field, value] : {std::pair<std::string, nlohmann::json>{"prediction", "noise"},
                                     {"time_input_scale", 0.0},
                                     {"time_input_scale", -3.0}}) {
    auto bad = doc;
    bad["diffusion"][field] = value;
    EXPECT_FALSE(test::schema_errors("model_pack.schema.json", bad).empty()) << field << " " << value;
    try {
      parse_model_pack_manifest(bad.dump(), "m.json");
      ADD_FAILURE() << field << " " << value << " was accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("diffusion." + field), std::string::npos) << e.what();
    }
  }
}

TEST(ModelPackManifestSchema, BoneLengthBoundRoundTripsAndIsAbsentByDefault) {
  ModelPackManifest m = sample(true);
  const auto plain = nlohmann::json::parse(model_pack_manifest_to_json(m));
  EXPECT_FALSE(plain["srd"].contains("max_bone_length_ratio")) << "official packs are unbounded";
  EXPECT_EQ(parse_model_pack_manifest(plain.dump(), "m.json").srd_max_bone_length_ratio, 0.0);

  m.srd_max_bone_length_ratio = 1.25;
  const auto doc = nlohmann::json::parse(model_pack_manifest_to_json(m));
  EXPECT_EQ(test::joined(test::schema_errors("model_pack.schema.json", doc)), "");
  EXPECT_EQ(doc["srd"]["max_bone_length_ratio"], 1.25);
  EXPECT_EQ(parse_model_pack_manifest(doc.dump(), "m.json").srd_max_bone_length_ratio, 1.25);

  for (const nlohmann::json& value : {nlohmann::json(1.0), nlohmann::json(0.5), nlohmann::json("1.25"),
                                      nlohmann::json(1e9)}) {
    auto bad = doc;
    bad["srd"]["max_bone_length_ratio"] = value;
    EXPECT_FALSE(test::schema_errors("model_pack.schema.json", bad).empty()) << value;
    try {
      parse_model_pack_manifest(bad.dump(), "m.json");
      ADD_FAILURE() << value << " was accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("srd.max_bone_length_ratio"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("m.json"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace c2g2
