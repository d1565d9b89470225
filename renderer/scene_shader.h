// The adapter between the rasterizer's PixelBatch (raster/pixel_batch.h) and the Phong/Blinn
// shader (shading/phong_blinn.h): which varying holds what, the world position rebuilt from w
// under a perspective camera, per-draw material and alpha rules.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "raster/pixel_batch.h"
#include "renderer/cosn_choice.h"
#include "shading/lanes.h"
#include "shading/phong_blinn.h"
#include "shading/shading_light.h"
#include "shading/shading_material.h"
#include "shading/textured_material.h"

namespace specula {

// Varying layout per vertex (floats): world position (orthographic cameras only), world normal,
// then RGBA vertex colour when any mesh of the scene has colours, then, when a material of the
// scene has textures, TEXCOORD_0, TEXCOORD_1 (2 each) and the world tangent (xyz, w sign): at most
// 3 + 3 + 4 + 2 + 2 + 4 = 18 (raster::kMaxVaryings). Under a perspective camera the shader
// rebuilds the world position from the sample and its w (PositionFromW): three varyings fewer to
// set up, fetch and interpolate.
struct VaryingLayout {
  int position = -1;  // first float of the world position; -1: rebuilt from w
  int normal = 0;
  int color = -1;     // first float of RGBA; -1: no colours
  int uv0 = -1, uv1 = -1;  // first float of each uv set; -1: none
  int tangent = -1;   // first float of the world tangent (xyz, w); -1: none
  int count = 3;
};

struct TextureNeeds {
  bool uv0 = false, uv1 = false, tangents = false;
  bool any() const { return uv0 || uv1 || tangents; }
};

inline VaryingLayout varying_layout(bool position_from_w, bool has_colors, TextureNeeds t = {}) {
  VaryingLayout l;
  if (!position_from_w) l.position = 0, l.normal = 3;
  l.count = l.normal + 3;
  if (has_colors) l.color = l.count, l.count += 4;
  if (t.uv0) l.uv0 = l.count, l.count += 2;
  if (t.uv1) l.uv1 = l.count, l.count += 2;
  if (t.tangents) l.tangent = l.count, l.count += 4;
  return l;
}

// Per material, the range of n its pixels can have (Material::shininess units): textured
// materials vary over [shininess_min, shininess_max] read at load, down to 0 with a normal map
// (Toksvig's factor only lowers n); others, and textured ones whose range is one n (no
// metallic-roughness texture, no normal map), are uniform.
inline void textured_shininess_ranges(const Scene& scene, std::vector<ShininessRange>& out) {
  out.assign(scene.materials.size(), ShininessRange{});
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    const Material& mat = scene.materials[m];
    if (!mat.has_textures()) continue;
    out[m].lo = mat.normal_texture.used() ? 0.0f : std::min(mat.shininess_min, mat.shininess_max);
    out[m].hi = std::max(mat.shininess_min, mat.shininess_max);
    out[m].varying = out[m].lo < out[m].hi;
  }
}

// The world position of a sample under a perspective projection, from its sample-grid centre
// (xs, ys) and its clip w:  p = eye + w·(g0 + gx·xs + gy·ys).
// Why: with rows m0, m1, m3 of clip_from_world (xyz parts R, w column t), a world point X has
// x_clip = xn·w, y_clip = yn·w, w_clip = w, i.e. R·X = w·(xn, yn, 1) − t, with the viewport's
// xn = 2·xs/Ws − 1, yn = 1 − 2·ys/Hs (raster/snap.h; Ws, Hs: the sample grid). So
// X = −R⁻¹t + w·R⁻¹(xn, yn, 1): affine in w·xs, w·ys and w. Exact in real arithmetic for the
// point the interpolated position would give (both lie on the sample's ray at the same w); R is
// invertible for any perspective projection (w depends on depth), not for an orthographic one.
struct PositionFromW {
  glm::vec3 eye{0.0f}, g0{0.0f}, gx{0.0f}, gy{0.0f};  // m, m per sample (gx, gy)
};

inline PositionFromW position_from_w(const glm::mat4& clip_from_world, int samples_x,
                                     int samples_y) {
  const glm::dmat4 m(clip_from_world);  // m[column][row]
  glm::dmat3 r;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) r[col][row] = m[col][row == 2 ? 3 : row];
  const glm::dmat3 inv = glm::inverse(r);
  PositionFromW out;
  out.eye = glm::vec3(-(inv * glm::dvec3(m[3][0], m[3][1], m[3][3])));
  out.g0 = glm::vec3(inv * glm::dvec3(-1.0, 1.0, 1.0));
  out.gx = glm::vec3(inv * glm::dvec3(2.0 / samples_x, 0.0, 0.0));
  out.gy = glm::vec3(inv * glm::dvec3(0.0, -2.0 / samples_y, 0.0));
  return out;
}

// What the shader needs per draw (one draw per instance).
struct DrawShading {
  uint32_t material = 0;
  bool flip_back_normals = false;  // double-sided: shade the back face with -N
  bool discard_by_alpha = false;   // MASK with vertex colours or a base colour texture
  float alpha = 1.0f, alpha_cutoff = 0.5f;
  int textured = -1;               // index into SceneShader::textured; -1: uniform material
  bool has_uv0 = false, has_uv1 = false, has_tangents = false;  // the mesh's attributes
};

// The shader type the frame is drawn with (raster/frame.h "Shader type").
class SceneShader {
 public:
  std::vector<ShadingMaterial> materials;
  std::vector<DrawShading> draws;
  std::vector<ShadingLight> lights;
  Viewer viewer;
  VaryingLayout layout;
  PositionFromW from_w;  // when layout.position < 0
  std::vector<TexturedMaterial> textured;  // per material with textures
  std::vector<TextureView> textures;       // the scene's textures
  std::vector<int> textured_of_material;   // index into `textured` per material, -1: none
  std::vector<ShininessRange> shininess_ranges;  // per material, for the cos^n choice

  void uv_lanes(const raster::PixelBatch& b, const DrawShading& d, UvLanes uv[2]) const {
    const int at[2] = {d.has_uv0 ? layout.uv0 : -1, d.has_uv1 ? layout.uv1 : -1};
    for (int k = 0; k < 2; ++k) {
      if (at[k] < 0) continue;
      uv[k] = {b.varying[at[k]], b.varying[at[k] + 1], b.ddx[at[k]], b.ddx[at[k] + 1],
               b.ddy[at[k]], b.ddy[at[k] + 1], true};
    }
  }

  void shade(const raster::PixelBatch& b, F8 rgb[3]) const {
    const DrawShading& d = draws[b.draw];
    SurfaceLanes s;
    if (layout.position < 0) {
      const F8 xs = to_float(b.x) + F8(0.5f), ys = to_float(b.y) + F8(0.5f);
      for (int i = 0; i < 3; ++i) {
        const F8 ray = fma(F8(from_w.gx[i]), xs, fma(F8(from_w.gy[i]), ys, F8(from_w.g0[i])));
        s.position[i] = fma(b.w, ray, F8(from_w.eye[i]));
      }
    } else {
      for (int i = 0; i < 3; ++i) s.position[i] = b.varying[layout.position + i];
    }
    for (int i = 0; i < 3; ++i) s.normal[i] = b.varying[layout.normal + i];
    if (d.flip_back_normals) {
      for (F8& c : s.normal) c = select(b.front_facing, c, -c);
    }
    if (layout.color >= 0) {
      for (int i = 0; i < 3; ++i) s.color[i] = b.varying[layout.color + i];
      s.has_color = true;
    }
    if (d.textured >= 0) {
      const TexturedMaterial& tm = textured[size_t(d.textured)];
      UvLanes uv[2];
      uv_lanes(b, d, uv);
      F8 tangent[4];
      if (d.has_tangents)
        for (int i = 0; i < 4; ++i) tangent[i] = b.varying[layout.tangent + i];
      MaterialLanes m;
      evaluate_textured_material(textures, tm, uv, tangent, d.has_tangents, b.mask, s, m);
      shade_phong_blinn_per_lane(tm.model, tm.cosn, tm.uniform_n ? &tm.uniform : nullptr, m, lights,
                                 viewer, s, rgb);
      return;
    }
    shade_phong_blinn(materials[d.material], lights, viewer, s, rgb);
  }

  M8 discard(const raster::PixelBatch& b) const {
    const DrawShading& d = draws[b.draw];
    if (!d.discard_by_alpha) return M8(false);
    if (d.textured >= 0) {
      UvLanes uv[2];
      uv_lanes(b, d, uv);
      const F8 color_alpha = layout.color >= 0 ? b.varying[layout.color + 3] : F8(1.0f);
      return textured_alpha(textures, textured[size_t(d.textured)], uv, color_alpha, b.mask) <
             F8(d.alpha_cutoff);
    }
    return F8(d.alpha) * b.varying[layout.color + 3] < F8(d.alpha_cutoff);
  }
};

}  // namespace specula
