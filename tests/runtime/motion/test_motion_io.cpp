#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/atomic_file.h"
#include "motion/crc32.h"
#include "motion/motion_io.h"
#include "schema_validation.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// Values that break naive float printing: signed zero, subnormals, extremes,
// neighbours of round numbers, repeating fractions.
const float kAwkward[] = {0.1f,
                          -0.0f,
                          1e-40f,
                          std::numeric_limits<float>::min(),
                          std::numeric_limits<float>::max(),
                          -std::numeric_limits<float>::max(),
                          std::nextafter(1.0f, 2.0f),
                          std::nextafter(1.0f, 0.0f),
                          1.0f / 3.0f,
                          16777217.0f,
                          -0.0737964f,
                          2.5e-8f};

// `extremes` adds ±FLT_MAX, whose joint positions overflow.
Motion sample_motion(SkeletonKind kind, DirRepresentation rep, int64_t frames, bool extremes = true) {
  Motion m;
  m.skeleton = kind;
  m.representation = rep;
  m.fps = 29.97;
  m.frames = frames;
  m.dirs.resize(static_cast<size_t>(frames) * skeleton_spec(kind).dir_vec_width());
  for (size_t i = 0; i < m.dirs.size(); ++i) m.dirs[i] = static_cast<float>(std::sin(0.731 * double(i)) * 1.1);
  for (size_t i = 0; i < std::size(kAwkward) && i < m.dirs.size(); ++i)
    if (extremes || std::fabs(kAwkward[i]) < 1e6f) m.dirs[i * 7 % m.dirs.size()] = kAwkward[i];
  m.provenance = {{"generator", "c2g2 unit test"}, {"seed", "1234"}, {"note", "quotes \" and ünïcödé"}};
  return m;
}

void expect_same(const Motion& a, const Motion& b) {
  EXPECT_EQ(a.skeleton, b.skeleton);
  EXPECT_EQ(a.representation, b.representation);
  EXPECT_EQ(std::memcmp(&a.fps, &b.fps, sizeof a.fps), 0) << a.fps << " vs " << b.fps;
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(a.provenance, b.provenance);
  ASSERT_EQ(a.dirs.size(), b.dirs.size());
  for (size_t i = 0; i < a.dirs.size(); ++i)
    ASSERT_EQ(std::memcmp(&a.dirs[i], &b.dirs[i], 4), 0) << "value " << i << ": " << a.dirs[i] << " vs " << b.dirs[i];
}

// Runs `fn`, which must throw a kParse error whose message starts with
// `label` and contains `expect`.
void expect_parse_error(const std::function<void()>& fn, const std::string& label, const std::string& expect) {
  try {
    fn();
    ADD_FAILURE() << "accepted; expected an error containing '" << expect << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kParse) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(label + ": ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << "expected '" << expect << "' in: " << e.what();
  }
}

std::vector<std::string> schema_errors(const json& doc) { return test::schema_errors("motion.schema.json", doc); }
using test::joined;

const SkeletonKind kKinds[] = {SkeletonKind::kTedGesture, SkeletonKind::kTedExpressive};
const DirRepresentation kReps[] = {DirRepresentation::kUnit, DirRepresentation::kRealLength};

TEST(MotionJson, RoundTripsBitExactly) {
  for (SkeletonKind kind : kKinds)
    for (DirRepresentation rep : kReps) {
      const Motion m = sample_motion(kind, rep, 5);
      expect_same(m, decode_motion_json(encode_motion_json(m), "mem.json"));
      const Motion finite = sample_motion(kind, rep, 5, false);
      expect_same(finite, decode_motion_json(encode_motion_json(finite, {true, 1.2}), "mem.json"));
    }
}

TEST(MotionJson, FloatsArePrintedShortest) {
  Motion m = sample_motion(SkeletonKind::kTedGesture, DirRepresentation::kUnit, 1);
  m.dirs[0] = 0.1f;
  m.dirs[1] = -0.0737964f;
  const json doc = json::parse(encode_motion_json(m));
  EXPECT_EQ(doc["dirs"][0][0][0].dump(), "0.1");
  EXPECT_EQ(doc["dirs"][0][0][1].dump(), "-0.0737964");
  EXPECT_EQ(doc["bone_pairs"][0].dump(), R"({"child":"neck","length":0.26,"parent":"spine"})");
}

TEST(MotionJson, OneFramePerLine) {
  const std::string text = encode_motion_json(sample_motion(SkeletonKind::kTedExpressive, DirRepresentation::kUnit, 7));
  EXPECT_EQ(text.rfind("{\n  \"format\": \"c2g2-motion\",\n  \"format_version\": 1,\n", 0), 0u) << text.substr(0, 80);
  // Braces, 10 one-line fields, the opening and closing lines of the two
  // arrays, one line per bone pair and one per frame.
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2 + 10 + 2 * 2 + 42 + 7);
}

TEST(MotionJson, WrittenFilesMatchTheSchema) {
  for (SkeletonKind kind : kKinds)
    for (DirRepresentation rep : kReps)
      for (bool joints : {false, true}) {
        const json doc = json::parse(encode_motion_json(sample_motion(kind, rep, 3, !joints), {joints, 1.2}));
        EXPECT_EQ(joined(schema_errors(doc)), "") << skeleton_spec(kind).name << " " << representation_name(rep);
        EXPECT_EQ(doc.contains("joints"), joints);
        EXPECT_EQ(doc.contains("joints_real_length_multiplier"), joints && rep == DirRepresentation::kRealLength);
      }
}

TEST(MotionJson, StoredJointsAreTheMotionsJoints) {
  const Motion m = sample_motion(SkeletonKind::kTedExpressive, DirRepresentation::kRealLength, 2, false);
  const json doc = json::parse(encode_motion_json(m, {true, 1.2}));
  const std::vector<float> joints = m.joint_positions(1.2);
  for (int f = 0; f < 2; ++f)
    for (int j = 0; j < 43; ++j)
      for (int k = 0; k < 3; ++k) ASSERT_EQ(doc["joints"][f][j][k].get<float>(), joints[(f * 43 + j) * 3 + k]);
  EXPECT_EQ(doc["joints_real_length_multiplier"].dump(), "1.2");
}

TEST(MotionJson, RejectsBadDocumentsPrecisely) {
  const Motion base = sample_motion(SkeletonKind::kTedExpressive, DirRepresentation::kUnit, 2);
  const json good = json::parse(encode_motion_json(base));
  ASSERT_EQ(joined(schema_errors(good)), "");
  struct Case {
    const char* expect;
    bool schema_catches;  // false: only the reader can tell (cross-field checks)
    std::function<void(json&)> spoil;
  };
  const std::vector<Case> cases = {
      {"a motion file must hold a JSON object", true, [](json& d) { d = json::array({1}); }},
      {"missing field 'dirs'", true, [](json& d) { d.erase("dirs"); }},
      {"missing field 'format'", true, [](json& d) { d.erase("format"); }},
      {"unknown field 'colour'", true, [](json& d) { d["colour"] = "red"; }},
      {"format is 'bvh', expected 'c2g2-motion'", true, [](json& d) { d["format"] = "bvh"; }},
      {"format_version 2 is newer", true, [](json& d) { d["format_version"] = 2; }},
      {"field 'format_version' must be an integer, got string", true, [](json& d) { d["format_version"] = "1"; }},
      {"unknown skeleton 'smplx' (known: ted_gesture, ted_expressive)", true, [](json& d) { d["skeleton"] = "smplx"; }},
      {"field 'fps' must be a number, got string", true, [](json& d) { d["fps"] = "15"; }},
      {"fps -15 is outside", true, [](json& d) { d["fps"] = -15; }},
      {"frames 0 is outside [1, 540000]", true, [](json& d) { d["frames"] = 0; }},
      {"frames 1000000000 is outside", true, [](json& d) { d["frames"] = 1000000000; }},
      {"field 'frames' must be an integer, got number", true, [](json& d) { d["frames"] = 2.5; }},
      {"field 'frames' is too large", true, [](json& d) { d["frames"] = uint64_t(1) << 63; }},
      {"'dirs' has 2 frames, 'frames' says 3", false, [](json& d) { d["frames"] = 3; }},
      {"bones is 9, skeleton ted_expressive has 42", true, [](json& d) { d["bones"] = 9; }},
      {"representation 'model' is neither", true, [](json& d) { d["representation"] = "model"; }},
      {"field 'space' must be a string", true, [](json& d) { d["space"] = 1; }},
      {"coordinate_system", true, [](json& d) { d["coordinate_system"]["z"] = "forward"; }},
      {"bone_pairs[1] is", false, [](json& d) { std::swap(d["bone_pairs"][1], d["bone_pairs"][2]); }},
      {"bone_pairs[0] is", false, [](json& d) { d["bone_pairs"][0]["length"] = 0.3; }},
      {"bone_pairs must be an array of 42 bones", true, [](json& d) { d["bone_pairs"].erase(0); }},
      {"dirs[1] must be an array of 42 vectors, got 41 elements", true, [](json& d) { d["dirs"][1].erase(5); }},
      {"dirs[1][3] must be an array of 3 numbers, got 2 elements", true, [](json& d) { d["dirs"][1][3].erase(0); }},
      {"dirs[0][0][2] must be a number, got string", true, [](json& d) { d["dirs"][0][0][2] = "x"; }},
      {"dirs[0][0][2] must be a number, got null", true, [](json& d) { d["dirs"][0][0][2] = nullptr; }},
      {"dirs[0][4][1] = 1e+39 is outside the float32 range", false, [](json& d) { d["dirs"][0][4][1] = 1e39; }},
      {"'dirs' must be an array of frames, got object", true, [](json& d) { d["dirs"] = json::object(); }},
      {"'joints' has 1 frames", false, [](json& d) { d["joints"] = json::array({d["dirs"][0]}); }},
      {"joints[0] must be an array of 43 vectors, got 42", true, [](json& d) { d["joints"] = d["dirs"]; }},
      {"'joints_real_length_multiplier' belongs only with real-length joints", true,
       [](json& d) { d["joints_real_length_multiplier"] = 1.2; }},
      {"real-length joints need 'joints_real_length_multiplier'", true,
       [](json& d) {
         d["representation"] = "real_length";
         d["joints"] = json::array();
         for (int f = 0; f < 2; ++f) d["joints"].push_back(json::array());
         for (auto& frame : d["joints"])
           for (int j = 0; j < 43; ++j) frame.push_back({0, 0, 0});
       }},
      {"provenance entry 'seed' must be a string, got number", true, [](json& d) { d["provenance"]["seed"] = 1234; }},
      {"provenance must be an object of strings", true, [](json& d) { d["provenance"] = "me"; }},
  };
  for (const Case& c : cases) {
    json doc = good;
    c.spoil(doc);
    expect_parse_error([&] { decode_motion_json(doc.dump(), "bad.json"); }, "bad.json", c.expect);
    if (c.schema_catches) {
      EXPECT_NE(joined(schema_errors(doc)), "") << "schema accepts the case '" << c.expect << "'";
    }
  }
}

TEST(MotionJson, RejectsBadText) {
  const std::string good = encode_motion_json(sample_motion(SkeletonKind::kTedGesture, DirRepresentation::kUnit, 1));
  expect_parse_error([] { decode_motion_json("", "t.json"); }, "t.json", "not valid JSON");
  expect_parse_error([&] { decode_motion_json(good.substr(0, good.size() / 2), "t.json"); }, "t.json",
                     "not valid JSON");
  // Replaces the first number of dirs with `token`.
  auto with_first_value = [&](const std::string& token) {
    std::string text = good;
    const size_t start = text.find("\"dirs\": [\n    [[") + 16;
    return text.replace(start, text.find(',', start) - start, token);
  };
  ASSERT_NO_THROW(decode_motion_json(with_first_value("0.25"), "t.json"));
  expect_parse_error([&] { decode_motion_json(with_first_value("NaN"), "t.json"); }, "t.json", "not valid JSON");
  expect_parse_error([&] { decode_motion_json(with_first_value("1e999"), "t.json"); }, "t.json",
                     "number overflow parsing '1e999'");
  expect_parse_error([&] { decode_motion_json(with_first_value("3.5e38"), "t.json"); }, "t.json",
                     "dirs[0][0][0] = 3.5e+38 is outside the float32 range");
}

TEST(MotionC2m, RoundTripsBitExactly) {
  for (SkeletonKind kind : kKinds)
    for (DirRepresentation rep : kReps) {
      const Motion m = sample_motion(kind, rep, 5);
      const std::string bytes = encode_motion_c2m(m);
      EXPECT_EQ(bytes.size() % 4, 0u);
      expect_same(m, decode_motion_c2m(bytes, "mem.c2m"));
    }
  Motion no_provenance = sample_motion(SkeletonKind::kTedGesture, DirRepresentation::kUnit, 1);
  no_provenance.provenance.clear();
  expect_same(no_provenance, decode_motion_c2m(encode_motion_c2m(no_provenance), "mem.c2m"));
}

TEST(MotionC2m, LayoutIsTheDocumentedOne) {
  Motion m = sample_motion(SkeletonKind::kTedGesture, DirRepresentation::kRealLength, 2);
  m.provenance = {{"a", "b"}};  // {"a":"b"}: 9 bytes, padded to 12
  m.fps = 15;
  m.dirs[0] = 1.0f;
  const std::string b = encode_motion_c2m(m);
  ASSERT_EQ(b.size(), 48 + 12 + 2 * 9 * 12 + 4u);
  EXPECT_EQ(std::memcmp(b.data(), "C2G2MOT\0", 8), 0);
  auto u32 = [&](size_t at) {
    uint32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return v;
  };                       // little-endian host
  EXPECT_EQ(u32(8), 1u);   // version
  EXPECT_EQ(u32(12), 0u);  // ted_gesture
  EXPECT_EQ(u32(16), 1u);  // real_length
  EXPECT_EQ(u32(20), 9u);  // bones
  EXPECT_EQ(u32(24), 2u);  // frames, low word
  EXPECT_EQ(u32(28), 0u);
  EXPECT_EQ(u32(36), 0x402E0000u);  // 15.0 as float64, high word
  EXPECT_EQ(u32(40), 9u);           // provenance bytes
  EXPECT_EQ(u32(44), 0u);           // reserved
  EXPECT_EQ(b.substr(48, 12), std::string("{\"a\":\"b\"}\0\0\0", 12));
  EXPECT_EQ(u32(60), 0x3F800000u);  // dirs[0] = 1.0f
  EXPECT_EQ(u32(b.size() - 4), crc32(b.data(), b.size() - 4));
}

TEST(MotionC2m, Crc32IsTheStandardOne) {
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(crc32("", 0), 0u);
}

TEST(MotionC2m, RejectsEveryTruncationAndTrailingBytes) {
  const std::string bytes = encode_motion_c2m(sample_motion(SkeletonKind::kTedGesture, DirRepresentation::kUnit, 3));
  for (size_t n = 0; n < bytes.size(); ++n)
    expect_parse_error([&] { decode_motion_c2m(bytes.substr(0, n), "cut.c2m"); }, "cut.c2m",
                       n < 52 ? "truncated" : "(truncated)");
  expect_parse_error([&] { decode_motion_c2m(bytes + '\0', "long.c2m"); }, "long.c2m", "(trailing bytes)");
}

TEST(MotionC2m, RejectsCorruptedFields) {
  const std::string good = encode_motion_c2m(sample_motion(SkeletonKind::kTedExpressive, DirRepresentation::kUnit, 2));
  const uint32_t provenance_bytes = [&] {
    uint32_t v;
    std::memcpy(&v, good.data() + 40, 4);
    return v;
  }();
  const size_t payload = (48 + provenance_bytes + 3) / 4 * 4;
  auto patch = [](std::string b, size_t at, const void* v, size_t n) {
    std::memcpy(&b[at], v, n);
    return b;
  };
  auto patch32 = [&](size_t at, uint32_t v) { return patch(good, at, &v, 4); };
  auto patch64 = [&](size_t at, uint64_t v) { return patch(good, at, &v, 8); };
  // Recomputes the checksum, so that the check behind it is reached.
  auto seal = [](std::string b) {
    const uint32_t crc = crc32(b.data(), b.size() - 4);
    std::memcpy(&b[b.size() - 4], &crc, 4);
    return b;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const float fnan = std::numeric_limits<float>::quiet_NaN();
  const float finf = std::numeric_limits<float>::infinity();
  struct Case {
    std::string bytes;
    const char* expect;
  };
  std::string flipped = good;
  flipped[payload + 17] ^= 0x10;
  std::string not_json = good;
  not_json[48] = '[';
  const Case cases[] = {
      {patch(good, 0, "C2G2MOD", 7), "wrong magic"},
      {patch32(8, 2), "format version 2 is newer than this reader"},
      {patch32(8, 0), "format version 0 is not a valid version"},
      {patch32(12, 7), "unknown skeleton id 7"},
      {patch32(16, 2), "unknown representation id 2"},
      {patch32(20, 41), "header says 41 bones, skeleton ted_expressive has 42"},
      {patch32(12, 0), "header says 42 bones, skeleton ted_gesture has 9"},
      {patch64(24, 0), "frame count 0 is outside"},
      {patch64(24, uint64_t(1) << 40), "frame count 1099511627776 is outside"},
      {patch64(24, 3), "header describes"},
      {patch32(40, 0xFFFFFFF0u), "provenance length 4294967280 is more than the limit"},
      {patch32(40, provenance_bytes + 4), "header describes"},
      {patch32(44, 1), "reserved header field is not zero"},
      {flipped, "checksum mismatch"},
      {patch32(good.size() - 4, 0), "checksum mismatch"},
      {seal(patch(good, 32, &nan, 8)), "fps"},
      {seal(patch(good, payload + 8, &fnan, 4)), "frame 0, bone 0, axis z is NaN"},
      {seal(patch(good, payload + 126 * 4 + 12, &finf, 4)), "frame 1, bone 1, axis x is infinite"},
      {seal(not_json), "provenance: not valid JSON"},
  };
  for (const Case& c : cases) expect_parse_error([&] { decode_motion_c2m(c.bytes, "bad.c2m"); }, "bad.c2m", c.expect);

  // Valid JSON of the same length, but not an object of strings.
  Motion small = sample_motion(SkeletonKind::kTedGesture, DirRepresentation::kUnit, 1);
  small.provenance = {{"a", "1"}};  // {"a":"1"}
  const std::string typed = encode_motion_c2m(small);
  expect_parse_error([&] { decode_motion_c2m(seal(patch(typed, 48, "{\"a\":1}  ", 9)), "typed.c2m"); }, "typed.c2m",
                     "provenance entry 'a' must be a string, got number");
  expect_parse_error([&] { decode_motion_c2m(seal(patch(typed, 48, "[\"a\",1]  ", 9)), "typed.c2m"); }, "typed.c2m",
                     "provenance must be an object of strings");
}

TEST(MotionFiles, FormatFollowsTheExtension) {
  EXPECT_EQ(motion_format_for_path("a/b.json"), MotionFileFormat::kJson);
  EXPECT_EQ(motion_format_for_path("CLIP.C2M"), MotionFileFormat::kC2m);
  for (const char* path : {"clip.bvh", "clip", "v1.json/clip", "clip.json.tmp"}) {
    try {
      motion_format_for_path(path);
      ADD_FAILURE() << path << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
      EXPECT_EQ(std::string(e.what()).rfind(std::string(path) + ": unknown motion file extension", 0), 0u) << e.what();
    }
  }
}

TEST(MotionFiles, WriteAndReadBothFormats) {
  const std::string dir = test::temp_dir("motion_io");
  const Motion m = sample_motion(SkeletonKind::kTedExpressive, DirRepresentation::kRealLength, 34, false);
  for (const char* name : {"/clip.json", "/clip.c2m"}) {
    write_motion(dir + name, m, {true, 1.2});
    expect_same(m, read_motion(dir + name));
  }
  EXPECT_LT(fs::file_size(dir + "/clip.c2m"), fs::file_size(dir + "/clip.json"));
  try {
    read_motion(dir + "/absent.c2m");
    FAIL() << "missing file read";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find("absent.c2m"), std::string::npos);
  }
}

TEST(MotionFiles, FailedWritesLeaveNothingBehind) {
  const std::string dir = test::temp_dir("motion_atomic");
  const Motion m = sample_motion(SkeletonKind::kTedGesture, DirRepresentation::kUnit, 2);
  for (const char* name : {"/missing/clip.json", "/missing/clip.c2m"}) {
    try {
      write_motion(dir + name, m);
      FAIL() << "wrote into a missing directory";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kIo);
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(dir + "/missing"));

  // An invalid motion never replaces a good file, and leaves no temporary.
  write_motion(dir + "/clip.c2m", m);
  const std::string before = read_file(dir + "/clip.c2m", 1 << 20);
  Motion broken = m;
  broken.dirs[3] = std::numeric_limits<float>::quiet_NaN();
  try {
    write_motion(dir + "/clip.c2m", broken);
    FAIL() << "NaN written";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("clip.c2m: dirs value at frame 0, bone 1, axis x is NaN"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read_file(dir + "/clip.c2m", 1 << 20), before);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace c2g2
