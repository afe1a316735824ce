// The files shipped with the built-in default model: each one the SDK writes
// is valid against its schema, and they describe the same pack.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/model_pack_manifest.h"
#include "schema_validation.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;

nlohmann::json read_json(const std::string& path) { return nlohmann::json::parse(read_file(path, 64 << 20)); }

const std::string kPack = C2G2_DEFAULT_MODEL_DIR;

TEST(DefaultModelFiles, EveryJsonFileMatchesItsSchema) {
  EXPECT_EQ(test::joined(test::schema_errors("model_pack.schema.json", read_json(kPack + "/manifest.json"))), "");
  EXPECT_EQ(test::joined(test::schema_errors("fgd_network.schema.json", read_json(kPack + "/fgd/manifest.json"))), "");
  EXPECT_EQ(test::joined(test::schema_errors("evaluation.schema.json", read_json(kPack + "/evaluation.json"))), "");
  int recipes = 0;
  for (const auto& entry : fs::directory_iterator(kPack + "/training"))
    if (entry.path().extension() == ".json") {
      EXPECT_EQ(test::joined(test::schema_errors("training_recipe.schema.json", read_json(entry.path().string()))), "")
          << entry.path();
      ++recipes;
    }
  EXPECT_EQ(recipes, 4) << "the recipe of each stage and of the FGD network, as run";
}

TEST(DefaultModelFiles, TheEvaluationReportIsOfThisPackAndItsFgdNetwork) {
  const ModelPackManifest manifest = read_model_pack_manifest(kPack);
  const nlohmann::json report = read_json(kPack + "/evaluation.json");
  EXPECT_EQ(report["model"], manifest.name);
  EXPECT_EQ(report["fgd_network"], read_json(kPack + "/fgd/manifest.json")["name"]);
  EXPECT_DOUBLE_EQ(report["guidance_scale"].get<double>(), manifest.guidance_scale);
}

}  // namespace
}  // namespace c2g2
