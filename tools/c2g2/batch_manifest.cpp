#include "batch_manifest.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "core/error.h"
#include "core/limits.h"
#include "io/atomic_file.h"
#include "io/json_document.h"
#include "pipeline/retarget_job.h"

namespace c2g2::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

enum class Kind { kText, kSeed, kCount, kNumber };
struct Field {
  const char* name;
  Kind kind;
};
constexpr Field kFields[] = {{"speech", Kind::kText},     {"character", Kind::kText}, {"map", Kind::kText},
                             {"seed", Kind::kSeed},       {"sampler", Kind::kText},   {"steps", Kind::kCount},
                             {"guidance", Kind::kNumber}, {"eta", Kind::kNumber},     {"out", Kind::kText}};

const Field* find_field(const std::string& name) {
  for (const Field& f : kFields)
    if (name == f.name) return &f;
  return nullptr;
}

std::string known_fields() {
  std::string names;
  for (const Field& f : kFields) names += std::string(names.empty() ? "" : ", ") + f.name;
  return names;
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

// One row's fields as JSON values (a CSV row's converted by kind), keyed by name.
using Row = std::map<std::string, json>;

class LineChecker {
 public:
  LineChecker(std::string where, fs::path base) : where_(std::move(where)), base_(std::move(base)) {}

  [[noreturn]] void bad(const std::string& field, const std::string& why) const {
    fail(ErrorCode::kParse, where_ + ", field '" + field + "': " + why);
  }

  BatchLine check(const Row& row, int64_t number) const {
    BatchLine line;
    line.number = number;
    line.where = where_;
    line.speech = path(row, "speech", true);
    line.character = path(row, "character", false);
    line.map_file = path(row, "map", false);
    line.out = output_name(row);
    const std::string ext = lower(fs::path(line.character).extension().string());
    if (!line.character.empty() && ext != ".glb" && ext != ".gltf")
      bad("character", "must name a .glb or .gltf file, got '" + text(row, "character") + "'");
    const bool animates = is_retarget_output(line.out);
    if (!animates && !line.character.empty())
      bad("character", "needs a .glb, .gltf or .bvh 'out'; '" + line.out + "' is a motion file");
    if (!animates && !line.map_file.empty())
      bad("map", "needs a .glb, .gltf or .bvh 'out'; '" + line.out + "' is a motion file");
    SamplerSettings& s = line.sampler;
    if (row.count("sampler")) {
      const std::string sampler = text(row, "sampler");
      if (sampler != "ddpm" && sampler != "ddim") bad("sampler", "must be ddpm or ddim, got '" + sampler + "'");
      s.sampler = sampler;
    }
    if (row.count("seed")) {
      const json& v = row.at("seed");
      if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<int64_t>() >= 0))
        bad("seed", "must be a whole number from 0 to 18446744073709551615, got " + v.dump());
      s.seed = v.get<uint64_t>();
    }
    if (row.count("steps")) {
      const json& v = row.at("steps");
      if (!v.is_number_integer() || v.get<int64_t>() < 1 || v.get<int64_t>() > kMaxSamplerSteps)
        bad("steps", "must be a whole number from 1 to " + std::to_string(kMaxSamplerSteps) + ", got " + v.dump());
      s.steps = v.get<int64_t>();
    }
    s.guidance = decimal(row, "guidance", kMaxGuidanceScale);
    s.eta = decimal(row, "eta", kMaxDdimEta);
    return line;
  }

 private:
  const std::string& text(const Row& row, const std::string& field) const {
    const json& v = row.at(field);
    if (!v.is_string()) bad(field, "must be a string, got " + v.dump());
    const std::string& t = v.get_ref<const std::string&>();
    if (t.empty()) bad(field, "is empty");
    if (t.size() > kMaxBatchFieldBytes)
      bad(field, "is " + std::to_string(t.size()) + " bytes long, more than " + std::to_string(kMaxBatchFieldBytes));
    for (const unsigned char c : t)
      if (c < 0x20 || c == 0x7f) bad(field, "holds a control character");
    return t;
  }
  std::string path(const Row& row, const std::string& field, bool required) const {
    if (!row.count(field)) {
      if (required) bad(field, "is missing");
      return {};
    }
    const fs::path p = fs::u8path(text(row, field));
    return (p.is_absolute() ? p : base_ / p).lexically_normal().string();
  }
  std::string output_name(const Row& row) const {
    if (!row.count("out")) bad("out", "is missing");
    const std::string& name = text(row, "out");
    if (name.size() > kMaxBatchOutputNameBytes)
      bad("out", "is " + std::to_string(name.size()) + " bytes long, more than " +
                     std::to_string(kMaxBatchOutputNameBytes) + " (a file name)");
    if (name.find('/') != std::string::npos || name.find('\\') != std::string::npos || name == "." || name == "..")
      bad("out", "must be a file name inside the output folder, without folders; got '" + name + "'");
    if (name[0] == '.') bad("out", "must not start with '.' (hidden names are the batch's own); got '" + name + "'");
    const std::string ext = lower(fs::path(name).extension().string());
    if (ext != ".json" && ext != ".c2m" && ext != ".glb" && ext != ".gltf" && ext != ".bvh")
      bad("out", "must end in .json or .c2m (a motion) or .glb, .gltf or .bvh (a character); got '" + name + "'");
    return name;
  }
  std::optional<double> decimal(const Row& row, const std::string& field, double hi) const {
    if (!row.count(field)) return std::nullopt;
    const json& v = row.at(field);
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0 || v.get<double>() > hi) {
      char range[64];
      std::snprintf(range, sizeof range, "a number from 0 to %g", hi);
      bad(field, std::string("must be ") + range + ", got " + v.dump());
    }
    return v.get<double>();
  }

  std::string where_;
  fs::path base_;
};

// A CSV cell as the JSON value the checks expect: text as a string, numbers
// parsed strictly (a whole cell, finite); what does not parse stays a string,
// so the check reports it.
json csv_value(const Field& field, const std::string& cell) {
  if (field.kind == Kind::kText) return cell;
  if (field.kind == Kind::kSeed || field.kind == Kind::kCount) {
    if (cell.empty() || cell.size() > 20 || cell.find_first_not_of("0123456789") != std::string::npos) return cell;
    errno = 0;
    const unsigned long long x = std::strtoull(cell.c_str(), nullptr, 10);
    if (errno == ERANGE) return cell;
    return static_cast<uint64_t>(x);
  }
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end != cell.c_str() + cell.size() || errno == ERANGE || !std::isfinite(x) ||
      std::isspace(static_cast<unsigned char>(cell[0])))
    return cell;
  return x;
}

struct CsvRecord {
  int64_t file_line = 0;  // where the record starts
  std::vector<std::string> cells;
};

// RFC 4180: comma-separated, "quoted" cells with "" for a quote (and
// commas and line breaks inside), LF or CRLF, an optional UTF-8 BOM. Blank
// lines are skipped.
std::vector<CsvRecord> parse_csv(const std::string& text, const std::string& label) {
  std::vector<CsvRecord> records;
  size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  int64_t file_line = 1;
  while (i < text.size()) {
    CsvRecord record;
    record.file_line = file_line;
    std::string cell;
    bool end_of_record = false;
    while (!end_of_record) {
      if (i < text.size() && text[i] == '"') {
        ++i;
        for (;;) {
          if (i >= text.size())
            fail(ErrorCode::kParse, label + ":" + std::to_string(record.file_line) + ": a quoted cell is never closed");
          if (text[i] == '"') {
            if (i + 1 < text.size() && text[i + 1] == '"') {
              cell += '"';
              i += 2;
              continue;
            }
            ++i;
            break;
          }
          if (text[i] == '\n') ++file_line;
          cell += text[i++];
        }
        if (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r')
          fail(ErrorCode::kParse,
               label + ":" + std::to_string(file_line) + ": text after a quoted cell's closing quote");
      }
      while (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r') {
        if (text[i] == '"')
          fail(ErrorCode::kParse, label + ":" + std::to_string(file_line) +
                                      ": a quote inside an unquoted cell (quote the whole cell and double the quote)");
        cell += text[i++];
      }
      if (cell.size() > kMaxBatchFieldBytes)
        fail(ErrorCode::kParse, label + ":" + std::to_string(record.file_line) + ": a cell of " +
                                    std::to_string(cell.size()) + " bytes, more than " +
                                    std::to_string(kMaxBatchFieldBytes));
      record.cells.push_back(std::move(cell));
      cell.clear();
      if (i < text.size() && text[i] == ',') {
        ++i;
        continue;
      }
      if (i < text.size() && text[i] == '\r') ++i;
      if (i < text.size() && text[i] == '\n') ++i;
      ++file_line;
      end_of_record = true;
    }
    const bool blank = record.cells.size() == 1 && record.cells[0].empty();
    if (!blank) {
      if (static_cast<int64_t>(records.size()) > kMaxBatchLines)
        fail(ErrorCode::kParse, label + ": more than " + std::to_string(kMaxBatchLines) + " lines");
      records.push_back(std::move(record));
    }
  }
  return records;
}

std::string trimmed(const std::string& text) {
  const size_t a = text.find_first_not_of(" \t");
  if (a == std::string::npos) return {};
  return text.substr(a, text.find_last_not_of(" \t") - a + 1);
}

std::vector<BatchLine> read_csv(const std::string& text, const std::string& label, const fs::path& base) {
  const std::vector<CsvRecord> records = parse_csv(text, label);
  if (records.empty()) fail(ErrorCode::kParse, label + ": empty (expected a header row: " + known_fields() + ")");
  std::vector<const Field*> columns;
  for (const std::string& raw : records[0].cells) {
    const std::string name = trimmed(raw);
    const Field* field = find_field(name);
    if (!field)
      fail(ErrorCode::kParse, label + ":1: unknown column '" + name + "' (the columns are " + known_fields() + ")");
    if (std::find(columns.begin(), columns.end(), field) != columns.end())
      fail(ErrorCode::kParse, label + ":1: column '" + name + "' appears twice");
    columns.push_back(field);
  }
  for (const char* required : {"speech", "out"})
    if (std::find(columns.begin(), columns.end(), find_field(required)) == columns.end())
      fail(ErrorCode::kParse, label + ":1: the header has no '" + required + "' column");
  std::vector<BatchLine> lines;
  for (size_t r = 1; r < records.size(); ++r) {
    const CsvRecord& record = records[r];
    const std::string where = label + ":" + std::to_string(record.file_line) + " (line " + std::to_string(r) + ")";
    if (record.cells.size() != columns.size())
      fail(ErrorCode::kParse, where + ": " + std::to_string(record.cells.size()) + " cells, the header has " +
                                  std::to_string(columns.size()));
    Row row;
    for (size_t c = 0; c < columns.size(); ++c)
      if (!record.cells[c].empty()) row[columns[c]->name] = csv_value(*columns[c], record.cells[c]);
    lines.push_back(LineChecker(where, base).check(row, static_cast<int64_t>(r)));
  }
  return lines;
}

std::vector<BatchLine> read_json(const std::string& text, const std::string& label, const fs::path& base) {
  const json doc = parse_json_document(text, label);
  if (!doc.is_object()) fail(ErrorCode::kParse, label + ": must be a JSON object with a 'lines' array");
  for (const auto& [key, value] : doc.items())
    if (key != "format" && key != "format_version" && key != "lines")
      fail(ErrorCode::kParse, label + ": unknown field '" + key + "' (expected format, format_version, lines)");
  if (doc.contains("format") && doc["format"] != "c2g2-batch-manifest")
    fail(ErrorCode::kParse, label + ": field 'format' must be \"c2g2-batch-manifest\", got " + doc["format"].dump());
  if (doc.contains("format_version") && doc["format_version"] != 1)
    fail(ErrorCode::kParse, label + ": field 'format_version' must be 1, got " + doc["format_version"].dump());
  if (!doc.contains("lines") || !doc["lines"].is_array())
    fail(ErrorCode::kParse, label + ": field 'lines' must be an array of objects, one a dialogue line");
  const json& rows = doc["lines"];
  if (static_cast<int64_t>(rows.size()) > kMaxBatchLines)
    fail(ErrorCode::kParse,
         label + ": " + std::to_string(rows.size()) + " lines, more than " + std::to_string(kMaxBatchLines));
  std::vector<BatchLine> lines;
  for (size_t r = 0; r < rows.size(); ++r) {
    const std::string where = label + ": lines[" + std::to_string(r) + "] (line " + std::to_string(r + 1) + ")";
    if (!rows[r].is_object()) fail(ErrorCode::kParse, where + ": must be an object, got " + rows[r].dump());
    Row row;
    for (const auto& [key, value] : rows[r].items()) {
      if (!find_field(key))
        fail(ErrorCode::kParse, where + ": unknown field '" + key + "' (the fields are " + known_fields() + ")");
      row[key] = value;
    }
    lines.push_back(LineChecker(where, base).check(row, static_cast<int64_t>(r + 1)));
  }
  return lines;
}

}  // namespace

std::vector<BatchLine> read_batch_manifest(const std::string& path) {
  const std::string ext = lower(fs::path(path).extension().string());
  if (ext != ".csv" && ext != ".json")
    fail(ErrorCode::kInvalidArgument, path + ": a manifest must be a .csv or .json file");
  const std::string text = read_file(path, kMaxBatchManifestBytes);
  const fs::path base = fs::u8path(path).parent_path();
  std::vector<BatchLine> lines = ext == ".csv" ? read_csv(text, path, base) : read_json(text, path, base);
  if (lines.empty()) fail(ErrorCode::kParse, path + ": no lines");
  // Output names must differ, also in letter case (which some file systems ignore).
  std::unordered_map<std::string, const BatchLine*> outputs;
  for (const BatchLine& line : lines) {
    const auto [it, fresh] = outputs.emplace(lower(line.out), &line);
    if (!fresh)
      fail(ErrorCode::kInvalidArgument,
           line.where + ", field 'out': '" + line.out + "' is already the output of " + it->second->where);
  }
  return lines;
}

}  // namespace c2g2::cli
