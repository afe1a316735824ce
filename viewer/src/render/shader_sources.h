// GLSL 330 core sources of the renderer's programs.
#ifndef C2G2_VIEWER_RENDER_SHADER_SOURCES_H
#define C2G2_VIEWER_RENDER_SHADER_SOURCES_H

namespace c2g2::viewer::shader_sources {

// Skinned or rigid character meshes with base-colour factor and texture.
// Attributes: 0 position, 1 normal, 2 uv, 3 joints (uvec4), 4 weights.
extern const char* const kCharacterVertex;
extern const char* const kCharacterFragment;

// Lit, vertex-coloured triangles (the stick figure).
// Attributes: 0 position, 1 normal, 2 colour.
extern const char* const kLitVertex;
extern const char* const kLitFragment;

// Unlit coloured lines (the ground grid). Attributes: 0 position, 1 colour.
extern const char* const kLineVertex;
extern const char* const kLineFragment;

}  // namespace c2g2::viewer::shader_sources

#endif  // C2G2_VIEWER_RENDER_SHADER_SOURCES_H
