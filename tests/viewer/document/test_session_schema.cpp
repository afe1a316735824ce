// assets_schema/viewer_session.schema.json describes what save_session
// writes: saved sessions pass it, and documents it rejects the loader rejects
// too.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "document/session_file.h"
#include "document_test_support.h"

namespace c2g2::viewer {
namespace {

using nlohmann::json;
using test::read_text;
using test::ScratchFolder;

std::string schema_errors(const json& document) { return test::schema_errors(C2G2_SESSION_SCHEMA, document); }

class SessionSchema : public ::testing::Test {
 protected:
  json saved(const Document& document) {
    save_session(document, path());
    return json::parse(read_text(path()));
  }
  std::string path() const { return scratch.file("session.json"); }

  ScratchFolder scratch;
};

TEST_F(SessionSchema, SavedSessionsPass) {
  EXPECT_EQ(schema_errors(saved(Document())), "");
  Document document = test::full_document(scratch.path());
  EXPECT_EQ(schema_errors(saved(document)), "");
  document.set_speaker({SpeakerChoice::Kind::kProfile, scratch.file("speaker.json"), 0});
  EXPECT_EQ(schema_errors(saved(document)), "");
  document.set_speaker({SpeakerChoice::Kind::kCharacterBones, "", 0});
  document.set_comparison_take(kNoTake);
  document.clear_pins();
  EXPECT_EQ(schema_errors(saved(document)), "");
}

TEST_F(SessionSchema, SessionsWithoutAPrecisionPass) {
  json old = saved(test::full_document(scratch.path()));
  for (json& take : old["takes"]) take["settings"].erase("precision");  // saved before the field existed
  EXPECT_EQ(schema_errors(old), "");
}

TEST_F(SessionSchema, DocumentsItRejectsTheLoaderRejects) {
  const json good = saved(test::full_document(scratch.path()));
  ASSERT_EQ(schema_errors(good), "");
  const std::vector<std::pair<std::string, std::function<void(json&)>>> damages = {
      {"no takes field", [](json& d) { d.erase("takes"); }},
      {"another format", [](json& d) { d["format"] = "c2g2-speaker"; }},
      {"a newer version", [](json& d) { d["format_version"] = 2; }},
      {"an unknown field", [](json& d) { d["zoom"] = 2.0; }},
      {"steps as a string", [](json& d) { d["takes"][0]["settings"]["steps"] = "7"; }},
      {"steps as a fraction", [](json& d) { d["takes"][0]["settings"]["steps"] = 7.5; }},
      {"an unknown sampler", [](json& d) { d["takes"][0]["settings"]["sampler"] = "euler"; }},
      {"an unknown precision", [](json& d) { d["takes"][0]["settings"]["precision"] = "fp16"; }},
      {"precision as a number", [](json& d) { d["takes"][1]["settings"]["precision"] = 2; }},
      {"eta above one", [](json& d) { d["takes"][1]["settings"]["ddim_eta"] = 1.5; }},
      {"a negative guidance scale", [](json& d) { d["takes"][1]["settings"]["guidance_scale"] = -0.5; }},
      {"guidance as a string", [](json& d) { d["takes"][0]["settings"]["guidance_scale"] = "2"; }},
      {"a negative seed", [](json& d) { d["takes"][0]["settings"]["seed"] = -3; }},
      {"a two-component bone", [](json& d) { d["pins"][0]["pose"][0] = {0.0, 1.0}; }},
      {"a motion frame without a frame", [](json& d) { d["speaker"].erase("frame"); }},
      {"an unknown speaker kind", [](json& d) { d["speaker"] = {{"kind", "voice"}}; }},
      {"a take file outside the takes folder", [](json& d) { d["takes"][0]["unit_motion"] = "/tmp/take.c2m"; }},
      {"a negative pin radius", [](json& d) { d["pin_radius"] = -1; }},
      {"negative steps", [](json& d) { d["takes"][0]["settings"]["steps"] = -2; }},
      {"pose_dim not a multiple of 3", [](json& d) { d["take_shape"]["pose_dim"] = 125; }},
      {"an in-between without an interval", [](json& d) { d["takes"][1]["origin"].erase("begin"); }},
      {"a generated take with a source", [](json& d) { d["takes"][0]["origin"]["source_take"] = 1; }},
      {"the current take as a string", [](json& d) { d["current_take"] = "2"; }},
      {"an empty take name", [](json& d) { d["takes"][0]["name"] = ""; }},
      {"a take name with a newline", [](json& d) { d["takes"][0]["name"] = "two\nlines"; }},
      {"take id zero", [](json& d) { d["takes"][0]["id"] = 0; }},
      {"frames beyond the limit", [](json& d) { d["take_shape"]["frames"] = 540001; }},
  };
  for (const auto& [what, damage] : damages) {
    json bad = good;
    damage(bad);
    EXPECT_NE(schema_errors(bad), "") << what << ": the schema accepts it";
    test::write_text(path(), bad.dump(1));
    EXPECT_THROW(load_session(path()), std::runtime_error) << what << ": the loader accepts it";
  }
}

}  // namespace
}  // namespace c2g2::viewer
