#include "render/shader_sources.h"

namespace c2g2::viewer::shader_sources {

// Shading is done in linear colour and encoded to sRGB at the end: the
// render target is a plain RGBA8 texture that ImGui shows as is.
#define C2G2_LIGHTING_GLSL                                                         \
  "uniform vec3 u_key_direction;\n"  /* towards the light, world space */        \
  "uniform vec3 u_fill_direction;\n"                                               \
  "vec3 shade(vec3 albedo, vec3 normal) {\n"                                       \
  "  float key = max(dot(normal, u_key_direction), 0.0);\n"                        \
  "  float fill = max(dot(normal, u_fill_direction), 0.0);\n"                      \
  "  vec3 ambient = mix(vec3(0.10, 0.09, 0.08), vec3(0.22, 0.24, 0.28), normal.y * 0.5 + 0.5);\n" \
  "  return albedo * (ambient + 0.85 * key + 0.25 * fill);\n"                      \
  "}\n"                                                                            \
  "vec3 to_srgb(vec3 linear) { return pow(clamp(linear, 0.0, 1.0), vec3(1.0 / 2.2)); }\n"

const char* const kCharacterVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in uvec4 a_joints;
layout(location = 4) in vec4 a_weights;
uniform mat4 u_view_projection;
uniform mat4 u_model;            // rigid primitives: their node's world matrix
uniform bool u_skinned;
uniform sampler2D u_joint_matrices;  // RGBA32F, one row of 4 texels (columns) per joint
out vec3 v_normal;
out vec2 v_uv;

mat4 joint_matrix(uint joint) {
  int row = int(joint);
  return mat4(texelFetch(u_joint_matrices, ivec2(0, row), 0), texelFetch(u_joint_matrices, ivec2(1, row), 0),
              texelFetch(u_joint_matrices, ivec2(2, row), 0), texelFetch(u_joint_matrices, ivec2(3, row), 0));
}

void main() {
  mat4 model = u_model;
  if (u_skinned) {
    model = a_weights.x * joint_matrix(a_joints.x) + a_weights.y * joint_matrix(a_joints.y) +
            a_weights.z * joint_matrix(a_joints.z) + a_weights.w * joint_matrix(a_joints.w);
  }
  v_normal = transpose(inverse(mat3(model))) * a_normal;
  v_uv = a_uv;
  gl_Position = u_view_projection * model * vec4(a_position, 1.0);
}
)";

const char* const kCharacterFragment = "#version 330 core\n" C2G2_LIGHTING_GLSL R"(
in vec3 v_normal;
in vec2 v_uv;
uniform vec4 u_base_colour;     // linear
uniform bool u_has_texture;
uniform sampler2D u_base_colour_texture;  // sRGB texture: sampled as linear
uniform float u_alpha_cutoff;   // < 0: no mask
out vec4 o_colour;

void main() {
  vec4 base = u_base_colour;
  if (u_has_texture) base *= texture(u_base_colour_texture, v_uv);
  if (base.a < u_alpha_cutoff) discard;
  vec3 normal = normalize(v_normal);
  if (!gl_FrontFacing) normal = -normal;  // double-sided and inside-out faces
  o_colour = vec4(to_srgb(shade(base.rgb, normal)), base.a);
}
)";

const char* const kLitVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_colour;
uniform mat4 u_view_projection;
out vec3 v_normal;
out vec3 v_colour;
void main() {
  v_normal = a_normal;
  v_colour = a_colour;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
)";

const char* const kLitFragment = "#version 330 core\n" C2G2_LIGHTING_GLSL R"(
in vec3 v_normal;
in vec3 v_colour;
out vec4 o_colour;
void main() { o_colour = vec4(to_srgb(shade(v_colour, normalize(v_normal))), 1.0); }
)";

const char* const kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_colour;
uniform mat4 u_view_projection;
out vec4 v_colour;
void main() {
  v_colour = a_colour;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
)";

const char* const kLineFragment = R"(#version 330 core
in vec4 v_colour;  // sRGB, drawn as is
out vec4 o_colour;
void main() { o_colour = v_colour; }
)";

#undef C2G2_LIGHTING_GLSL

}  // namespace c2g2::viewer::shader_sources
