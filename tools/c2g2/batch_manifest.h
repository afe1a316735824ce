// The manifest of `c2g2 batch`: one row a dialogue line (speech file,
// character, map, seed, sampler settings, output name), as CSV or JSON
// (assets_schema/batch_manifest.schema.json; docs/batch.md). Everything is
// checked as the manifest is read, before any line runs or anything is
// written; a refusal names the manifest, the line and the field.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "take_output.h"

namespace c2g2::cli {

// Limits on a manifest (docs/input_limits.md).
constexpr uint64_t kMaxBatchManifestBytes = 64ull << 20;
constexpr int64_t kMaxBatchLines = 1000000;
constexpr size_t kMaxBatchFieldBytes = 4096;
constexpr size_t kMaxBatchOutputNameBytes = 255;

struct BatchLine {
  int64_t number = 0;       // 1, 2, ... in manifest order
  std::string where;        // "dialogue.csv:5" or "dialogue.json: lines[3]", for messages
  std::string speech;       // paths relative to the manifest's folder resolved against it
  std::string character;    // empty: the built-in mannequin (character outputs only)
  std::string map_file;     // empty: detected
  std::string out;          // a plain file name inside the output folder
  SamplerSettings sampler;  // seed, sampler, steps, guidance, eta (threads and isa are the command's)
};

// Reads and checks a .csv or .json manifest. Throws kIo (missing, unreadable,
// too large), kParse (syntax, bad field) or kInvalidArgument (duplicate
// outputs, inconsistent fields), naming the manifest, the line and the field.
std::vector<BatchLine> read_batch_manifest(const std::string& path);

}  // namespace c2g2::cli
