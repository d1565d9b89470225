// The scene specula draws: meshes placed by instances, Phong/Blinn materials, punctual lights,
// cameras. Plain structs that a program fills in code, or that load_gltf() and builtin_scene()
// return. A Scene is only read while it is drawn: several renderers on several threads may draw
// one Scene at once, as long as nothing writes it meanwhile.
//
// Conventions: right-handed world space, metres, +Y up (glTF). Colours are linear RGB. Triangles
// are counter-clockwise seen from their front.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "specula/export.h"
#include "specula/glm_layout.h"
#include "specula/result.h"

namespace specula {

enum class ShadingModel : uint8_t { phong, blinn };

// MASK discards fragments whose alpha is below the cutoff; BLEND is drawn opaque (blending needs
// a pass of its own, which specula does not have).
enum class AlphaMode : uint8_t { opaque, mask, blend };

// How a texture is sampled (glTF sampler).
struct Sampler {
  enum class Wrap : uint8_t { repeat, clamp_to_edge, mirrored_repeat };
  enum class Filter : uint8_t { nearest, linear };
  Wrap wrap_s = Wrap::repeat, wrap_t = Wrap::repeat;
  Filter mag_filter = Filter::linear;
  Filter min_filter = Filter::linear;
  bool mipmaps = true;                          // min filter uses mip levels (trilinear when linear)
  Filter mip_filter = Filter::linear;           // between mip levels (glTF *_MIPMAP_NEAREST/LINEAR)
};

// One mip level below level 0 (Texture::mip_levels).
struct TextureLevel {
  int width = 0, height = 0;
  std::vector<uint16_t> texels;  // width * height * Texture::channels, same format as level 0
};

// A decoded image: width x height texels of `channels` 16-bit linear unorm values each, rows top
// to bottom (sRGB images are decoded to linear at load).
struct Texture {
  std::string name;
  int width = 0, height = 0;
  int channels = 4;                // 1..4
  std::vector<uint16_t> texels;    // width * height * channels
  Sampler sampler;
  // Levels 1, 2, ... down to 1x1 (empty: level 0 only). Level l+1 is max(1, floor(w/2)) x
  // max(1, floor(h/2)) of level l, each texel the area average (in linear values) of the level-l
  // texels under its footprint. load_gltf builds them; build_mipmaps() does it for code-built ones.
  std::vector<TextureLevel> mip_levels;
};

// A material's use of a texture (glTF textureInfo, with KHR_texture_transform).
struct TextureSlot {
  int texture = -1;        // index into Scene::textures; -1: none
  int texcoord = 0;        // 0: Mesh::uvs, 1: Mesh::uvs1
  float scale = 1.0f;      // normal map scale, or occlusion strength
  glm::vec2 offset{0.0f};  // uv' = offset + R(rotation) * (uv_scale * uv)
  float rotation = 0.0f;   // radians, counter-clockwise in uv
  glm::vec2 uv_scale{1.0f};
  bool used() const { return texture >= 0; }
};

// Phong/Blinn parameters (I = Ia·ka + sum_i IP_i (kd·max(N·L_i, 0) + ks·cos^n)). `shininess` is
// the exponent n of the material's own model: a Blinn exponent is about 4x the Phong exponent
// that gives the same highlight size.
struct Material {
  std::string name;
  glm::vec3 ka{0.2f};       // ambient reflectance, multiplies Scene::ambient
  glm::vec3 kd{0.8f};       // diffuse reflectance
  glm::vec3 ks{0.04f};      // specular reflectance
  // The part of ks that the vertex colour multiplies, like kd and ka: the shaded ks is
  // ks + ks_tinted * (colour - 1). glTF: metallic * base (COLOR_0 multiplies the base colour,
  // which a metal reflects specularly), so vertex colours show on metals too.
  glm::vec3 ks_tinted{0.0f};
  float shininess = 32.0f;  // n in [0, 10000]
  ShadingModel model = ShadingModel::blinn;
  glm::vec3 emissive{0.0f};   // linear radiance added to the result
  bool double_sided = false;  // no culling; the normal flips on back faces
  AlphaMode alpha_mode = AlphaMode::opaque;
  float alpha = 1.0f;         // base alpha (glTF baseColorFactor.a)
  float alpha_cutoff = 0.5f;  // AlphaMode::mask: fragments with alpha < cutoff are discarded

  // glTF metallic-roughness factors the fields above were mapped from, and the textures that
  // modulate them per pixel (kept for textured shading; a material built in code may leave them).
  glm::vec4 base_color{1.0f};
  float metallic = 1.0f, roughness = 1.0f;
  TextureSlot base_color_texture, metallic_roughness_texture, normal_texture, occlusion_texture,
      emissive_texture;
  // The range of n that metallic_roughness_texture gives (factor applied; [shininess, shininess]
  // when the material has no such texture), read at load; --cosn auto chooses over it.
  float shininess_min = 0.0f, shininess_max = 0.0f;
  bool has_textures() const {
    return base_color_texture.used() || metallic_roughness_texture.used() ||
           normal_texture.used() || occlusion_texture.used() || emissive_texture.used();
  }
};

// KHR_lights_punctual semantics: point and spot intensity in candela (falloff 1/d^2, with the
// spec's smooth range window when range > 0), directional in lux.
enum class LightType : uint8_t { point, directional, spot };
struct Light {
  LightType type = LightType::point;
  glm::vec3 color{1.0f};     // linear RGB
  float intensity = 1.0f;    // candela (point, spot) or lux (directional)
  glm::vec3 position{0.0f};  // world space (point, spot)
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // world space, unit, the way the light travels
  float range = 0.0f;        // 0: infinite
  float inner_cone = 0.0f;   // radians, spot only
  float outer_cone = 0.7853982f;  // radians, spot only
};

// One triangle list with per-vertex attributes. `normals` has one entry per position; `colors`,
// `uvs`, `uvs1` and `tangents` are empty or have one entry per position.
struct Mesh {
  std::vector<glm::vec3> positions;  // object space
  std::vector<glm::vec3> normals;    // object space, not necessarily unit length
  std::vector<glm::vec4> colors;     // linear RGBA vertex colour (glTF COLOR_0): multiplies kd, ka
  std::vector<glm::vec2> uvs;        // TEXCOORD_0, glTF convention (origin top-left)
  std::vector<glm::vec2> uvs1;       // TEXCOORD_1
  std::vector<glm::vec4> tangents;   // xyz unit tangent, w = +-1 bitangent sign (glTF TANGENT)
  std::vector<uint32_t> indices;     // 3 per triangle, counter-clockwise front faces
  uint32_t material = 0;             // index into Scene::materials
};

// A mesh placed in the world.
struct Instance {
  uint32_t mesh = 0;      // index into Scene::meshes
  glm::mat4 world{1.0f};  // object to world; normals use its inverse-transpose
};

struct Camera {
  enum class Type : uint8_t { perspective, orthographic };
  std::string name;
  Type type = Type::perspective;
  glm::mat4 world{1.0f};  // camera to world; the camera looks down its -Z with +Y up
  float yfov = 0.8f;      // radians, perspective
  float aspect = 0.0f;    // width/height; ignored: the image's aspect is used (square pixels)
  float znear = 0.1f;
  float zfar = 0.0f;      // 0: infinite far plane (perspective only)
  float xmag = 1.0f, ymag = 1.0f;  // orthographic half extents
};

struct Scene {
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Instance> instances;
  std::vector<Light> lights;
  std::vector<Camera> cameras;    // may be empty: the renderer frames the bounding sphere
  std::vector<Texture> textures;  // Material texture slots index this
  glm::vec3 ambient{0.05f};       // Ia, linear RGB
  float exposure = 1.0f;          // multiplies every light's contribution (not ambient, emissive)
};

// ---- loading ------------------------------------------------------------------------------------

struct GltfLoadOptions {
  int scene = -1;  // the glTF scene to load; -1: the file's `scene`, else scene 0
  // Refuse a file that breaks any MUST of the glTF 2.0 specification or its schema (an error
  // naming the rule), instead of loading it with a warning naming the rule.
  bool strict = false;
};

// A scene and what loading it ignored or replaced (one line each: skipped point and line
// primitives, BLEND drawn opaque, the default light rig, ...).
struct LoadedScene {
  Scene scene;
  std::vector<std::string> warnings;
};

// Loads a glTF 2.0 file (.gltf with external or data-URI buffers, or .glb; told by content).
// Errors (unreadable file, invalid JSON or GLB, missing buffers, out-of-range indices, NaN
// positions, unsupported required extensions, a bad scene index) are values whose message starts
// with the file name. Thread-safe: touches no global state.
SPECULA_API Result<LoadedScene> load_gltf(const std::filesystem::path& file,
                                          const GltfLoadOptions& options = {});

// The same from bytes in memory (a .gltf's JSON or a whole .glb). External buffers are resolved
// against `base_folder`; `name` stands for the file name in messages.
SPECULA_API Result<LoadedScene> load_gltf(std::span<const std::byte> bytes, std::string_view name,
                                          const std::filesystem::path& base_folder = {},
                                          const GltfLoadOptions& options = {});

// Builds `texture.mip_levels` from its level 0 by the rule stated at Texture::mip_levels
// (replacing any levels it had). Colour channels are averaged as stored (linear values).
SPECULA_API void build_mipmaps(Texture& texture);

// A built-in scene, by name:
//   default       two rows of six spheres, n = 1, 8, 32, 128, 512, 1000 left to right, Phong on
//                 top, Blinn below, three coloured point lights and ambient, a fixed camera
//   large         about one million triangles: a field of finely tessellated spheres
//   sphere:N[:L]  one UV sphere of about N triangles (N >= 8), Blinn n = 32, L = 1..4 directional
//                 lights (default 4)
// A malformed name is an error value naming it.
SPECULA_API Result<Scene> builtin_scene(std::string_view name);

// The names builtin_scene() takes, one pattern each ("sphere:N[:L]").
SPECULA_API std::vector<std::string> builtin_scene_names();

}  // namespace specula
