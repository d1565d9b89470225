// The node walk (contract in gltf_nodes.h).
#include "scene/gltf_nodes.h"

#include "scene/gltf_lights.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace specula::gltf {
namespace {

glm::dmat4 local_matrix(const GltfSource& source, int node_index) {
  const tinygltf::Node& node = source.model.nodes[size_t(node_index)];
  const std::string where = "node " + std::to_string(node_index);
  auto check_finite = [&](const std::vector<double>& v, const char* what) {
    for (double x : v)
      if (!std::isfinite(x)) source.fail(where + " has a non-finite " + what);
  };
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) source.fail(where + ": matrix must have 16 numbers");
    check_finite(node.matrix, "matrix");
    return glm::make_mat4(node.matrix.data());  // column-major, as glTF stores it
  }
  glm::dmat4 m(1.0);
  if (!node.translation.empty()) {
    if (node.translation.size() != 3) source.fail(where + ": translation must have 3 numbers");
    check_finite(node.translation, "translation");
    m[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4) source.fail(where + ": rotation must have 4 numbers");
    check_finite(node.rotation, "rotation");
    // glTF stores (x, y, z, w); a slightly non-unit quaternion is normalised.
    glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    const double len = glm::length(q);
    if (!(len > 0.0)) source.fail(where + ": rotation is a zero quaternion");
    m = m * glm::mat4_cast(q / len);
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3) source.fail(where + ": scale must have 3 numbers");
    check_finite(node.scale, "scale");
    m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  }
  return m;
}

void place_mesh(const GltfSource& source, int mesh_index, const glm::dmat4& world,
                GltfPrimitives& primitives, Scene& scene) {
  const tinygltf::Model& model = source.model;
  if (size_t(mesh_index) >= model.meshes.size())
    source.fail("mesh index " + std::to_string(mesh_index) + " is out of range (the file has " +
                std::to_string(model.meshes.size()) + " meshes)");
  const glm::mat4 world_f(world);
  for (size_t p = 0; p < model.meshes[size_t(mesh_index)].primitives.size(); ++p) {
    const int mesh = primitives.scene_mesh(mesh_index, int(p));
    if (mesh >= 0) scene.instances.push_back(Instance{uint32_t(mesh), world_f});
  }
}

Camera placed_camera(const GltfSource& source, int camera_index, const glm::dmat4& world) {
  const tinygltf::Model& model = source.model;
  if (size_t(camera_index) >= model.cameras.size())
    source.fail("camera index " + std::to_string(camera_index) + " is out of range (the file has " +
                std::to_string(model.cameras.size()) + " cameras)");
  const tinygltf::Camera& c = model.cameras[size_t(camera_index)];
  const std::string where = "camera " + std::to_string(camera_index);
  Camera cam;
  cam.name = c.name;
  // Scale does not belong in a view: normalise the basis columns, keep the position.
  glm::dmat4 w = world;
  for (int i = 0; i < 3; ++i) {
    const double len = glm::length(glm::dvec3(w[i]));
    if (!(len > 0.0)) source.fail(where + " is placed by a degenerate (zero-scale) node matrix");
    w[i] /= len;
  }
  cam.world = glm::mat4(w);
  if (c.type == "perspective") {
    const tinygltf::PerspectiveCamera& p = c.perspective;
    if (!(p.yfov > 0.0 && p.yfov < 3.14159)) source.fail(where + ": yfov must be in (0, pi)");
    if (!(p.znear > 0.0 && std::isfinite(p.znear))) source.fail(where + ": znear must be positive");
    if (!(p.zfar == 0.0 || (p.zfar > p.znear && std::isfinite(p.zfar))))
      source.fail(where + ": zfar must be greater than znear");
    if (!(p.aspectRatio >= 0.0 && std::isfinite(p.aspectRatio)))
      source.fail(where + ": aspectRatio must be positive");
    cam.type = Camera::Type::perspective;
    cam.yfov = float(p.yfov);
    cam.aspect = float(p.aspectRatio);
    cam.znear = float(p.znear);
    cam.zfar = float(p.zfar);
  } else if (c.type == "orthographic") {
    const tinygltf::OrthographicCamera& o = c.orthographic;
    if (!(o.xmag != 0.0 && o.ymag != 0.0 && std::isfinite(o.xmag) && std::isfinite(o.ymag)))
      source.fail(where + ": xmag and ymag must be non-zero");
    if (!(o.znear >= 0.0 && o.zfar > o.znear && std::isfinite(o.zfar)))
      source.fail(where + ": orthographic zfar must be greater than znear >= 0");
    cam.type = Camera::Type::orthographic;
    cam.xmag = float(std::abs(o.xmag));
    cam.ymag = float(std::abs(o.ymag));
    cam.znear = float(o.znear);
    cam.zfar = float(o.zfar);
  } else {
    source.fail(where + " has the unknown type \"" + c.type + "\"");
  }
  return cam;
}

}  // namespace

void walk_nodes(const GltfSource& source, const std::vector<int>& roots,
                GltfPrimitives& primitives, Scene& scene) {
  // glTF requires the node graph to be a forest: a node reached twice (a cycle or a shared
  // child) is an error.
  const tinygltf::Model& model = source.model;
  std::vector<bool> visited(model.nodes.size(), false);
  struct Pending {
    int node;
    glm::dmat4 parent;
  };
  std::vector<Pending> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::dmat4(1.0)});
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    if (p.node < 0 || size_t(p.node) >= model.nodes.size())
      source.fail("node index " + std::to_string(p.node) + " is out of range (the file has " +
                  std::to_string(model.nodes.size()) + " nodes)");
    if (visited[size_t(p.node)])
      source.fail("node " + std::to_string(p.node) +
                  " is reached twice: the node hierarchy is not a tree");
    visited[size_t(p.node)] = true;
    const tinygltf::Node& node = model.nodes[size_t(p.node)];
    const glm::dmat4 world = p.parent * local_matrix(source, p.node);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!(std::abs(world[c][r]) <= kMaxCoordinate))
          source.fail("node " + std::to_string(p.node) + ": its world transform has an element beyond " +
                      std::to_string(kMaxCoordinate) + " (huge scale or translation)");
    if (node.mesh >= 0) place_mesh(source, node.mesh, world, primitives, scene);
    if (node.camera >= 0) scene.cameras.push_back(placed_camera(source, node.camera, world));
    const auto light = node.extensions.find("KHR_lights_punctual");
    if (light != node.extensions.end())
      scene.lights.push_back(placed_light(source, p.node, light->second, world));
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
      stack.push_back({*it, world});
  }
}

}  // namespace specula::gltf
