#include "gltf/gltf_document.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "io/atomic_file.h"
#include "gltf/gltf_json_types.h"
#include "io/json_document.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;
constexpr uint32_t kChunkBin = 0x004E4942;

uint32_t read_u32(const std::string& s, size_t at) {
  uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}
void put_u32(std::string& s, uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }

const char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string base64_encode(const uint8_t* data, size_t size) {
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (size_t i = 0; i < size; i += 3) {
    const uint32_t b = uint32_t(data[i]) << 16 | (i + 1 < size ? uint32_t(data[i + 1]) << 8 : 0) |
                       (i + 2 < size ? uint32_t(data[i + 2]) : 0);
    out += kBase64[b >> 18 & 63];
    out += kBase64[b >> 12 & 63];
    out += i + 1 < size ? kBase64[b >> 6 & 63] : '=';
    out += i + 2 < size ? kBase64[b & 63] : '=';
  }
  return out;
}

std::vector<uint8_t> base64_decode(const std::string& text, const std::string& label) {
  std::vector<uint8_t> out;
  uint32_t acc = 0;
  int bits = 0;
  for (char c : text) {
    if (c == '=') break;
    const char* p = std::strchr(kBase64, c);
    if (!p || c == '\0') fail(ErrorCode::kParse, label + ": invalid base64 in a data URI");
    acc = acc << 6 | uint32_t(p - kBase64);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(uint8_t(acc >> bits & 0xFF));
    }
  }
  return out;
}

// URIs in glTF are percent-encoded; file names are not.
std::string percent_decode(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(uint8_t(uri[i + 1])) && std::isxdigit(uint8_t(uri[i + 2]))) {
      out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

std::string percent_encode_path(const std::string& path) {
  static const char hex[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : path) {
    if (std::isalnum(c) || std::strchr("-._~/", c)) {
      out += char(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

bool is_data_uri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

std::vector<uint8_t> data_uri_bytes(const std::string& uri, const std::string& label) {
  const size_t comma = uri.find(',');
  if (comma == std::string::npos || uri.substr(0, comma).find(";base64") == std::string::npos)
    fail(ErrorCode::kParse, label + ": only base64 data URIs are supported");
  return base64_decode(uri.substr(comma + 1), label);
}

const char* image_mime_type(const std::string& file) {
  std::string ext = fs::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".png") return "image/png";
  if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
  if (ext == ".webp") return "image/webp";
  if (ext == ".ktx2") return "image/ktx2";
  return nullptr;
}

ojson parse_json(const std::string& text, const std::string& label) {
  ojson doc = parse_ordered_json_document(text, label);
  if (!doc.is_object()) fail(ErrorCode::kParse, label + ": the glTF JSON is not an object");
  return doc;
}

// Checks every bufferView against the (single) buffer it now refers to.
void check_buffer_views(const GltfDocument& doc, const std::string& label) {
  if (!doc.json.contains("bufferViews")) return;
  for (size_t i = 0; i < doc.json["bufferViews"].size(); ++i) {
    const ojson& v = doc.json["bufferViews"][i];
    const uint64_t offset = v.value("byteOffset", uint64_t(0));
    const uint64_t length = v.value("byteLength", uint64_t(0));
    if (v.value("buffer", -1) != 0 || offset + length > doc.bin.size())
      fail(ErrorCode::kParse, label + ": bufferViews[" + std::to_string(i) + "] lies outside its buffer");
  }
}

void pad_to(std::vector<uint8_t>& bin, size_t alignment) {
  while (bin.size() % alignment) bin.push_back(0);
}

bool lies_inside(const fs::path& file, const fs::path& folder) {
  const fs::path inside = fs::weakly_canonical(file), base = fs::weakly_canonical(folder);
  return std::mismatch(base.begin(), base.end(), inside.begin(), inside.end()).first == base.end();
}

// The file a (non-data) URI names, refused when the options forbid it or when
// it exists and is not a regular file. `where` names the glTF file and entry.
fs::path referenced_file(const std::string& uri, const std::string& where, const std::string& source_dir,
                         const GltfReadOptions& options) {
  const fs::path relative(percent_decode(uri));
  const fs::path file = relative.is_absolute() ? relative : fs::path(source_dir) / relative;
  const std::string named = where + " uri \"" + uri + "\"";
  if (!options.allow_outside_folder && (relative.is_absolute() || !lies_inside(file, source_dir)))
    fail(ErrorCode::kInvalidArgument, named + " points outside the character's folder " + source_dir +
                                          " (only allowed when the caller allows outside URIs)");
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (fs::is_directory(status)) fail(ErrorCode::kInvalidArgument, named + " names a folder, not a file");
  if (fs::exists(status) && !fs::is_regular_file(status))
    fail(ErrorCode::kInvalidArgument, named + " names a device or special file, not a regular file");
  return file;
}

// Joins every buffer of a .gltf into one and moves image files into it.
GltfDocument normalise_gltf(ojson json, const std::string& path, const GltfReadOptions& options) {
  GltfDocument doc;
  doc.source_dir = fs::absolute(fs::path(path)).parent_path().string();
  std::vector<size_t> starts;
  if (json.contains("buffers")) {
    for (size_t i = 0; i < json["buffers"].size(); ++i) {
      const ojson& b = json["buffers"][i];
      const std::string where = path + ": buffers[" + std::to_string(i) + "]";
      if (!b.contains("uri") || !b["uri"].is_string()) fail(ErrorCode::kParse, where + " has no uri string");
      const std::string uri = b["uri"].get<std::string>();
      std::vector<uint8_t> bytes;
      if (is_data_uri(uri)) {
        bytes = data_uri_bytes(uri, where);
      } else {
        const fs::path file = referenced_file(uri, where, doc.source_dir, options);
        if (!fs::exists(file)) fail(ErrorCode::kParse, where + " uri \"" + uri + "\": no such file " + file.string());
        const std::string text = read_file(file.string(), GltfDocument::kMaxFileBytes);
        bytes.assign(text.begin(), text.end());
      }
      if (bytes.size() < b.value("byteLength", uint64_t(0)))
        fail(ErrorCode::kParse, where + " is shorter than its byteLength");
      pad_to(doc.bin, 16);
      starts.push_back(doc.bin.size());
      doc.bin.insert(doc.bin.end(), bytes.begin(), bytes.end());
    }
  }
  if (json.contains("bufferViews")) {
    for (auto& v : json["bufferViews"]) {
      const int buffer = v.value("buffer", -1);
      if (buffer < 0 || size_t(buffer) >= starts.size()) fail(ErrorCode::kParse, path + ": a bufferView names a missing buffer");
      v["buffer"] = 0;
      v["byteOffset"] = v.value("byteOffset", uint64_t(0)) + starts[size_t(buffer)];
    }
  }
  json.erase("buffers");
  doc.json = std::move(json);
  if (!doc.bin.empty()) doc.json["buffers"] = ojson::array({ojson{{"byteLength", doc.bin.size()}}});
  if (doc.json.contains("images")) {
    for (size_t i = 0; i < doc.json["images"].size(); ++i) {
      auto& image = doc.json["images"][i];
      if (!image.contains("uri")) continue;
      if (!image["uri"].is_string()) fail(ErrorCode::kParse, path + ": an image's uri is not a string");
      const std::string uri = image["uri"].get<std::string>();
      std::vector<uint8_t> bytes;
      std::string mime;
      if (is_data_uri(uri)) {
        bytes = data_uri_bytes(uri, path);
        mime = uri.substr(5, uri.find(';') - 5);
      } else {
        const fs::path file = referenced_file(uri, path + ": images[" + std::to_string(i) + "]", doc.source_dir, options);
        const char* type = image_mime_type(file.string());
        if (!type || !fs::is_regular_file(file)) continue;  // stays a URI (see header)
        const std::string text = read_file(file.string(), GltfDocument::kMaxFileBytes);
        bytes.assign(text.begin(), text.end());
        mime = type;
      }
      image.erase("uri");
      image["bufferView"] = doc.add_buffer_view(bytes.data(), bytes.size());
      image["mimeType"] = mime;
    }
  }
  check_buffer_views(doc, path);
  return doc;
}

// The JSON to write: buffer 0 as given, URIs left in it made relative to the
// output directory.
ojson output_json(const GltfDocument& doc, const std::string& output_dir) {
  ojson json = doc.json;
  if (!json.contains("images")) return json;
  for (auto& image : json["images"]) {
    if (!image.contains("uri") || is_data_uri(image["uri"].get<std::string>())) continue;
    const fs::path target = fs::weakly_canonical(fs::path(doc.source_dir) / percent_decode(image["uri"].get<std::string>()));
    image["uri"] = percent_encode_path(fs::relative(target, fs::weakly_canonical(fs::absolute(output_dir))).generic_string());
  }
  return json;
}

std::string output_dir_of(const std::string& path) {
  const fs::path parent = fs::absolute(fs::path(path)).parent_path();
  return parent.string();
}

}  // namespace

int GltfDocument::add_buffer_view(const void* data, size_t size) {
  pad_to(bin, 4);
  const size_t offset = bin.size();
  const auto* bytes = static_cast<const uint8_t*>(data);
  bin.insert(bin.end(), bytes, bytes + size);
  if (!json.contains("buffers") || json["buffers"].empty()) json["buffers"] = ojson::array({ojson::object()});
  json["buffers"][0]["byteLength"] = bin.size();
  return append("bufferViews", ojson{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}});
}

int GltfDocument::add_float_accessor(const std::vector<float>& values, const char* type, int64_t count,
                                     const std::vector<float>& min, const std::vector<float>& max) {
  ojson accessor{{"bufferView", add_buffer_view(values.data(), values.size() * sizeof(float))},
                 {"componentType", 5126},
                 {"count", count},
                 {"type", type}};
  if (!min.empty()) accessor["min"] = min;
  if (!max.empty()) accessor["max"] = max;
  return append("accessors", std::move(accessor));
}

int GltfDocument::append(const char* name, ojson value) {
  if (!json.contains(name)) json[name] = ojson::array();
  json[name].push_back(std::move(value));
  return static_cast<int>(json[name].size() - 1);
}

size_t GltfDocument::count(const char* name) const {
  const auto found = json.find(name);
  return found != json.end() && found->is_array() ? found->size() : 0;
}

const ojson& GltfDocument::item(const char* name, int64_t index, const std::string& where) const {
  if (index < 0 || uint64_t(index) >= count(name))
    fail(ErrorCode::kParse, where + " names " + name + "[" + std::to_string(index) + "], but there are " +
                                std::to_string(count(name)));
  return json[name][size_t(index)];
}

GltfContainer gltf_container_for_path(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".glb") return GltfContainer::kGlb;
  if (ext == ".gltf") return GltfContainer::kGltf;
  fail(ErrorCode::kInvalidArgument, path + ": a glTF file must end in .glb or .gltf");
}

namespace {

GltfDocument decode_glb_container(const std::string& bytes, const std::string& label) {
  if (bytes.size() < 20 || read_u32(bytes, 0) != kGlbMagic) fail(ErrorCode::kParse, label + ": not a GLB file (bad magic)");
  if (read_u32(bytes, 4) != 2) fail(ErrorCode::kParse, label + ": GLB version " + std::to_string(read_u32(bytes, 4)) + " (only 2 is glTF 2.0)");
  if (read_u32(bytes, 8) != bytes.size()) fail(ErrorCode::kParse, label + ": GLB length field does not match the file size");
  GltfDocument doc;
  doc.source_dir = fs::absolute(fs::path(label)).parent_path().string();
  bool have_json = false;
  for (size_t at = 12; at < bytes.size();) {
    if (at + 8 > bytes.size()) fail(ErrorCode::kParse, label + ": truncated GLB chunk header");
    const uint32_t length = read_u32(bytes, at), type = read_u32(bytes, at + 4);
    if (at + 8 + uint64_t(length) > bytes.size()) fail(ErrorCode::kParse, label + ": truncated GLB chunk");
    const std::string chunk = bytes.substr(at + 8, length);
    if (!have_json) {
      if (type != kChunkJson) fail(ErrorCode::kParse, label + ": the first GLB chunk is not JSON");
      doc.json = parse_json(chunk, label);
      have_json = true;
    } else if (type == kChunkBin && doc.bin.empty()) {
      doc.bin.assign(chunk.begin(), chunk.end());
    }
    at += 8 + length;
  }
  if (!have_json) fail(ErrorCode::kParse, label + ": GLB without a JSON chunk");
  if (doc.json.contains("buffers") && doc.json["buffers"].size() > 1)
    fail(ErrorCode::kParse, label + ": GLB files with more than one buffer are not supported");
  if (doc.json.contains("buffers") && !doc.json["buffers"].empty() && doc.json["buffers"][0].contains("uri"))
    fail(ErrorCode::kParse, label + ": GLB whose buffer is an external file is not supported");
  // The BIN chunk may carry up to 3 padding bytes beyond byteLength.
  if (!doc.bin.empty() && doc.json.contains("buffers")) {
    const uint64_t declared = doc.json["buffers"][0].value("byteLength", uint64_t(0));
    if (declared > doc.bin.size()) fail(ErrorCode::kParse, label + ": buffer 0 is longer than the BIN chunk");
    doc.bin.resize(declared);
  }
  check_buffer_views(doc, label);
  return doc;
}

}  // namespace

GltfDocument decode_glb(const std::string& bytes, const std::string& label) {
  return json_types_checked(label, [&] { return decode_glb_container(bytes, label); });
}

GltfDocument decode_gltf_text(const std::string& text, const std::string& path, const GltfReadOptions& options) {
  return json_types_checked(path, [&] { return normalise_gltf(parse_json(text, path), path, options); });
}

GltfDocument read_gltf_document(const std::string& path, const GltfReadOptions& options) {
  const std::string bytes = read_file(path, GltfDocument::kMaxFileBytes);
  if (gltf_container_for_path(path) == GltfContainer::kGlb) return decode_glb(bytes, path);
  return decode_gltf_text(bytes, path, options);
}

std::string encode_glb(const GltfDocument& doc, const std::string& output_dir) {
  std::string json = output_json(doc, output_dir).dump();
  while (json.size() % 4) json += ' ';
  std::string bin(doc.bin.begin(), doc.bin.end());
  while (bin.size() % 4) bin += '\0';
  std::string out;
  put_u32(out, kGlbMagic);
  put_u32(out, 2);
  put_u32(out, uint32_t(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
  put_u32(out, uint32_t(json.size()));
  put_u32(out, kChunkJson);
  out += json;
  if (!bin.empty()) {
    put_u32(out, uint32_t(bin.size()));
    put_u32(out, kChunkBin);
    out += bin;
  }
  return out;
}

std::string encode_gltf_text(const GltfDocument& doc, const std::string& output_dir) {
  ojson json = output_json(doc, output_dir);
  if (!doc.bin.empty())
    json["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64_encode(doc.bin.data(), doc.bin.size());
  return json.dump(1) + "\n";
}

std::string encode_gltf_document(const std::string& path, const GltfDocument& doc) {
  const std::string dir = output_dir_of(path);
  if (gltf_container_for_path(path) == GltfContainer::kGltf) return encode_gltf_text(doc, dir);
  std::string bytes = encode_glb(doc, dir);
  if (bytes.size() > GltfDocument::kMaxFileBytes) fail(ErrorCode::kInvalidArgument, path + ": the glTF would exceed 1 GiB");
  return bytes;
}

void write_gltf_document(const std::string& path, const GltfDocument& doc) {
  write_file_atomic(path, encode_gltf_document(path, doc));
}

}  // namespace c2g2
