#include "scene/scene_summary.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace specula {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string vec(const glm::vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.4g, %.4g, %.4g)", double(v.x), double(v.y), double(v.z));
  return buf;
}

const char* light_type(LightType t) {
  switch (t) {
    case LightType::point: return "point";
    case LightType::spot: return "spot";
    case LightType::directional: return "directional";
  }
  return "?";
}

}  // namespace

std::string describe_scene(const Scene& scene) {
  std::ostringstream out;
  uint64_t vertices = 0, mesh_triangles = 0;
  for (const Mesh& m : scene.meshes) {
    vertices += m.positions.size();
    mesh_triangles += m.indices.size() / 3;
  }
  uint64_t mirrored = 0;
  for (const Instance& inst : scene.instances)
    if (glm::determinant(glm::mat3(inst.world)) < 0.0f) ++mirrored;

  out << "triangles: " << triangle_count(scene) << " drawn\n";
  out << "instances: " << scene.instances.size();
  if (mirrored > 0) out << " (" << mirrored << " mirrored: negative determinant)";
  out << "\n";
  out << "meshes: " << scene.meshes.size() << " (" << mesh_triangles << " triangles, " << vertices
      << " vertices)\n";

  out << "cameras: " << scene.cameras.size() << (scene.cameras.empty() ? " (a framing camera is used)" : "")
      << "\n";
  for (size_t i = 0; i < scene.cameras.size(); ++i) {
    const Camera& c = scene.cameras[i];
    out << "  " << i << " \"" << c.name << "\" ";
    if (c.type == Camera::Type::perspective) {
      out << "perspective, yfov " << num(c.yfov) << " rad, aspect "
          << (c.aspect > 0.0f ? num(c.aspect) : std::string("from the image")) << ", znear " << num(c.znear)
          << ", zfar " << (c.zfar > 0.0f ? num(c.zfar) : std::string("infinite"));
    } else {
      out << "orthographic, xmag " << num(c.xmag) << ", ymag " << num(c.ymag) << ", znear " << num(c.znear)
          << ", zfar " << num(c.zfar);
    }
    out << ", at " << vec(glm::vec3(c.world[3])) << "\n";
  }

  out << "lights: " << scene.lights.size() << ", exposure " << num(scene.exposure) << ", ambient "
      << vec(scene.ambient) << "\n";
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& l = scene.lights[i];
    out << "  " << i << " " << light_type(l.type) << ", intensity " << num(l.intensity)
        << (l.type == LightType::directional ? " lux" : " cd") << ", colour " << vec(l.color);
    if (l.type != LightType::directional) out << ", at " << vec(l.position);
    if (l.type != LightType::point) out << ", direction " << vec(l.direction);
    if (l.type == LightType::spot) out << ", cone " << num(l.inner_cone) << ".." << num(l.outer_cone) << " rad";
    if (l.type != LightType::directional)
      out << ", range " << (l.range > 0.0f ? num(l.range) : std::string("infinite"));
    out << "\n";
  }

  out << "materials: " << scene.materials.size() << "\n";
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    out << "  " << i << " \"" << m.name << "\" kd " << vec(m.kd) << ", ks " << vec(m.ks) << ", ka "
        << vec(m.ka) << ", n " << num(m.shininess) << " " << (m.model == ShadingModel::blinn ? "blinn" : "phong");
    if (m.emissive != glm::vec3(0.0f)) out << ", emissive " << vec(m.emissive);
    if (m.double_sided) out << ", double-sided";
    if (m.alpha_mode == AlphaMode::mask) out << ", alpha mask (cutoff " << num(m.alpha_cutoff) << ")";
    if (m.alpha_mode == AlphaMode::blend) out << ", alpha blend (drawn opaque)";
    if (m.alpha < 1.0f) out << ", alpha " << num(m.alpha);
    out << "\n";
  }

  const Bounds b = world_bounds(scene);
  if (b.empty()) {
    out << "bounds: empty\n";
  } else {
    out << "bounds: min " << vec(b.min) << ", max " << vec(b.max) << ", size " << vec(b.max - b.min) << "\n";
  }
  return out.str();
}

}  // namespace specula
