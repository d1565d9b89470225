#include "tests/support/reference_renderer.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "tests/support/oracle_rasterizer.h"
#include "tests/support/reference_shading.h"
#include "tests/support/reference_texturing.h"

namespace specula::test {
namespace {

struct VisibleSample {
  double depth = -std::numeric_limits<double>::infinity();
  int instance = -1;
  uint32_t triangle = 0;
  bool front_facing = true;
  double weight[3] = {};
};

glm::dvec4 vertex_color(const Mesh& mesh, uint32_t v) {
  return mesh.colors.empty() ? glm::dvec4(1.0) : glm::dvec4(mesh.colors[v]);
}

// Perspective-correct barycentrics of the triangle with clip vertices c at the sample-grid point
// (xs, ys) of a sw x sh grid: lambda with sum lambda_i (x_i - xn w_i) = 0, the same for y, and
// sum lambda_i = 1 (the plane extends past the triangle, so neighbours are defined too).
glm::dvec3 barycentrics_at(const glm::dvec4 c[3], double xs, double ys, int sw, int sh) {
  const double xn = 2.0 * xs / sw - 1.0, yn = 1.0 - 2.0 * ys / sh;
  const glm::dvec3 a(c[0].x - xn * c[0].w, c[1].x - xn * c[1].w, c[2].x - xn * c[2].w);
  const glm::dvec3 b(c[0].y - yn * c[0].w, c[1].y - yn * c[1].w, c[2].y - yn * c[2].w);
  const glm::dvec3 l = glm::cross(a, b);
  const double sum = l.x + l.y + l.z;
  return sum != 0.0 ? l / sum : glm::dvec3(1.0 / 3.0);
}

// uv sets at sample (xs, ys) of triangle `t` with derivatives per output pixel (central
// differences of the exact barycentrics, h = 1/1024 sample).
void reference_uvs(const Mesh& mesh, const std::vector<glm::vec4>& clip, uint32_t t, double xs,
                   double ys, int sw, int sh, int ssaa, ReferenceUv uv[2]) {
  glm::dvec4 c[3];
  uint32_t idx[3];
  for (int k = 0; k < 3; ++k) idx[k] = mesh.indices[t * 3 + k], c[k] = glm::dvec4(clip[idx[k]]);
  const std::vector<glm::vec2>* sets[2] = {&mesh.uvs, &mesh.uvs1};
  const double h = 1.0 / 1024.0;
  for (int s = 0; s < 2; ++s) {
    uv[s] = {};
    if (sets[s]->empty()) continue;
    auto at = [&](double x, double y) {
      const glm::dvec3 l = barycentrics_at(c, x, y, sw, sh);
      glm::dvec2 v(0.0);
      for (int k = 0; k < 3; ++k) v += l[k] * glm::dvec2((*sets[s])[idx[k]]);
      return v;
    };
    uv[s].present = true;
    uv[s].uv = at(xs, ys);
    uv[s].ddx = (at(xs + h, ys) - at(xs - h, ys)) * (ssaa / (2.0 * h));
    uv[s].ddy = (at(xs, ys + h) - at(xs, ys - h)) * (ssaa / (2.0 * h));
  }
}

}  // namespace

ReferenceImage reference_render(const Scene& scene, const FrameOptions& options) {
  validate_frame_options(scene, options);
  const FrameCamera camera = frame_camera(scene, options);
  const int sw = options.width * options.ssaa, sh = options.height * options.ssaa;
  std::vector<VisibleSample> visible(static_cast<size_t>(sw) * sh);

  const OracleOptions oracle{sw, sh, camera.far_plane};
  std::vector<std::vector<glm::vec4>> clips(scene.instances.size());
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    const Mesh& mesh = scene.meshes[inst.mesh];
    const Material& mat = scene.materials[mesh.material];
    const glm::mat4 m = clip_from_object(camera, inst);
    std::vector<glm::vec4>& clip = clips[i];
    for (const glm::vec3& p : mesh.positions) clip.push_back(m * glm::vec4(p, 1.0f));
    raster::DrawInput draw;
    draw.positions = clip;
    draw.indices = mesh.indices;
    draw.cull = mat.double_sided ? raster::CullMode::none : raster::CullMode::back;
    draw.front_ccw = glm::determinant(glm::mat3(inst.world)) >= 0.0f;
    for (const OracleSample& s : oracle_rasterize(draw, oracle)) {
      if (mat.alpha_mode == AlphaMode::mask) {
        double a = 0;  // interpolated vertex alpha
        for (int k = 0; k < 3; ++k) a += s.weight[k] * vertex_color(mesh, mesh.indices[s.triangle * 3 + k]).a;
        if (mat.has_textures()) {
          ReferenceUv uv[2];
          reference_uvs(mesh, clip, s.triangle, s.x + 0.5, s.y + 0.5, sw, sh, options.ssaa, uv);
          a *= mat.alpha;
          if (mat.base_color_texture.used()) a *= reference_sample_slot(scene, mat.base_color_texture, uv).a;
          if (a < mat.alpha_cutoff) continue;
        } else if (mat.alpha * a < mat.alpha_cutoff) {
          continue;
        }
      }
      VisibleSample& v = visible[static_cast<size_t>(s.y) * sw + s.x];
      if (s.depth >= v.depth) {  // the fast path's reversed-Z test: later draws win ties
        v.depth = s.depth;
        v.instance = static_cast<int>(i);
        v.triangle = s.triangle;
        v.front_facing = s.front_facing;
        std::copy(s.weight, s.weight + 3, v.weight);
      }
    }
  }

  ReferenceLighting lighting;
  lighting.lights = scene.lights;
  lighting.ambient = glm::dvec3(scene.ambient);
  lighting.exposure = double(scene.exposure) * options.exposure;
  lighting.eye = glm::dvec3(camera.viewer.position);
  lighting.orthographic = camera.viewer.orthographic;
  lighting.to_viewer = glm::dvec3(camera.viewer.to_viewer);

  ReferenceImage image;
  image.width = options.width;
  image.height = options.height;
  image.linear.assign(static_cast<size_t>(options.width) * options.height * 3, 0.0);
  image.srgb.assign(image.linear.size(), 0.0);
  const double per_sample = 1.0 / (options.ssaa * options.ssaa);
  for (int y = 0; y < sh; ++y) {
    for (int x = 0; x < sw; ++x) {
      const VisibleSample& v = visible[static_cast<size_t>(y) * sw + x];
      glm::dvec3 rgb = glm::dvec3(options.background);
      if (v.instance >= 0) {
        const Instance& inst = scene.instances[v.instance];
        const Mesh& mesh = scene.meshes[inst.mesh];
        const Material& mat = scene.materials[mesh.material];
        const glm::dmat4 world(inst.world);
        const glm::dmat3 normal_matrix = glm::inverseTranspose(glm::dmat3(world));
        ReferenceSurface surface;
        surface.position = glm::dvec3(0.0);
        surface.normal = glm::dvec3(0.0);
        glm::dvec4 color(0.0);
        for (int k = 0; k < 3; ++k) {
          const uint32_t idx = mesh.indices[v.triangle * 3 + k];
          surface.position += v.weight[k] * glm::dvec3(world * glm::dvec4(glm::dvec3(mesh.positions[idx]), 1.0));
          surface.normal += v.weight[k] * (normal_matrix * glm::dvec3(mesh.normals[idx]));
          color += v.weight[k] * vertex_color(mesh, idx);
        }
        surface.color = glm::dvec3(color);
        if (mat.double_sided && !v.front_facing) surface.normal = -surface.normal;
        if (mat.has_textures()) {
          ReferenceUv uv[2];
          reference_uvs(mesh, clips[size_t(v.instance)], v.triangle, x + 0.5, y + 0.5, sw, sh,
                        options.ssaa, uv);
          glm::dvec4 tangent(0.0);
          const double mirror = glm::determinant(glm::dmat3(world)) < 0.0 ? -1.0 : 1.0;
          for (int k = 0; k < 3 && !mesh.tangents.empty(); ++k) {
            const glm::dvec4 t(mesh.tangents[mesh.indices[v.triangle * 3 + k]]);
            tangent += v.weight[k] * glm::dvec4(glm::dmat3(world) * glm::dvec3(t), t.w * mirror);
          }
          const ReferenceTexturedPoint p = reference_textured_point(
              scene, mat, uv, surface.normal, tangent, !mesh.tangents.empty(),
              mesh.colors.empty() ? glm::dvec4(1.0) : color, options.overrides.has_shininess,
              effective_shininess(mat, options.overrides));
          surface.normal = p.normal;
          surface.color = glm::dvec3(1.0);
          rgb = reference_shade(p.material, effective_model(mat, options.overrides), p.n, lighting,
                                surface);
        } else {
          rgb = reference_shade(mat, effective_model(mat, options.overrides),
                                effective_shininess(mat, options.overrides), lighting, surface);
        }
      }
      double* out = &image.linear[(static_cast<size_t>(y / options.ssaa) * options.width + x / options.ssaa) * 3];
      for (int c = 0; c < 3; ++c) out[c] += rgb[c] * per_sample;
    }
  }
  for (size_t i = 0; i < image.linear.size(); ++i) image.srgb[i] = srgb_encode_255(image.linear[i]);
  return image;
}

int max_level_difference(const ReferenceImage& reference, const std::vector<uint8_t>& rgba8) {
  int worst = 0;
  const size_t pixels = static_cast<size_t>(reference.width) * reference.height;
  for (size_t p = 0; p < pixels; ++p)
    for (int c = 0; c < 3; ++c) {
      const int want = static_cast<int>(std::lround(reference.srgb[p * 3 + c]));
      worst = std::max(worst, std::abs(want - static_cast<int>(rgba8[p * 4 + c])));
    }
  return worst;
}

}  // namespace specula::test
