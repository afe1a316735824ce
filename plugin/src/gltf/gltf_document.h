// A glTF 2.0 asset held as its JSON plus one binary buffer, the form every
// export starts from. Reading normalises the container: a .glb keeps its BIN
// chunk; a .gltf has its buffers (files or data URIs) joined into one and its
// image files moved into that buffer, so the result can be written as a
// self-contained .glb or .gltf wherever the user likes. Image files that do
// not exist stay as URIs and are rewritten relative to the output on write.
// Everything else in the JSON (materials, extensions, extras) is kept as is.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace c2g2 {

struct GltfDocument {
  static constexpr uint64_t kMaxFileBytes = uint64_t(1) << 30;

  nlohmann::ordered_json json;
  std::vector<uint8_t> bin;  // buffer 0; empty when the asset has no buffer data
  std::string source_dir;    // where relative URIs left in `json` point

  // Appends `size` bytes at a 4-byte aligned offset and returns a new
  // bufferView index covering them.
  int add_buffer_view(const void* data, size_t size);
  // A new accessor on a new bufferView; `min`/`max` are written when given.
  int add_float_accessor(const std::vector<float>& values, const char* type, int64_t count,
                         const std::vector<float>& min = {}, const std::vector<float>& max = {});
  // Appends `value` to the top-level array `name` (created if missing) and
  // returns its index.
  int append(const char* name, nlohmann::ordered_json value);

  // Entries of the top-level array `name`; 0 when it is absent.
  size_t count(const char* name) const;
  // Entry `index` of the top-level array `name`. Throws kParse
  // "<where> names <name>[<index>], but there are <count>" when there is no
  // such entry.
  const nlohmann::ordered_json& item(const char* name, int64_t index, const std::string& where) const;
};

// Which files a .gltf's buffer and image URIs may name. By default only files
// inside the character's folder: an absolute URI, or one that climbs out of the
// folder (through `..` or a link), is refused. Device files, pipes, sockets and
// folders are refused always: a URI must name a regular file.
struct GltfReadOptions {
  bool allow_outside_folder = false;  // for trusted assets that share files between folders
};

// Throws kParse naming the file for a container it cannot read (bad GLB
// header or chunks, JSON errors, buffers out of range or missing), and
// kInvalidArgument naming the file and the URI for a URI the options refuse.
GltfDocument read_gltf_document(const std::string& path, const GltfReadOptions& options = {});
GltfDocument decode_glb(const std::string& bytes, const std::string& label);
// A .gltf's JSON text; relative URIs are resolved from `path`'s folder.
GltfDocument decode_gltf_text(const std::string& text, const std::string& path, const GltfReadOptions& options = {});

// .glb or .gltf by extension (case-insensitive; anything else is an error),
// written atomically.
void write_gltf_document(const std::string& path, const GltfDocument& doc);
// The bytes write_gltf_document writes to `path`.
std::string encode_gltf_document(const std::string& path, const GltfDocument& doc);
std::string encode_glb(const GltfDocument& doc, const std::string& output_dir);
std::string encode_gltf_text(const GltfDocument& doc, const std::string& output_dir);

enum class GltfContainer { kGlb, kGltf };
// Throws kInvalidArgument unless `path` ends in .glb or .gltf.
GltfContainer gltf_container_for_path(const std::string& path);

}  // namespace c2g2
