// c2g2 batch end to end: a small dialogue manifest on the shipped model pack
// (models/default) with speech spoken by espeak-ng, two DDIM steps a line.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "io/atomic_file.h"
#include "motion/motion_io.h"
#include "run_command.h"
#include "schema_validation.h"
#include "spoken_speech.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

test::CommandRun run(const std::string& args) { return test::run_command(std::string(C2G2_CLI_PATH) + " " + args); }

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string slurp(const std::string& path) { return read_file(path, 1 << 30); }

// Every regular file below `dir`, name → bytes (the markers' folder included).
std::map<std::string, std::string> files_below(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) files[fs::relative(entry.path(), dir).string()] = slurp(entry.path().string());
  return files;
}

class BatchCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    work_ = new std::string(test::temp_dir("batch_cli"));
    // Two short lines of speech beside the manifests, named relative to them.
    fs::copy_file(test::spoken_wav(test::kShortSentence), *work_ + "/hello.wav");
    fs::copy_file(test::spoken_wav("Over there, behind the old mill."), *work_ + "/there.wav");
  }
  static std::string* work_;

  std::string pack() const { return " --model " + test::default_model_dir(); }
  // A fresh folder under the suite's work folder.
  std::string fresh(const std::string& name) const {
    const std::string dir = *work_ + "/" + name;
    fs::remove_all(dir);
    return dir;
  }
  json summary(const std::string& dir, const std::string& name = "batch_summary.json") const {
    const json s = json::parse(slurp(dir + "/" + name));
    EXPECT_EQ(test::joined(test::schema_errors("batch_summary.schema.json", s)), "");
    return s;
  }
};
std::string* BatchCli::work_ = nullptr;

// Four lines: the mannequin as glTF binary, a line whose speech is missing, a
// unit motion as JSON, the mannequin as BVH.
const char* const kFourLines =
    "speech,character,map,seed,sampler,steps,guidance,out\n"
    "hello.wav,,,1,ddim,2,,hello.glb\n"
    "missing.wav,,,2,ddim,2,,missing.c2m\n"
    "there.wav,,,3,ddim,2,2.5,there.json\n"
    "\"hello.wav\",,,4,ddim,2,,\"hello, again.bvh\"\n";

TEST_F(BatchCli, ABadLineIsReportedTheOthersCompleteAndARerunSkipsThem) {
  write_text(*work_ + "/four.csv", kFourLines);
  const std::string out = fresh("four");
  const std::string cmd = "batch --manifest " + *work_ + "/four.csv --out " + out + pack();
  test::CommandRun r = run(cmd);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("line 2 (missing.c2m) failed: " + *work_ + "/missing.wav"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 of 4 line(s) failed"), std::string::npos) << r.output;
  // The printed table: one row a line.
  EXPECT_NE(r.output.find("failed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("3 done, 0 skipped"), std::string::npos) << r.output;

  json s = summary(out);
  ASSERT_EQ(s["lines"].size(), 4u);
  EXPECT_EQ(s["done"], 3);
  EXPECT_EQ(s["failed"], 1);
  EXPECT_EQ(s["lines"][1]["line"], 2);
  EXPECT_EQ(s["lines"][1]["status"], "failed");
  EXPECT_NE(s["lines"][1]["error"].get<std::string>().find("missing.wav: cannot open"), std::string::npos) << s.dump(2);
  for (const int i : {0, 2, 3}) EXPECT_EQ(s["lines"][i]["status"], "done") << s.dump(2);
  EXPECT_FALSE(fs::exists(out + "/missing.c2m"));
  const Motion there = read_motion(out + "/there.json");
  EXPECT_EQ(there.representation, DirRepresentation::kUnit);
  EXPECT_EQ(there.provenance.at("seed"), "3");
  EXPECT_EQ(there.provenance.at("steps"), "2");
  EXPECT_EQ(slurp(out + "/hello.glb").substr(0, 4), "glTF");
  EXPECT_EQ(slurp(out + "/hello, again.bvh").substr(0, 9), "HIERARCHY");
  // No temporary left beside the outputs.
  for (const auto& [name, bytes] : files_below(out)) EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;

  // Again: the three finished lines are skipped and left as they were.
  const auto before = files_below(out);
  r = run(cmd + " -q");
  EXPECT_NE(r.exit_code, 0) << r.output;
  s = summary(out);
  EXPECT_EQ(s["skipped"], 3);
  EXPECT_EQ(s["done"], 0);
  EXPECT_EQ(s["failed"], 1);
  auto after = files_below(out);
  after.erase("batch_summary.json");
  for (const auto& [name, bytes] : after) EXPECT_EQ(before.at(name), bytes) << name;

  // With the speech in place the last line runs; the others stay skipped.
  fs::copy_file(*work_ + "/there.wav", *work_ + "/missing.wav");
  r = run(cmd + " -q");
  fs::remove(*work_ + "/missing.wav");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(r.output.empty()) << "-q printed: " << r.output;
  s = summary(out);
  EXPECT_EQ(s["skipped"], 3);
  EXPECT_EQ(s["done"], 1);
  EXPECT_EQ(read_motion(out + "/missing.c2m").provenance.at("seed"), "2");
}

TEST_F(BatchCli, AChangedRowOrADamagedOutputRunsAgain) {
  const std::string manifest = *work_ + "/one.json";
  auto write_manifest = [&](int seed) {
    write_text(
        manifest,
        json{{"format", "c2g2-batch-manifest"},
             {"format_version", 1},
             {"lines",
              {{{"speech", "hello.wav"}, {"seed", seed}, {"sampler", "ddim"}, {"steps", 2}, {"out", "line.c2m"}}}}}
            .dump());
    EXPECT_EQ(test::joined(test::schema_errors("batch_manifest.schema.json", json::parse(slurp(manifest)))), "");
  };
  const std::string out = fresh("one");
  const std::string cmd = "batch -q --manifest " + manifest + " --out " + out + pack();
  write_manifest(7);
  ASSERT_EQ(run(cmd).exit_code, 0);
  ASSERT_EQ(run(cmd).exit_code, 0);
  EXPECT_EQ(summary(out)["skipped"], 1);
  write_manifest(8);  // another seed: the old take is stale
  ASSERT_EQ(run(cmd).exit_code, 0);
  EXPECT_EQ(summary(out)["done"], 1);
  EXPECT_EQ(read_motion(out + "/line.c2m").provenance.at("seed"), "8");
  const std::string good = slurp(out + "/line.c2m");
  write_text(out + "/line.c2m", good.substr(0, good.size() / 2));  // a damaged output
  ASSERT_EQ(run(cmd).exit_code, 0);
  EXPECT_EQ(summary(out)["done"], 1);
  EXPECT_EQ(slurp(out + "/line.c2m"), good);
}

// Five lines of unit motion, with fixed seeds.
std::string five_lines() {
  std::string csv = "out,speech,seed,sampler,steps\n";
  for (int i = 0; i < 5; ++i)
    csv += "line" + std::to_string(i) + ".c2m," + (i % 2 ? "there.wav" : "hello.wav") + "," + std::to_string(10 + i) +
           ",ddim,2\n";
  return csv;
}

TEST_F(BatchCli, TwoShardsCoverTheManifestExactlyOnce) {
  write_text(*work_ + "/five.csv", five_lines());
  const std::string out = fresh("shards");
  const std::string cmd = "batch -q --manifest " + *work_ + "/five.csv --out " + out + pack();
  ASSERT_EQ(run(cmd + " --shard 0/2").exit_code, 0);
  ASSERT_EQ(run(cmd + " --shard 1/2").exit_code, 0);
  std::multiset<int64_t> lines;
  for (const char* name : {"batch_summary.shard-0-of-2.json", "batch_summary.shard-1-of-2.json"}) {
    const json s = summary(out, name);
    EXPECT_EQ(s["lines_in_manifest"], 5);
    for (const json& line : s["lines"]) {
      EXPECT_EQ(line["status"], "done");
      lines.insert(line["line"].get<int64_t>());
    }
  }
  EXPECT_EQ(lines, (std::multiset<int64_t>{1, 2, 3, 4, 5}));
  EXPECT_EQ(summary(out, "batch_summary.shard-0-of-2.json")["lines"][1]["line"],
            3);  // line k (from 0) to shard k mod 2
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(fs::exists(out + "/line" + std::to_string(i) + ".c2m")) << i;
  // The shards' lines are finished for the whole manifest too.
  ASSERT_EQ(run(cmd).exit_code, 0);
  EXPECT_EQ(summary(out)["skipped"], 5);
}

TEST_F(BatchCli, TwoWorkersGiveTheSameBitsAsOne) {
  write_text(*work_ + "/five.csv", five_lines());
  const std::string one = fresh("workers1"), two = fresh("workers2");
  const std::string cmd = "batch -q --threads 1 --manifest " + *work_ + "/five.csv" + pack();
  ASSERT_EQ(run(cmd + " --workers 1 --out " + one).exit_code, 0);
  test::CommandRun r = run(cmd + " --workers 2 --out " + two);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(summary(two)["workers"], 2);
  auto a = files_below(one), b = files_below(two);
  a.erase("batch_summary.json");
  b.erase("batch_summary.json");
  ASSERT_EQ(a.size(), 10u);  // five takes, five markers
  EXPECT_EQ(a, b);
}

TEST_F(BatchCli, BadManifestsAreRefusedNamingTheLineAndFieldAndWriteNothing) {
  const std::string header = "speech,seed,sampler,steps,guidance,out\n";
  const std::string deep = "{\"lines\":" + std::string(100, '[') + std::string(100, ']') + "}";
  struct Case {
    const char* name;
    std::string file, text, expected;
  };
  const std::vector<Case> cases = {
      {"missing file", "absent.csv", "", "absent.csv: cannot open"},
      {"empty file", "empty.csv", "", "empty.csv: empty (expected a header row"},
      {"no lines", "header_only.csv", header, "header_only.csv: no lines"},
      {"unknown column", "column.csv", "speech,out,seeds\nhello.wav,a.c2m,1\n", "column.csv:1: unknown column 'seeds'"},
      {"no out column", "no_out.csv", "speech\nhello.wav\n", "no_out.csv:1: the header has no 'out' column"},
      {"bad seed", "seed.csv", header + "hello.wav,1,ddim,2,,a.c2m\nhello.wav,x1,ddim,2,,b.c2m\n",
       "seed.csv:3 (line 2), field 'seed': must be a whole number"},
      {"NaN guidance", "nan.csv", header + "hello.wav,1,ddim,2,nan,a.c2m\n", "nan.csv:2 (line 1), field 'guidance'"},
      {"zero steps", "steps.csv", header + "hello.wav,1,ddim,0,,a.c2m\n",
       "field 'steps': must be a whole number from 1"},
      {"bad sampler", "sampler.csv", header + "hello.wav,1,euler,2,,a.c2m\n", "field 'sampler': must be ddpm or ddim"},
      {"cell count", "cells.csv", header + "hello.wav,1,ddim,2,a.c2m\n",
       "cells.csv:2 (line 1): 5 cells, the header has 6"},
      {"open quote", "quote.csv", header + "\"hello.wav,1,ddim,2,,a.c2m\n",
       "quote.csv:2: a quoted cell is never closed"},
      {"duplicate outputs", "dup.csv", header + "hello.wav,1,ddim,2,,a.c2m\nthere.wav,2,ddim,2,,A.c2m\n",
       "dup.csv:3 (line 2), field 'out': 'A.c2m' is already the output of " + *work_ + "/dup.csv:2 (line 1)"},
      {"out with a folder", "folder.csv", header + "hello.wav,1,ddim,2,,../a.c2m\n",
       "field 'out': must be a file name inside the output folder"},
      {"out of another kind", "kind.csv", header + "hello.wav,1,ddim,2,,a.wav\n",
       "field 'out': must end in .json or .c2m"},
      {"absurd field", "long.csv", header + std::string(5000, 'x') + ".wav,1,ddim,2,,a.c2m\n",
       "long.csv:2: a cell of 5004 bytes, more than 4096"},
      {"character onto a motion", "character.csv", "speech,character,out\nhello.wav,hero.glb,a.c2m\n",
       "field 'character': needs a .glb, .gltf or .bvh 'out'"},
      {"JSON NaN", "nan.json", "{\"lines\":[{\"speech\":\"hello.wav\",\"guidance\":NaN,\"out\":\"a.c2m\"}]}",
       "nan.json: not valid JSON"},
      {"JSON wrong type", "type.json",
       "{\"lines\":[{\"speech\":\"hello.wav\",\"out\":\"a.c2m\"},{\"speech\":7,\"out\":\"b.c2m\"}]}",
       "type.json: lines[1] (line 2), field 'speech': must be a string, got 7"},
      {"JSON negative seed", "negative.json", "{\"lines\":[{\"speech\":\"hello.wav\",\"seed\":-1,\"out\":\"a.c2m\"}]}",
       "field 'seed': must be a whole number from 0"},
      {"JSON unknown field", "field.json", "{\"lines\":[{\"speech\":\"hello.wav\",\"steps\":2,\"output\":\"a.c2m\"}]}",
       "field.json: lines[0] (line 1): unknown field 'output'"},
      {"JSON missing out", "no_out.json", "{\"lines\":[{\"speech\":\"hello.wav\"}]}", "field 'out': is missing"},
      {"JSON deep nesting", "deep.json", deep, "deep.json: JSON nests deeper than 64 levels"},
      {"JSON not an object", "array.json", "[]", "array.json: must be a JSON object with a 'lines' array"},
      {"not a manifest", "lines.txt", "speech,out\n", "lines.txt: a manifest must be a .csv or .json file"},
  };
  for (const Case& c : cases) {
    const std::string manifest = *work_ + "/" + c.file;
    if (c.name != std::string("missing file")) write_text(manifest, c.text);
    const std::string out = fresh("refused");
    test::CommandRun r = run("batch --manifest " + test::shell_quote(manifest) + " --out " + out + pack());
    EXPECT_EQ(r.exit_code, 1) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.name << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.name << ": wrote its output folder";
    if (c.file.size() > 5 && c.file.substr(c.file.size() - 5) == ".json") {
      json doc;
      try {
        doc = json::parse(c.text);
      } catch (const std::exception&) {
        continue;  // not JSON at all
      }
      if (c.name != std::string("JSON deep nesting"))
        EXPECT_FALSE(test::schema_errors("batch_manifest.schema.json", doc).empty())
            << c.name << ": the schema takes it";
    }
  }
  test::CommandRun r = run("batch --manifest " + *work_ + "/five.csv --out " + fresh("refused") + " --shard 2/2");
  EXPECT_NE(r.output.find("--shard expects I/N with 0 <= I < N"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace c2g2
