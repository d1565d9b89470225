// glTF 2.0 import through tinygltf (parsing only; every index and byte range tinygltf hands us is
// validated here before use). Sources: The Khronos Group, "glTF 2.0 Specification", 2021
// (https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html): accessors, sparse accessors,
// primitive modes, default material, GLB layout; "KHR_lights_punctual" extension specification.
// The mapping to the scene model is documented in gltf_import.h.

#include "scene/gltf_import.h"

// Debian's tinygltf is a shared library: TINYGLTF_IMPLEMENTATION must NOT be defined here, and
// the header is used with its default configuration (the one the library was built with).
#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace specula {
namespace {

// glTF 2.0 GLB header: magic "glTF", version 2, total length; chunk headers are (length, type).
constexpr uint32_t kGlbMagic = 0x46546C67;      // "glTF" little-endian
constexpr uint32_t kGlbChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kGlbChunkBin = 0x004E4942;   // "BIN\0"

// An accessor without a bufferView (all zeros, then sparse values) may not claim more elements.
constexpr size_t kMaxUnbackedElements = size_t(1) << 22;

// World-space coordinates (and transform elements) beyond this are refused as "huge": float
// clip-space arithmetic on them would overflow or lose every bit of sub-pixel precision.
constexpr double kMaxCoordinate = 1e15;

// The only extension in extensionsRequired we can honour.
const char* const kSupportedRequired[] = {"KHR_lights_punctual"};

uint32_t read_u32_le(const unsigned char* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

// Images are not decoded (textures are a later issue): tinygltf calls this instead of stb_image.
bool skip_image_decoding(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                         const unsigned char*, int, void*) {
  return true;
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

int component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;  // not allowed in glTF 2.0 (INT and DOUBLE included)
  }
}

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;  // matrices: no attribute we read has them
  }
}

const char* component_name(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    default: return "an invalid component type";
  }
}

// Decodes `count` elements of `components` components each, `stride` bytes apart, into floats.
// Normalized integers map to [0, 1] (unsigned) or [-1, 1] (signed) as the spec says. The caller
// has checked that every byte read lies inside the buffer. memcpy: glTF data need not be aligned
// for the host.
template <class T>
void decode_as_float(const unsigned char* src, size_t stride, size_t count, int components,
                     bool normalized, float* out) {
  for (size_t i = 0; i < count; ++i, src += stride) {
    for (int c = 0; c < components; ++c) {
      T v;
      std::memcpy(&v, src + c * sizeof(T), sizeof(T));
      float f = float(v);
      if constexpr (std::is_integral_v<T>) {
        if (normalized) {
          f = f / float(std::numeric_limits<T>::max());
          if constexpr (std::is_signed_v<T>) f = std::max(f, -1.0f);
        }
      }
      *out++ = f;
    }
  }
}

void decode_floats(int component_type, const unsigned char* src, size_t stride, size_t count,
                   int components, bool normalized, float* out) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      decode_as_float<float>(src, stride, count, components, false, out);
      break;
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      decode_as_float<int8_t>(src, stride, count, components, normalized, out);
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      decode_as_float<uint8_t>(src, stride, count, components, normalized, out);
      break;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      decode_as_float<int16_t>(src, stride, count, components, normalized, out);
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      decode_as_float<uint16_t>(src, stride, count, components, normalized, out);
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      decode_as_float<uint32_t>(src, stride, count, components, normalized, out);
      break;
  }
}

template <class T>
void decode_as_u32(const unsigned char* src, size_t stride, size_t count, uint32_t* out) {
  for (size_t i = 0; i < count; ++i, src += stride) {
    T v;
    std::memcpy(&v, src, sizeof(T));
    out[i] = uint32_t(v);
  }
}

void decode_unsigned(int component_type, const unsigned char* src, size_t stride, size_t count,
                     uint32_t* out) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: decode_as_u32<uint8_t>(src, stride, count, out); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: decode_as_u32<uint16_t>(src, stride, count, out); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: decode_as_u32<uint32_t>(src, stride, count, out); break;
  }
}

// What an attribute accepts: element sizes and component types.
struct AccessorRule {
  const char* what;             // "POSITION", "indices", ... for messages
  int min_components, max_components;
  bool allow_float;
  bool allow_normalized_unsigned;  // normalized u8/u16 (colours, uvs)
  bool indices;                    // unsigned u8/u16/u32, not normalized
};

constexpr AccessorRule kPositionRule{"POSITION", 3, 3, true, false, false};
constexpr AccessorRule kNormalRule{"NORMAL", 3, 3, true, false, false};
constexpr AccessorRule kColorRule{"COLOR_0", 3, 4, true, true, false};
constexpr AccessorRule kTexcoordRule{"TEXCOORD_0", 2, 2, true, true, false};
constexpr AccessorRule kIndexRule{"indices", 1, 1, false, false, true};

// Key of a converted primitive: meshes are converted once per (glTF mesh, primitive).
using PrimitiveKey = std::pair<int, int>;

class Importer {
 public:
  Importer(const std::filesystem::path& file, const tinygltf::Model& model,
           std::vector<std::string>& warnings)
      : file_(file), model_(model), warnings_(warnings) {}

  Scene run(const GltfImportOptions& options);

 private:
  [[noreturn]] void fail(const std::string& problem) const { throw SceneLoadError(file_, problem); }

  int choose_scene(const GltfImportOptions& options) const;
  void visit_nodes(const std::vector<int>& roots);
  glm::dmat4 local_matrix(int node_index) const;
  void place_mesh(int mesh_index, const glm::dmat4& world);
  void place_camera(int camera_index, const glm::dmat4& world);
  void place_light(int node_index, const tinygltf::Value& extension, const glm::dmat4& world);
  // Returns the scene mesh index, or -1 when the primitive is not drawn.
  int convert_primitive(int mesh_index, int primitive_index);
  uint32_t material_index(int gltf_material);
  Material convert_material(const tinygltf::Material& m);
  void choose_exposure();
  void add_default_light_rig();

  // Decodes an accessor into `components` floats per element (normalized when the rule allows);
  // returns the component count the accessor has.
  int read_floats(int accessor_index, const AccessorRule& rule, std::vector<float>& out) const;
  void read_indices(int accessor_index, std::vector<uint32_t>& out) const;
  // Validates an accessor against a rule; returns its component count.
  int check_accessor(int accessor_index, const AccessorRule& rule) const;
  // Bounds-checked pointer to `count` elements of `element_size` bytes, `stride` apart, starting
  // at `offset` in buffer view `view_index`.
  const unsigned char* view_bytes(int view_index, size_t offset, size_t count, size_t element_size,
                                  size_t stride, const std::string& context) const;
  // The validated bytes behind an accessor (nullptr when it has no bufferView or no elements);
  // sets `stride`. Runs before anything is allocated for the accessor.
  const unsigned char* backing_bytes(const tinygltf::Accessor& a, size_t element_size,
                                     const std::string& where, size_t& stride) const;
  // The byte distance between elements in a view (its byteStride, or the element size).
  size_t element_stride(int view_index, size_t element_size, const std::string& context) const;
  template <class Decode>
  void apply_sparse(int accessor_index, size_t element_size, Decode&& write_values) const;

  const std::filesystem::path& file_;
  const tinygltf::Model& model_;
  std::vector<std::string>& warnings_;
  Scene scene_;
  std::map<PrimitiveKey, int> converted_;
  std::map<int, uint32_t> materials_;  // glTF material (-1: default) -> scene material
  int skipped_primitives_ = 0;
  int blend_materials_ = 0;
  int textured_materials_ = 0;
};

int Importer::choose_scene(const GltfImportOptions& options) const {
  const int count = int(model_.scenes.size());
  if (options.scene >= 0) {
    if (options.scene >= count)
      fail("scene " + std::to_string(options.scene) + " does not exist (the file has " +
           std::to_string(count) + " scene" + (count == 1 ? "" : "s") + ")");
    return options.scene;
  }
  if (options.scene != -1) fail("scene index " + std::to_string(options.scene) + " is negative");
  if (model_.defaultScene >= count)
    fail("the file's default scene " + std::to_string(model_.defaultScene) +
         " does not exist (the file has " + std::to_string(count) + " scenes)");
  if (model_.defaultScene >= 0) return model_.defaultScene;
  return count > 0 ? 0 : -1;
}

Scene Importer::run(const GltfImportOptions& options) {
  for (const std::string& ext : model_.extensionsRequired) {
    if (std::find(std::begin(kSupportedRequired), std::end(kSupportedRequired), ext) ==
        std::end(kSupportedRequired))
      fail("requires the unsupported extension " + ext);
  }
  const int scene_index = choose_scene(options);
  if (scene_index >= 0) {
    visit_nodes(model_.scenes[size_t(scene_index)].nodes);
  } else {
    // No scenes at all: draw every root node (a node nobody lists as a child).
    std::vector<bool> is_child(model_.nodes.size(), false);
    for (const tinygltf::Node& n : model_.nodes)
      for (int c : n.children)
        if (c >= 0 && size_t(c) < is_child.size()) is_child[size_t(c)] = true;
    std::vector<int> roots;
    for (size_t i = 0; i < model_.nodes.size(); ++i)
      if (!is_child[i]) roots.push_back(int(i));
    if (!roots.empty()) warnings_.push_back("the file defines no scene: drawing all root nodes");
    visit_nodes(roots);
  }

  if (skipped_primitives_ > 0)
    warnings_.push_back(std::to_string(skipped_primitives_) +
                        " point/line primitive(s) skipped: only triangles, strips and fans are drawn");
  if (blend_materials_ > 0)
    warnings_.push_back(std::to_string(blend_materials_) +
                        " material(s) with alphaMode BLEND drawn opaque");
  if (textured_materials_ > 0)
    warnings_.push_back(std::to_string(textured_materials_) +
                        " material(s) have textures, which are not applied yet: their factors are used");
  const Bounds bounds = world_bounds(scene_);
  if (!bounds.empty()) {
    double largest = 0.0;
    for (int i = 0; i < 3; ++i)
      largest = std::max({largest, std::abs(double(bounds.min[i])), std::abs(double(bounds.max[i]))});
    if (!(largest <= kMaxCoordinate))
      fail("world coordinates reach " + std::to_string(largest) + ", beyond the supported " +
           std::to_string(kMaxCoordinate));
  }
  if (scene_.lights.empty()) {
    add_default_light_rig();
    warnings_.push_back("the file has no lights: added the default light rig (3 directional lights)");
  } else {
    choose_exposure();
  }
  return std::move(scene_);
}

void Importer::visit_nodes(const std::vector<int>& roots) {
  // Depth-first, iterative (a deep hierarchy cannot overflow the stack). glTF requires the node
  // graph to be a forest: a node reached twice (a cycle or a shared child) is an error.
  std::vector<bool> visited(model_.nodes.size(), false);
  struct Pending {
    int node;
    glm::dmat4 parent;
  };
  std::vector<Pending> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::dmat4(1.0)});
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    if (p.node < 0 || size_t(p.node) >= model_.nodes.size())
      fail("node index " + std::to_string(p.node) + " is out of range (the file has " +
           std::to_string(model_.nodes.size()) + " nodes)");
    if (visited[size_t(p.node)])
      fail("node " + std::to_string(p.node) + " is reached twice: the node hierarchy is not a tree");
    visited[size_t(p.node)] = true;
    const tinygltf::Node& node = model_.nodes[size_t(p.node)];
    const glm::dmat4 world = p.parent * local_matrix(p.node);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!(std::abs(world[c][r]) <= kMaxCoordinate))
          fail("node " + std::to_string(p.node) + ": its world transform has an element beyond " +
               std::to_string(kMaxCoordinate) + " (huge scale or translation)");
    if (node.mesh >= 0) place_mesh(node.mesh, world);
    if (node.camera >= 0) place_camera(node.camera, world);
    const auto light = node.extensions.find("KHR_lights_punctual");
    if (light != node.extensions.end()) place_light(p.node, light->second, world);
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
      stack.push_back({*it, world});
  }
}

glm::dmat4 Importer::local_matrix(int node_index) const {
  const tinygltf::Node& node = model_.nodes[size_t(node_index)];
  const std::string where = "node " + std::to_string(node_index);
  auto check_finite = [&](const std::vector<double>& v, const char* what) {
    for (double x : v)
      if (!std::isfinite(x)) fail(where + " has a non-finite " + what);
  };
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) fail(where + ": matrix must have 16 numbers");
    check_finite(node.matrix, "matrix");
    return glm::make_mat4(node.matrix.data());  // column-major, as glTF stores it
  }
  glm::dmat4 m(1.0);
  if (!node.translation.empty()) {
    if (node.translation.size() != 3) fail(where + ": translation must have 3 numbers");
    check_finite(node.translation, "translation");
    m[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4) fail(where + ": rotation must have 4 numbers");
    check_finite(node.rotation, "rotation");
    // glTF stores (x, y, z, w); a slightly non-unit quaternion is normalised.
    glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    const double len = glm::length(q);
    if (!(len > 0.0)) fail(where + ": rotation is a zero quaternion");
    m = m * glm::mat4_cast(q / len);
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3) fail(where + ": scale must have 3 numbers");
    check_finite(node.scale, "scale");
    m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  }
  return m;
}

void Importer::place_mesh(int mesh_index, const glm::dmat4& world) {
  if (size_t(mesh_index) >= model_.meshes.size())
    fail("mesh index " + std::to_string(mesh_index) + " is out of range (the file has " +
         std::to_string(model_.meshes.size()) + " meshes)");
  const glm::mat4 world_f(world);
  for (size_t p = 0; p < model_.meshes[size_t(mesh_index)].primitives.size(); ++p) {
    const int mesh = convert_primitive(mesh_index, int(p));
    if (mesh >= 0) scene_.instances.push_back(Instance{uint32_t(mesh), world_f});
  }
}

void Importer::place_camera(int camera_index, const glm::dmat4& world) {
  if (size_t(camera_index) >= model_.cameras.size())
    fail("camera index " + std::to_string(camera_index) + " is out of range (the file has " +
         std::to_string(model_.cameras.size()) + " cameras)");
  const tinygltf::Camera& c = model_.cameras[size_t(camera_index)];
  const std::string where = "camera " + std::to_string(camera_index);
  Camera cam;
  cam.name = c.name;
  // Scale does not belong in a view: normalise the basis columns, keep the position.
  glm::dmat4 w = world;
  for (int i = 0; i < 3; ++i) {
    const double len = glm::length(glm::dvec3(w[i]));
    if (!(len > 0.0)) fail(where + " is placed by a degenerate (zero-scale) node matrix");
    w[i] /= len;
  }
  cam.world = glm::mat4(w);
  if (c.type == "perspective") {
    const tinygltf::PerspectiveCamera& p = c.perspective;
    if (!(p.yfov > 0.0 && p.yfov < 3.14159)) fail(where + ": yfov must be in (0, pi)");
    if (!(p.znear > 0.0 && std::isfinite(p.znear))) fail(where + ": znear must be positive");
    if (!(p.zfar == 0.0 || (p.zfar > p.znear && std::isfinite(p.zfar))))
      fail(where + ": zfar must be greater than znear");
    if (!(p.aspectRatio >= 0.0 && std::isfinite(p.aspectRatio)))
      fail(where + ": aspectRatio must be positive");
    cam.type = Camera::Type::perspective;
    cam.yfov = float(p.yfov);
    cam.aspect = float(p.aspectRatio);
    cam.znear = float(p.znear);
    cam.zfar = float(p.zfar);
  } else if (c.type == "orthographic") {
    const tinygltf::OrthographicCamera& o = c.orthographic;
    if (!(o.xmag != 0.0 && o.ymag != 0.0 && std::isfinite(o.xmag) && std::isfinite(o.ymag)))
      fail(where + ": xmag and ymag must be non-zero");
    if (!(o.znear >= 0.0 && o.zfar > o.znear && std::isfinite(o.zfar)))
      fail(where + ": orthographic zfar must be greater than znear >= 0");
    cam.type = Camera::Type::orthographic;
    cam.xmag = float(std::abs(o.xmag));
    cam.ymag = float(std::abs(o.ymag));
    cam.znear = float(o.znear);
    cam.zfar = float(o.zfar);
  } else {
    fail(where + " has the unknown type \"" + c.type + "\"");
  }
  scene_.cameras.push_back(cam);
}

void Importer::place_light(int node_index, const tinygltf::Value& extension,
                           const glm::dmat4& world) {
  const std::string where = "node " + std::to_string(node_index);
  if (!extension.IsObject() || !extension.Has("light") || !extension.Get("light").IsNumber())
    fail(where + ": KHR_lights_punctual needs a light index");
  const int index = extension.Get("light").GetNumberAsInt();
  if (index < 0 || size_t(index) >= model_.lights.size())
    fail(where + ": light index " + std::to_string(index) + " is out of range (the file has " +
         std::to_string(model_.lights.size()) + " lights)");
  const tinygltf::Light& l = model_.lights[size_t(index)];
  const std::string lwhere = "light " + std::to_string(index);
  Light light;
  if (l.type == "point") {
    light.type = LightType::point;
  } else if (l.type == "spot") {
    light.type = LightType::spot;
    light.inner_cone = float(l.spot.innerConeAngle);
    light.outer_cone = float(l.spot.outerConeAngle);
    if (!(light.inner_cone >= 0.0f && light.inner_cone < light.outer_cone &&
          light.outer_cone <= 1.5707964f))
      fail(lwhere + ": spot cone angles must satisfy 0 <= inner < outer <= pi/2");
  } else if (l.type == "directional") {
    light.type = LightType::directional;
  } else {
    fail(lwhere + " has the unknown type \"" + l.type + "\"");
  }
  if (!l.color.empty()) {
    if (l.color.size() != 3) fail(lwhere + ": color must have 3 numbers");
    light.color = glm::vec3(float(l.color[0]), float(l.color[1]), float(l.color[2]));
  }
  light.intensity = float(l.intensity);
  light.range = float(l.range);
  if (!(glm::all(glm::greaterThanEqual(light.color, glm::vec3(0.0f))) &&
        std::isfinite(light.color.x + light.color.y + light.color.z)))
    fail(lwhere + ": color must be finite and non-negative");
  if (!(light.intensity >= 0.0f && std::isfinite(light.intensity)))
    fail(lwhere + ": intensity must be finite and non-negative");
  if (!(light.range >= 0.0f && std::isfinite(light.range))) fail(lwhere + ": range must be positive");
  light.position = glm::vec3(world[3]);
  const glm::dvec3 dir = glm::dmat3(world) * glm::dvec3(0.0, 0.0, -1.0);
  if (!(glm::length(dir) > 0.0)) fail(where + " places a light with a degenerate matrix");
  light.direction = glm::vec3(glm::normalize(dir));
  scene_.lights.push_back(light);
}

const unsigned char* Importer::view_bytes(int view_index, size_t offset, size_t count,
                                          size_t element_size, size_t stride,
                                          const std::string& context) const {
  if (view_index < 0 || size_t(view_index) >= model_.bufferViews.size())
    fail(context + ": bufferView " + std::to_string(view_index) + " is out of range (the file has " +
         std::to_string(model_.bufferViews.size()) + ")");
  const tinygltf::BufferView& view = model_.bufferViews[size_t(view_index)];
  const std::string vwhere = "bufferView " + std::to_string(view_index);
  if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size())
    fail(vwhere + ": buffer " + std::to_string(view.buffer) + " is out of range (the file has " +
         std::to_string(model_.buffers.size()) + ")");
  const size_t buffer_size = model_.buffers[size_t(view.buffer)].data.size();
  if (view.byteOffset > buffer_size || view.byteLength > buffer_size - view.byteOffset)
    fail(vwhere + " (offset " + std::to_string(view.byteOffset) + ", length " +
         std::to_string(view.byteLength) + ") runs past the end of buffer " +
         std::to_string(view.buffer) + " (" + std::to_string(buffer_size) + " bytes)");
  if (count == 0) return nullptr;
  // Last byte read: offset + stride * (count - 1) + element_size, computed without overflow.
  const size_t length = view.byteLength;
  bool fits = offset <= length && element_size <= length - offset;
  if (fits && count > 1) {
    const size_t room = length - offset - element_size;
    fits = stride == 0 || (count - 1) <= room / stride;
  }
  if (!fits)
    fail(context + " (" + std::to_string(count) + " elements of " + std::to_string(element_size) +
         " bytes, stride " + std::to_string(stride) + ", offset " + std::to_string(offset) +
         ") reads past the end of " + vwhere + " (" + std::to_string(length) + " bytes)");
  return model_.buffers[size_t(view.buffer)].data.data() + view.byteOffset + offset;
}

size_t Importer::element_stride(int view_index, size_t element_size, const std::string& context) const {
  if (view_index < 0 || size_t(view_index) >= model_.bufferViews.size())
    fail(context + ": bufferView " + std::to_string(view_index) + " is out of range (the file has " +
         std::to_string(model_.bufferViews.size()) + ")");
  const size_t view_stride = model_.bufferViews[size_t(view_index)].byteStride;
  const size_t stride = view_stride != 0 ? view_stride : element_size;  // 0: tightly packed
  if (stride < element_size)
    fail(context + ": byteStride " + std::to_string(stride) + " of bufferView " +
         std::to_string(view_index) + " is smaller than its element (" + std::to_string(element_size) +
         " bytes)");
  return stride;
}

int Importer::check_accessor(int accessor_index, const AccessorRule& rule) const {
  if (accessor_index < 0 || size_t(accessor_index) >= model_.accessors.size())
    fail(std::string(rule.what) + ": accessor " + std::to_string(accessor_index) +
         " is out of range (the file has " + std::to_string(model_.accessors.size()) + ")");
  const tinygltf::Accessor& a = model_.accessors[size_t(accessor_index)];
  const std::string where = "accessor " + std::to_string(accessor_index) + " (" + rule.what + ")";
  const int components = component_count(a.type);
  if (components < rule.min_components || components > rule.max_components)
    fail(where + " has the wrong type: " + std::to_string(rule.min_components) +
         (rule.max_components != rule.min_components
              ? " to " + std::to_string(rule.max_components)
              : std::string()) +
         " components expected");
  const int ct = a.componentType;
  const bool is_float = ct == TINYGLTF_COMPONENT_TYPE_FLOAT;
  const bool is_norm_unsigned = a.normalized && (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                                 ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const bool is_index = !a.normalized && (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                          ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                                          ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  if (!((rule.allow_float && is_float) || (rule.allow_normalized_unsigned && is_norm_unsigned) ||
        (rule.indices && is_index)))
    fail(where + " has the component type " + component_name(ct) +
         (a.normalized ? " (normalized)" : "") + ", which glTF does not allow here");
  if (a.count > (size_t(1) << 31)) fail(where + " has an unreasonable count " + std::to_string(a.count));
  return components;
}

// Sparse substitution (glTF 2.0 §3.6.2.3): `count` (index, value) pairs overwrite elements.
// `write_values(dst_index, src_bytes)` decodes one tightly packed value element.
template <class Decode>
void Importer::apply_sparse(int accessor_index, size_t element_size, Decode&& write_values) const {
  const tinygltf::Accessor& a = model_.accessors[size_t(accessor_index)];
  if (!a.sparse.isSparse) return;
  const std::string where = "accessor " + std::to_string(accessor_index) + " sparse";
  const int n = a.sparse.count;
  if (n < 1 || size_t(n) > a.count)
    fail(where + " count " + std::to_string(n) + " must be in [1, " + std::to_string(a.count) + "]");
  const int ict = a.sparse.indices.componentType;
  if (ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    fail(where + " indices have the component type " + component_name(ict));
  if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0)
    fail(where + " has a negative byteOffset");
  const size_t isize = size_t(component_size(ict));
  const unsigned char* ibytes = view_bytes(a.sparse.indices.bufferView,
                                           size_t(a.sparse.indices.byteOffset), size_t(n), isize,
                                           isize, where + " indices");
  const unsigned char* vbytes = view_bytes(a.sparse.values.bufferView,
                                           size_t(a.sparse.values.byteOffset), size_t(n),
                                           element_size, element_size, where + " values");
  std::vector<uint32_t> indices(static_cast<size_t>(n));
  decode_unsigned(ict, ibytes, isize, size_t(n), indices.data());
  for (size_t i = 0; i < size_t(n); ++i) {
    if (indices[i] >= a.count)
      fail(where + " index " + std::to_string(indices[i]) + " is beyond the accessor's " +
           std::to_string(a.count) + " elements");
    write_values(indices[i], vbytes + i * element_size);
  }
}

const unsigned char* Importer::backing_bytes(const tinygltf::Accessor& a, size_t element_size,
                                            const std::string& where, size_t& stride) const {
  if (a.bufferView < -1) fail(where + ": bufferView " + std::to_string(a.bufferView) + " is out of range");
  if (a.bufferView == -1) {
    // Zeros (plus sparse values): nothing in the file bounds the count, so a limit does.
    if (a.count > kMaxUnbackedElements)
      fail(where + " has no bufferView and " + std::to_string(a.count) + " elements (more than " +
           std::to_string(kMaxUnbackedElements) + ")");
    return nullptr;
  }
  if (a.count == 0) return nullptr;
  stride = element_stride(a.bufferView, element_size, where);
  return view_bytes(a.bufferView, a.byteOffset, a.count, element_size, stride, where);
}

int Importer::read_floats(int accessor_index, const AccessorRule& rule, std::vector<float>& out) const {
  const int components = check_accessor(accessor_index, rule);
  const tinygltf::Accessor& a = model_.accessors[size_t(accessor_index)];
  const std::string where = "accessor " + std::to_string(accessor_index) + " (" + rule.what + ")";
  const size_t element_size = size_t(component_size(a.componentType)) * size_t(components);
  size_t stride = 0;
  const unsigned char* src = backing_bytes(a, element_size, where, stride);  // before allocating
  out.assign(a.count * size_t(components), 0.0f);  // no bufferView: zeros (then sparse)
  if (src) decode_floats(a.componentType, src, stride, a.count, components, a.normalized, out.data());
  apply_sparse(accessor_index, element_size, [&](uint32_t dst, const unsigned char* src) {
    decode_floats(a.componentType, src, element_size, 1, components, a.normalized,
                  out.data() + size_t(dst) * size_t(components));
  });
  for (size_t i = 0; i < out.size(); ++i)
    if (!std::isfinite(out[i]))
      fail(where + " has a NaN or infinite value at element " + std::to_string(i / size_t(components)));
  return components;
}

void Importer::read_indices(int accessor_index, std::vector<uint32_t>& out) const {
  check_accessor(accessor_index, kIndexRule);
  const tinygltf::Accessor& a = model_.accessors[size_t(accessor_index)];
  const std::string where = "accessor " + std::to_string(accessor_index) + " (indices)";
  const size_t element_size = size_t(component_size(a.componentType));
  size_t stride = 0;
  const unsigned char* src = backing_bytes(a, element_size, where, stride);  // before allocating
  out.assign(a.count, 0u);
  if (src) decode_unsigned(a.componentType, src, stride, a.count, out.data());
  apply_sparse(accessor_index, element_size, [&](uint32_t dst, const unsigned char* src) {
    decode_unsigned(a.componentType, src, element_size, 1, out.data() + dst);
  });
}

int Importer::convert_primitive(int mesh_index, int primitive_index) {
  const PrimitiveKey key{mesh_index, primitive_index};
  if (const auto it = converted_.find(key); it != converted_.end()) return it->second;
  int& result = converted_[key];
  result = -1;

  const tinygltf::Primitive& prim = model_.meshes[size_t(mesh_index)].primitives[size_t(primitive_index)];
  const std::string where = "mesh " + std::to_string(mesh_index) + " primitive " +
                            std::to_string(primitive_index);
  const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  if (mode <= TINYGLTF_MODE_LINE_STRIP) {
    ++skipped_primitives_;
    return -1;
  }
  if (mode > TINYGLTF_MODE_TRIANGLE_FAN) fail(where + " has the unknown mode " + std::to_string(mode));
  const auto position = prim.attributes.find("POSITION");
  if (position == prim.attributes.end()) {
    warnings_.push_back(where + " has no POSITION: skipped");
    return -1;
  }

  std::vector<float> positions, normals, colors, uvs;
  read_floats(position->second, kPositionRule, positions);
  const size_t vertex_count = positions.size() / 3;
  auto read_matching = [&](const char* name, const AccessorRule& rule, std::vector<float>& out) {
    const auto it = prim.attributes.find(name);
    if (it == prim.attributes.end()) return 0;
    const int components = read_floats(it->second, rule, out);
    if (out.size() / size_t(components) != vertex_count)
      fail(where + ": " + name + " has " + std::to_string(out.size() / size_t(components)) +
           " elements but POSITION has " + std::to_string(vertex_count));
    return components;
  };
  read_matching("NORMAL", kNormalRule, normals);
  const int color_components = read_matching("COLOR_0", kColorRule, colors);
  read_matching("TEXCOORD_0", kTexcoordRule, uvs);

  // Vertex indices in drawing order, then as a triangle list.
  std::vector<uint32_t> order;
  if (prim.indices >= 0) {
    read_indices(prim.indices, order);
    for (size_t i = 0; i < order.size(); ++i)
      if (order[i] >= vertex_count)
        fail(where + ": index " + std::to_string(order[i]) + " (at position " + std::to_string(i) +
             ") is beyond the " + std::to_string(vertex_count) + " vertices");
  } else {
    order.resize(vertex_count);
    for (size_t i = 0; i < vertex_count; ++i) order[i] = uint32_t(i);
  }
  std::vector<uint32_t> triangles;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    triangles = std::move(order);
    triangles.resize(triangles.size() / 3 * 3);
  } else if (order.size() >= 3) {
    const size_t n = order.size() - 2;
    triangles.reserve(n * 3);
    for (size_t i = 0; i < n; ++i) {
      if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        const size_t odd = i % 2;
        triangles.insert(triangles.end(), {order[i], order[i + 1 + odd], order[i + 2 - odd]});
      } else {
        triangles.insert(triangles.end(), {order[i + 1], order[i + 2], order[0]});
      }
    }
  }

  Mesh mesh;
  mesh.material = material_index(prim.material);
  auto vec3_at = [](const std::vector<float>& v, size_t i) {
    return glm::vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  };
  auto color_at = [&](size_t i) {
    const float* c = colors.data() + size_t(color_components) * i;
    return glm::vec4(c[0], c[1], c[2], color_components == 4 ? c[3] : 1.0f);
  };
  if (!normals.empty()) {
    mesh.positions.resize(vertex_count);
    mesh.normals.resize(vertex_count);
    for (size_t i = 0; i < vertex_count; ++i) {
      mesh.positions[i] = vec3_at(positions, i);
      mesh.normals[i] = vec3_at(normals, i);
    }
    if (!colors.empty()) {
      mesh.colors.resize(vertex_count);
      for (size_t i = 0; i < vertex_count; ++i) mesh.colors[i] = color_at(i);
    }
    if (!uvs.empty()) {
      mesh.uvs.resize(vertex_count);
      for (size_t i = 0; i < vertex_count; ++i) mesh.uvs[i] = glm::vec2(uvs[2 * i], uvs[2 * i + 1]);
    }
    mesh.indices = std::move(triangles);
  } else {
    // Flat normals (glTF 2.0 §3.7.2.1): de-index so each triangle has its own three vertices.
    const size_t n = triangles.size();
    mesh.positions.resize(n);
    mesh.normals.resize(n);
    mesh.indices.resize(n);
    if (!colors.empty()) mesh.colors.resize(n);
    if (!uvs.empty()) mesh.uvs.resize(n);
    for (size_t t = 0; t < n; t += 3) {
      const glm::vec3 a = vec3_at(positions, triangles[t]);
      const glm::vec3 b = vec3_at(positions, triangles[t + 1]);
      const glm::vec3 c = vec3_at(positions, triangles[t + 2]);
      const glm::vec3 cross = glm::cross(b - a, c - a);
      const float len = glm::length(cross);
      const glm::vec3 normal = len > 0.0f ? cross / len : glm::vec3(0.0f);  // degenerate: zero
      for (size_t k = 0; k < 3; ++k) {
        const uint32_t v = triangles[t + k];
        mesh.positions[t + k] = vec3_at(positions, v);
        mesh.normals[t + k] = normal;
        mesh.indices[t + k] = uint32_t(t + k);
        if (!colors.empty()) mesh.colors[t + k] = color_at(v);
        if (!uvs.empty()) mesh.uvs[t + k] = glm::vec2(uvs[2 * v], uvs[2 * v + 1]);
      }
    }
  }
  result = int(scene_.meshes.size());
  scene_.meshes.push_back(std::move(mesh));
  return result;
}

uint32_t Importer::material_index(int gltf_material) {
  if (gltf_material < -1 || gltf_material >= int(model_.materials.size()))
    fail("material index " + std::to_string(gltf_material) + " is out of range (the file has " +
         std::to_string(model_.materials.size()) + " materials)");
  if (const auto it = materials_.find(gltf_material); it != materials_.end()) return it->second;
  Material m;
  if (gltf_material >= 0) {
    m = convert_material(model_.materials[size_t(gltf_material)]);
  } else {
    m = convert_material(tinygltf::Material());  // tinygltf's defaults are the spec's
    m.name = "glTF default material";
  }
  const uint32_t index = uint32_t(scene_.materials.size());
  scene_.materials.push_back(m);
  materials_[gltf_material] = index;
  return index;
}

Material Importer::convert_material(const tinygltf::Material& g) {
  const std::string where = "material \"" + g.name + "\"";
  const tinygltf::PbrMetallicRoughness& pbr = g.pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() != 4) fail(where + ": baseColorFactor must have 4 numbers");
  for (double v : pbr.baseColorFactor)
    if (!std::isfinite(v)) fail(where + ": baseColorFactor is not finite");
  if (!std::isfinite(pbr.metallicFactor) || !std::isfinite(pbr.roughnessFactor))
    fail(where + ": metallicFactor and roughnessFactor must be finite");
  const glm::dvec3 base = glm::clamp(
      glm::dvec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]), 0.0, 1.0);
  const double metallic = std::clamp(pbr.metallicFactor, 0.0, 1.0);
  const double roughness = std::clamp(pbr.roughnessFactor, 0.0, 1.0);

  Material m;
  m.name = g.name;
  m.model = ShadingModel::blinn;
  m.kd = glm::vec3(base * (1.0 - metallic));
  m.ks = glm::vec3(glm::mix(glm::dvec3(0.04), base, metallic));
  m.ks_tinted = glm::vec3(base * metallic);  // COLOR_0 tints the base colour, metals' ks too
  m.ka = glm::min(m.kd + m.ks, glm::vec3(1.0f));
  // n_blinn = 2 / alpha^2 - 2 with alpha = roughness^2 (Walter et al. 2007, the Blinn-Phong
  // equivalent of a microfacet lobe); alpha^2 = roughness^4, clamped so roughness 0 gives 10000.
  const double alpha2 = roughness * roughness * roughness * roughness;
  m.shininess = alpha2 > 2.0 / 10002.0 ? float(std::clamp(2.0 / alpha2 - 2.0, 0.0, 10000.0)) : 10000.0f;
  if (!g.emissiveFactor.empty()) {
    if (g.emissiveFactor.size() != 3) fail(where + ": emissiveFactor must have 3 numbers");
    m.emissive = glm::clamp(glm::vec3(float(g.emissiveFactor[0]), float(g.emissiveFactor[1]),
                                      float(g.emissiveFactor[2])),
                            0.0f, 1.0f);
  }
  // emissive = factor * texture. Without the texture the factor alone would light the whole
  // surface (emissive maps are mostly black), so it is dropped until textures are applied.
  if (g.emissiveTexture.index >= 0) m.emissive = glm::vec3(0.0f);
  m.double_sided = g.doubleSided;
  m.alpha = float(std::clamp(pbr.baseColorFactor[3], 0.0, 1.0));
  if (g.alphaMode == "MASK") {
    m.alpha_mode = AlphaMode::mask;
    if (!std::isfinite(g.alphaCutoff) || g.alphaCutoff < 0.0) fail(where + ": alphaCutoff must be >= 0");
    m.alpha_cutoff = float(g.alphaCutoff);
  } else if (g.alphaMode == "BLEND") {
    m.alpha_mode = AlphaMode::blend;
    ++blend_materials_;
  } else if (g.alphaMode != "OPAQUE" && !g.alphaMode.empty()) {
    fail(where + " has the unknown alphaMode \"" + g.alphaMode + "\"");
  }
  if (pbr.baseColorTexture.index >= 0 || pbr.metallicRoughnessTexture.index >= 0 ||
      g.emissiveTexture.index >= 0 || g.normalTexture.index >= 0)
    ++textured_materials_;
  return m;
}

void Importer::choose_exposure() {
  const Bounds b = world_bounds(scene_);
  const glm::vec3 centre = b.empty() ? glm::vec3(0.0f) : 0.5f * (b.min + b.max);
  const double radius = b.empty() ? 1.0 : std::max(0.5 * glm::length(glm::dvec3(b.max - b.min)), 1e-6);
  double irradiance = 0.0;
  for (const Light& l : scene_.lights) {
    if (l.type == LightType::directional) {
      irradiance += l.intensity;
    } else {
      const double d = std::max(double(glm::length(l.position - centre)), radius);
      irradiance += l.intensity / (d * d);
    }
  }
  scene_.exposure = irradiance > 0.0 && std::isfinite(1.0 / irradiance) ? float(1.0 / irradiance) : 1.0f;
}

void Importer::add_default_light_rig() {
  auto directional = [&](glm::vec3 from, float lux) {
    Light l;
    l.type = LightType::directional;
    l.intensity = lux;
    l.direction = -glm::normalize(from);
    scene_.lights.push_back(l);
  };
  directional({0.5f, 1.0f, 0.7f}, 0.6f);    // key: above, right, in front
  directional({-0.8f, 0.3f, 0.6f}, 0.25f);  // fill: left, in front
  directional({0.0f, -0.4f, -1.0f}, 0.15f); // back: below, behind
  scene_.exposure = 1.0f;
}

// Reads the whole file; a .glb's header and chunk lengths are checked here, before tinygltf
// sees them (the GLB layout: 12-byte header, then chunks of (u32 length, u32 type, data)).
tinygltf::Model parse(const std::filesystem::path& file, std::vector<std::string>& warnings) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw SceneLoadError(file, "no such file");
  if (std::filesystem::is_directory(file, ec)) throw SceneLoadError(file, "is a directory, not a glTF file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneLoadError(file, "cannot open the file for reading");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw SceneLoadError(file, "cannot read the file");
  if (bytes.empty()) throw SceneLoadError(file, "the file is empty");
  if (bytes.size() >= std::numeric_limits<unsigned int>::max())
    throw SceneLoadError(file, "the file is larger than 4 GiB");

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&skip_image_decoding, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const std::string base_dir = file.parent_path().string();
  const bool binary = bytes.size() >= 4 && read_u32_le(bytes.data()) == kGlbMagic;
  bool ok = false;
  if (binary) {
    const size_t size = bytes.size();
    if (size < 20) throw SceneLoadError(file, "GLB file too short for its header (" + std::to_string(size) + " bytes)");
    const uint32_t version = read_u32_le(&bytes[4]);
    const uint32_t length = read_u32_le(&bytes[8]);
    const uint32_t json_length = read_u32_le(&bytes[12]);
    const uint32_t json_type = read_u32_le(&bytes[16]);
    if (version != 2) throw SceneLoadError(file, "GLB version " + std::to_string(version) + " is not 2");
    if (length > size)
      throw SceneLoadError(file, "GLB header length " + std::to_string(length) +
                                     " is larger than the file (" + std::to_string(size) + " bytes)");
    if (json_type != kGlbChunkJson) throw SceneLoadError(file, "GLB first chunk is not JSON");
    if (json_length == 0 || uint64_t(json_length) + 20 > length)
      throw SceneLoadError(file, "GLB JSON chunk length " + std::to_string(json_length) +
                                     " does not fit the file length " + std::to_string(length));
    const uint64_t bin_at = 20 + uint64_t(json_length);
    if (bin_at < length) {
      if (bin_at + 8 > length) throw SceneLoadError(file, "GLB chunk header after the JSON chunk is truncated");
      const uint32_t bin_length = read_u32_le(&bytes[bin_at]);
      const uint32_t bin_type = read_u32_le(&bytes[bin_at + 4]);
      if (bin_type != kGlbChunkBin) throw SceneLoadError(file, "GLB second chunk is not BIN");
      if (bin_at + 8 + uint64_t(bin_length) > length)
        throw SceneLoadError(file, "GLB BIN chunk length " + std::to_string(bin_length) +
                                       " runs past the end of the file");
    }
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), length, base_dir);
  } else {
    ok = loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                    static_cast<unsigned int>(bytes.size()), base_dir);
  }
  if (!ok) throw SceneLoadError(file, err.empty() ? std::string("cannot parse the glTF file") : trim(err));
  std::istringstream lines(warn);
  for (std::string line; std::getline(lines, line);)
    if (!trim(line).empty()) warnings.push_back(trim(line));
  return model;
}

}  // namespace

Scene import_gltf(const std::filesystem::path& file, const GltfImportOptions& options,
                  std::vector<std::string>& warnings) {
  const tinygltf::Model model = parse(file, warnings);
  return Importer(file, model, warnings).run(options);
}

}  // namespace specula
