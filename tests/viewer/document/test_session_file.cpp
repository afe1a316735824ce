// Session files: a saved document loads back equal (motions bit for bit),
// paths are relative, saves are atomic, and every kind of bad file gives an
// error naming the file and the field.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "document/motion_data.h"
#include "document/precision_words.h"
#include "document/session_file.h"
#include "document/session_file_reader.h"
#include "document_test_support.h"

namespace c2g2::viewer {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::make_take;
using test::read_text;
using test::ScratchFolder;
using test::write_text;

class SessionFile : public ::testing::Test {
 protected:
  std::string session_path() const { return scratch.file("demo.json"); }
  json saved_json() const { return json::parse(read_text(session_path())); }
  void write_json(const json& root) const { write_text(session_path(), root.dump(1)); }

  // Saves the full document, lets `damage` change its JSON, writes it back
  // and expects loading to fail with the file and every fragment named.
  void expect_damaged_json_refused(const std::function<void(json&)>& damage,
                                   const std::vector<std::string>& fragments) {
    save_session(test::full_document(scratch.path()), session_path());
    json root = saved_json();
    damage(root);
    write_json(root);
    expect_load_error(fragments);
  }

  void expect_load_error(const std::vector<std::string>& fragments) const {
    try {
      load_session(session_path());
      ADD_FAILURE() << "the session loaded";
    } catch (const std::runtime_error& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.rfind(session_path(), 0), 0u) << "does not start with the file: " << message;
      for (const std::string& fragment : fragments)
        EXPECT_NE(message.find(fragment), std::string::npos) << "'" << fragment << "' not in: " << message;
    }
  }

  ScratchFolder scratch;
};

TEST_F(SessionFile, LoadsBackWhatWasSaved) {
  const Document document = test::full_document(scratch.path());
  save_session(document, session_path());
  const Document loaded = load_session(session_path());
  EXPECT_TRUE(loaded == document);
  ASSERT_EQ(loaded.data().takes.size(), document.data().takes.size());
  for (size_t i = 0; i < loaded.data().takes.size(); ++i) {
    const Take& original = document.data().takes[i];
    const Take& back = loaded.data().takes[i];
    EXPECT_NE(original.unit.get(), back.unit.get());
    const std::vector<float> a = motion_dirs(original.unit.get()), b = motion_dirs(back.unit.get());
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0) << "take " << original.id;
    EXPECT_EQ(bool(original.real), bool(back.real));
    if (original.real) EXPECT_TRUE(motions_bit_equal(original.real.get(), back.real.get()));
  }
}

TEST_F(SessionFile, LoadsBackAnEmptyDocument) {
  save_session(Document(), session_path());
  EXPECT_TRUE(load_session(session_path()) == Document());
  EXPECT_FALSE(fs::exists(session_takes_folder(session_path())));
}

TEST_F(SessionFile, StoresPathsRelativeToTheSessionFile) {
  save_session(test::full_document(scratch.path()), session_path());
  const json root = saved_json();
  EXPECT_EQ(root["audio"], "speech/talk.wav");
  EXPECT_EQ(root["model"], "models/default");
  EXPECT_EQ(root["character"], "../characters/hero.glb");
  EXPECT_EQ(root["speaker"]["path"], "speakers/reference.c2m");
  EXPECT_EQ(root["takes"][0]["unit_motion"].get<std::string>().rfind("demo.takes/take-1-unit-", 0), 0u);

  // The folder moved elsewhere loads with its paths in the new place.
  ScratchFolder elsewhere;
  const std::string moved = elsewhere.file("moved");
  fs::create_directory(moved);
  fs::copy(scratch.path(), moved, fs::copy_options::recursive);
  const Document loaded = load_session(moved + "/demo.json");
  EXPECT_EQ(loaded.data().audio_path, moved + "/speech/talk.wav");
  EXPECT_EQ(loaded.data().speaker.path, moved + "/speakers/reference.c2m");
  EXPECT_EQ(loaded.data().takes.size(), 2u);
}

TEST_F(SessionFile, ResavingRemovesOnlyTakeFilesNoLongerUsed) {
  Document document = test::full_document(scratch.path());
  save_session(document, session_path());
  const std::string takes_folder = session_takes_folder(session_path());
  const std::string take_2_file = scratch.file(saved_json()["takes"][1]["unit_motion"].get<std::string>());
  ASSERT_TRUE(fs::exists(take_2_file));
  write_text(takes_folder + "/notes.txt", "mine");

  document.remove_take(2);
  save_session(document, session_path());
  EXPECT_FALSE(fs::exists(take_2_file));
  EXPECT_TRUE(fs::exists(takes_folder + "/notes.txt"));
  EXPECT_TRUE(load_session(session_path()) == document);
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(takes_folder)) files += entry.path().extension() == ".c2m";
  EXPECT_EQ(files, 2u);  // take 1's unit and real-length motions
}

TEST_F(SessionFile, AFailedSaveLeavesThePreviousSessionLoadable) {
  Document before = test::full_document(scratch.path());
  while (!before.data().takes.empty()) before.remove_take(before.data().takes.front().id);
  save_session(before, session_path());
  const std::string previous_text = read_text(session_path());
  // A file where the takes folder must go: writing the takes fails.
  write_text(session_takes_folder(session_path()), "in the way");
  try {
    save_session(test::full_document(scratch.path()), session_path());
    ADD_FAILURE() << "the save succeeded";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("demo.takes"), std::string::npos) << error.what();
  }
  EXPECT_EQ(read_text(session_path()), previous_text);
  EXPECT_TRUE(load_session(session_path()) == before);
  for (const auto& entry : fs::directory_iterator(scratch.path()))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST_F(SessionFile, RefusesToSaveIntoAMissingFolder) {
  const std::string path = scratch.file("no/such/folder/demo.json");
  try {
    save_session(Document(), path);
    ADD_FAILURE() << "the save succeeded";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("does not exist"), std::string::npos) << error.what();
  }
  EXPECT_FALSE(fs::exists(scratch.file("no")));
}

TEST_F(SessionFile, NamesAMissingEmptyOrDamagedFile) {
  expect_load_error({"cannot open"});
  write_text(session_path(), "");
  expect_load_error({"the file is empty"});
  write_text(session_path(), "[1, 2]");
  expect_load_error({"expected an object"});
  fs::remove(session_path());
  fs::create_directory(session_path());
  expect_load_error({"is a directory"});
  fs::remove(session_path());

  save_session(test::full_document(scratch.path()), session_path());
  const std::string text = read_text(session_path());
  write_text(session_path(), text.substr(0, text.size() / 2));
  expect_load_error({"not valid JSON"});
}

TEST_F(SessionFile, RefusesAbsurdlyLargeFiles) {
  write_text(session_path(), "{}");
  fs::resize_file(session_path(), kMaxSessionFileBytes + 1);  // sparse: no real disk use
  expect_load_error({"more than the limit"});
}

// 0.2 MB of brackets once overflowed the stack when the error path dumped the
// value; the depth is now refused before parsing.
TEST_F(SessionFile, RefusesDeeplyNestedJson) {
  write_text(session_path(), "{\"format\": \"c2g2-viewer-session\", \"takes\": " + std::string(100000, '[') +
                                 std::string(100000, ']') + "}");
  expect_load_error({"nests deeper than 64 levels"});
}

TEST_F(SessionFile, RefusesNonFiniteNumbers) {
  save_session(test::full_document(scratch.path()), session_path());
  std::string text = read_text(session_path());
  const std::string eta = "\"ddim_eta\": 0.25";
  ASSERT_NE(text.find(eta), std::string::npos);
  write_text(session_path(), std::string(text).replace(text.find(eta), eta.size(), "\"ddim_eta\": NaN"));
  expect_load_error({"not valid JSON"});
  write_text(session_path(), std::string(text).replace(text.find(eta), eta.size(), "\"ddim_eta\": 1e400"));
  expect_load_error({"not valid JSON", "overflow"});
  expect_damaged_json_refused([](json& root) { root["pins"][0]["pose"][0][1] = 1e300; },
                              {"pins[0].pose[0]", "expected finite numbers"});
}

TEST_F(SessionFile, RefusesOtherFormatsAndVersions) {
  expect_damaged_json_refused([](json& root) { root.erase("format"); }, {"not a viewer session"});
  expect_damaged_json_refused([](json& root) { root["format"] = "c2g2-motion"; },
                              {"format", "'c2g2-motion' is not a viewer session"});
  expect_damaged_json_refused([](json& root) { root["format_version"] = 2; },
                              {"format_version", "version 2 is not supported"});
}

TEST_F(SessionFile, NamesTheFieldOfAWrongType) {
  expect_damaged_json_refused([](json& root) { root["takes"] = "none"; }, {"takes: expected an array"});
  expect_damaged_json_refused([](json& root) { root["takes"][0]["settings"]["steps"] = "5"; },
                              {"takes[0].settings.steps: expected an integer"});
  expect_damaged_json_refused([](json& root) { root["takes"][1]["settings"]["steps"] = 5.5; },
                              {"takes[1].settings.steps: expected an integer"});
  expect_damaged_json_refused([](json& root) { root["takes"][0]["name"] = 3; }, {"takes[0].name: expected a string"});
  expect_damaged_json_refused([](json& root) { root["takes"][0]["settings"]["seed"] = -1; },
                              {"takes[0].settings.seed: -1 is outside 0..9223372036854775807"});
  expect_damaged_json_refused([](json& root) { root["take_shape"] = 4; }, {"take_shape: expected an object"});
  expect_damaged_json_refused([](json& root) { root["current_take"] = "2"; }, {"current_take: expected an integer"});
  expect_damaged_json_refused([](json& root) { root["speaker"]["kind"] = "voice"; },
                              {"speaker.kind: unknown speaker reference 'voice'"});
  expect_damaged_json_refused([](json& root) { root["takes"][0]["settings"]["sampler"] = "euler"; },
                              {"takes[0].settings.sampler: unknown sampler 'euler'"});
  expect_damaged_json_refused([](json& root) { root["pins"][1]["pose"][3] = {1.0, 0.0}; },
                              {"pins[1].pose[3]: expected an [x, y, z] vector"});
  expect_damaged_json_refused([](json& root) { root["takes"][1]["settings"]["guidance_scale"] = "2"; },
                              {"takes[1].settings.guidance_scale: expected a number"});
  expect_damaged_json_refused([](json& root) { root["takes"][1]["settings"]["guidance_scale"] = -1; },
                              {"takes[1].settings.guidance_scale: value -1 is not at least 0"});
  expect_damaged_json_refused([](json& root) { root["pin_radius"] = -1; }, {"pin_radius: -1 is outside 0.."});
  expect_damaged_json_refused([](json& root) { root["takes"][1]["settings"]["precision"] = "fp16"; },
                              {"takes[1].settings.precision: unknown precision 'fp16'",
                               "expected 'default', 'fp32' or 'bf16'"});
  expect_damaged_json_refused([](json& root) { root["takes"][0]["settings"]["precision"] = "BF16"; },
                              {"takes[0].settings.precision: unknown precision 'BF16'"});
  expect_damaged_json_refused([](json& root) { root["takes"][0]["settings"]["precision"] = 2; },
                              {"takes[0].settings.precision: expected a string"});
}

TEST_F(SessionFile, LeavesTheModelsOptionRangesToTheRun) {
  // A file is read without its model, so it is checked as a format only; a
  // run refuses what the model's c2g2_option_limits do not allow.
  save_session(test::full_document(scratch.path()), session_path());
  json root = json::parse(read_text(session_path()));
  root["takes"][1]["settings"]["guidance_scale"] = 101;
  root["takes"][1]["settings"]["steps"] = 501;
  root["pin_radius"] = 61;
  write_text(session_path(), root.dump());
  const Document loaded = load_session(session_path());
  EXPECT_EQ(loaded.data().takes[1].settings.guidance_scale, 101.0);
  EXPECT_EQ(loaded.data().takes[1].settings.steps, 501);
  EXPECT_EQ(loaded.data().pin_radius, 61);
  root["pin_radius"] = 0;  // the model's default
  write_text(session_path(), root.dump());
  EXPECT_EQ(load_session(session_path()).data().pin_radius, 0);
}

TEST_F(SessionFile, ReadsAMissingOrNullGuidanceScaleAsTheModelsOwn) {
  const Document document = test::full_document(scratch.path());
  ASSERT_EQ(document.data().takes[1].settings.guidance_scale, 2.5);
  save_session(document, session_path());
  json root = json::parse(read_text(session_path()));
  EXPECT_TRUE(root["takes"][0]["settings"]["guidance_scale"].is_null());
  root["takes"][1]["settings"].erase("guidance_scale");  // as sessions saved before the field existed
  write_text(session_path(), root.dump());
  const Document loaded = load_session(session_path());
  EXPECT_FALSE(loaded.data().takes[0].settings.guidance_scale);
  EXPECT_FALSE(loaded.data().takes[1].settings.guidance_scale);
}

TEST_F(SessionFile, KeepsThePrecisionEachTakeAskedFor) {
  Document document = test::full_document(scratch.path());
  for (const Precision precision : {Precision::kDefault, Precision::kFp32, Precision::kBf16}) {
    Take take = test::make_take("Take " + std::string(precision_word(precision)), test::kSessionFrames, 7);
    take.settings.precision = precision;
    document.add_take(take);
  }
  save_session(document, session_path());
  const json root = saved_json();
  ASSERT_EQ(root["takes"].size(), 5u);
  EXPECT_EQ(root["takes"][0]["settings"]["precision"], "default");
  EXPECT_EQ(root["takes"][1]["settings"]["precision"], "bf16");
  EXPECT_EQ(root["takes"][2]["settings"]["precision"], "default");
  EXPECT_EQ(root["takes"][3]["settings"]["precision"], "fp32");
  EXPECT_EQ(root["takes"][4]["settings"]["precision"], "bf16");
  const Document loaded = load_session(session_path());
  ASSERT_EQ(loaded.data().takes.size(), 5u);
  EXPECT_EQ(loaded.data().takes[1].settings.precision, Precision::kBf16);
  EXPECT_EQ(loaded.data().takes[2].settings.precision, Precision::kDefault);
  EXPECT_EQ(loaded.data().takes[3].settings.precision, Precision::kFp32);
  EXPECT_EQ(loaded.data().takes[4].settings.precision, Precision::kBf16);
  EXPECT_TRUE(loaded == document);
}

TEST_F(SessionFile, ReadsAMissingPrecisionAsTheDefault) {
  save_session(test::full_document(scratch.path()), session_path());
  json root = saved_json();
  for (json& take : root["takes"]) take["settings"].erase("precision");  // as sessions saved before the field existed
  write_json(root);
  const Document loaded = load_session(session_path());
  ASSERT_EQ(loaded.data().takes.size(), 2u);
  EXPECT_EQ(loaded.data().takes[0].settings.precision, Precision::kDefault);
  EXPECT_EQ(loaded.data().takes[1].settings.precision, Precision::kDefault);
  EXPECT_EQ(loaded.data().takes[1].settings.steps, 7) << "the other settings are read as before";
}

TEST_F(SessionFile, NamesMissingAndUnknownFields) {
  expect_damaged_json_refused([](json& root) { root.erase("pin_radius"); }, {"pin_radius: missing"});
  expect_damaged_json_refused([](json& root) { root["takes"][1]["origin"].erase("end"); },
                              {"takes[1].origin.end: missing"});
  expect_damaged_json_refused([](json& root) { root["colour"] = "red"; }, {"colour: unknown field"});
  expect_damaged_json_refused([](json& root) { root["takes"][0]["settings"]["cfg"] = 1; },
                              {"takes[0].settings.cfg: unknown field"});
}

TEST_F(SessionFile, NamesAMissingOrCorruptTakeFile) {
  const auto take_file = [this] { return scratch.file(saved_json()["takes"][0]["unit_motion"].get<std::string>()); };
  save_session(test::full_document(scratch.path()), session_path());
  fs::remove(take_file());
  expect_load_error({"takes[0].unit_motion", take_file()});

  save_session(test::full_document(scratch.path()), session_path());
  const std::string bytes = read_text(take_file());
  write_text(take_file(), bytes.substr(0, bytes.size() / 2));
  expect_load_error({"takes[0].unit_motion", take_file()});
  std::string flipped = bytes;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x5a);
  write_text(take_file(), flipped);
  expect_load_error({"takes[0].unit_motion", take_file()});

  expect_damaged_json_refused([](json& root) { root["takes"][0]["unit_motion"] = "/etc/hostname"; },
                              {"takes[0].unit_motion", "is not a take file"});
  expect_damaged_json_refused([](json& root) { root["takes"][0]["real_motion"] = root["takes"][0]["unit_motion"]; },
                              {"take 1 'Take 1': real-length motion is a unit motion"});
}

TEST_F(SessionFile, ReadsTakeFilesThroughTheGivenReaderFromTheSessionsFolder) {
  save_session(test::full_document(scratch.path()), session_path());
  const json root = saved_json();
  std::vector<std::string> asked;
  const DocumentData data = read_session_data(read_text(session_path()), session_path(), [&](const std::string& path) {
    asked.push_back(path);
    return read_motion(path);
  });
  std::vector<std::string> expected;
  for (const json& take : root["takes"]) {
    expected.push_back((fs::path(scratch.path()) / take["unit_motion"].get<std::string>()).lexically_normal().string());
    if (!take["real_motion"].is_null())
      expected.push_back((fs::path(scratch.path()) / take["real_motion"].get<std::string>()).lexically_normal().string());
  }
  EXPECT_EQ(asked, expected);
  EXPECT_EQ(data.takes.size(), root["takes"].size());

  // A reader's failure is named with the take's field.
  try {
    read_session_data(read_text(session_path()), session_path(),
                      [](const std::string&) -> MotionHandle { throw std::runtime_error("no motions here"); });
    ADD_FAILURE() << "the session was read";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("takes[0].unit_motion: no motions here"), std::string::npos) << error.what();
  }
}

TEST_F(SessionFile, RefusesPinsOutsideTheTake) {
  expect_damaged_json_refused([](json& root) { root["pins"][1]["frame"] = test::kSessionFrames + 5; },
                              {"pin at frame 45 is outside the take's frames 0..39"});
  expect_damaged_json_refused([](json& root) { root["pins"][1]["frame"] = root["pins"][0]["frame"]; },
                              {"pins[1].frame: a second pin at frame"});
  expect_damaged_json_refused([](json& root) { root["pins"][0]["pose"].erase(0); },
                              {"pins[0].pose: 41 bone vectors, the take shape has 42"});
}

TEST_F(SessionFile, RefusesAbsurdSizesAndBrokenReferences) {
  expect_damaged_json_refused([](json& root) { root["take_shape"]["frames"] = 1000000000000; },
                              {"take_shape.frames: 1000000000000 is outside 0..540000"});
  expect_damaged_json_refused([](json& root) { root["takes"] = json::array(); for (int i = 0; i < 1001; ++i) root["takes"].push_back(nullptr); },
                              {"takes: 1001 items is more than the limit of 1000"});
  expect_damaged_json_refused([](json& root) { root["take_shape"]["frames"] = test::kSessionFrames + 1; },
                              {"take 1 'Take 1': unit motion has 40 frames"});
  expect_damaged_json_refused([](json& root) { root["current_take"] = 99; }, {"current take 99 is not a take"});
  expect_damaged_json_refused([](json& root) { root["next_take_id"] = 2; }, {"next take id 2"});
  expect_damaged_json_refused([](json& root) { root["takes"][1]["origin"]["source_take"] = 2; },
                              {"take 2", "not an earlier take"});
  expect_damaged_json_refused([](json& root) { root["takes"][1]["name"] = root["takes"][0]["name"]; },
                              {"already used by take 1"});
}

}  // namespace
}  // namespace c2g2::viewer
