// A character as .glb (by its magic) or .gltf text: the container, the
// character loader's skeleton and clips, and the meshes the viewer draws.
// The .gltf's label lies in a folder that does not exist, so relative URIs
// find no file.
#include <cstring>

#include "fuzz_input.h"
#include "gltf/gltf_character.h"
#include "gltf/gltf_hierarchy.h"
#include "gltf/gltf_meshes.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_or_refuse([&] {
    const std::string bytes = c2g2::fuzz::input_bytes(data, size);
    const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const std::string label = glb ? "/nonexistent/fuzz.glb" : "/nonexistent/fuzz.gltf";
    c2g2::GltfDocument doc = glb ? c2g2::decode_glb(bytes, label) : c2g2::decode_gltf_text(bytes, label);
    c2g2::read_gltf_meshes(doc, c2g2::read_gltf_hierarchy(doc, label), label);
    c2g2::load_gltf_character(std::move(doc), label);
  });
  return 0;
}
