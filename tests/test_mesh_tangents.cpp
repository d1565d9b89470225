// Tangent generation (scene/mesh_tangents.h): a plane with a known uv mapping gets the analytic
// tangent and handedness, mirrored uvs flip w, degenerate triangles give no NaN, and on shared
// models whose TANGENT is MikkTSpace's (Avocado, LightsPunctualLamp) the generated tangents agree
// with the file's. (Suzanne's and TwoSidedPlane's, from the VKTS exporter, are per face and not
// orthogonal to the normals: no reference.)
#include <gtest/gtest.h>

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/mesh_tangents.h"
#include "specula/scene.h"
#include "tests/support/paths.h"

namespace specula {
namespace {

// A grid of (k+1)^2 vertices in the plane z = 0, normal +z, position (x, y) = a * uv + b (glTF
// uvs: v grows downwards in the image, here along -y when flip_v).
Mesh plane(int k, glm::vec2 scale, bool flip_v) {
  Mesh m;
  for (int j = 0; j <= k; ++j)
    for (int i = 0; i <= k; ++i) {
      const glm::vec2 uv(float(i) / k, float(j) / k);
      const float y = flip_v ? -uv.y * scale.y : uv.y * scale.y;
      m.positions.push_back({uv.x * scale.x, y, 0.0f});
      m.normals.push_back({0.0f, 0.0f, 1.0f});
      m.uvs.push_back(uv);
    }
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) {
      const uint32_t a = uint32_t(j * (k + 1) + i), b = a + 1, c = a + uint32_t(k + 1), d = c + 1;
      // Counter-clockwise seen from +z whatever the y direction.
      if (flip_v) m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
      else m.indices.insert(m.indices.end(), {a, b, c, b, d, c});
    }
  return m;
}

TEST(MeshTangents, PlaneGetsTheAnalyticTangentAndHandedness) {
  // v down the image along -y (glTF convention, image up = +y): bitangent cross(N, T) w = +y
  // points up the image, w = +1.
  Mesh m = plane(4, {2.0f, 3.0f}, true);
  generate_tangents(m);
  ASSERT_EQ(m.tangents.size(), m.positions.size());
  for (const glm::vec4& t : m.tangents) {
    EXPECT_NEAR(t.x, 1.0f, 1e-6f);
    EXPECT_NEAR(t.y, 0.0f, 1e-6f);
    EXPECT_NEAR(t.z, 0.0f, 1e-6f);
    EXPECT_EQ(t.w, 1.0f);
  }
}

TEST(MeshTangents, MirroredUvsFlipHandedness) {
  Mesh m = plane(3, {1.0f, 1.0f}, false);  // v grows along +y: the image is mirrored
  generate_tangents(m);
  for (const glm::vec4& t : m.tangents) {
    EXPECT_NEAR(t.x, 1.0f, 1e-6f);
    EXPECT_EQ(t.w, -1.0f);
  }
  Mesh u = plane(3, {1.0f, 1.0f}, true);
  for (glm::vec2& uv : u.uvs) uv.x = 1.0f - uv.x;  // u mirrored: tangent -x, w flips too
  generate_tangents(u);
  for (const glm::vec4& t : u.tangents) {
    EXPECT_NEAR(t.x, -1.0f, 1e-6f);
    EXPECT_EQ(t.w, -1.0f);
  }
}

TEST(MeshTangents, TangentIsOrthogonalToATiltedNormal) {
  Mesh m = plane(2, {1.0f, 1.0f}, true);
  for (glm::vec3& n : m.normals) n = glm::vec3(0.6f, 0.0f, 0.8f) * 5.0f;  // not unit length
  generate_tangents(m);
  for (const glm::vec4& t : m.tangents) {
    EXPECT_NEAR(glm::dot(glm::vec3(t), glm::vec3(0.6f, 0.0f, 0.8f)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-6f);
    EXPECT_GT(t.x, 0.0f);
  }
}

TEST(MeshTangents, DegenerateTrianglesGiveUnitTangentsWithoutNaN) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {5, 5, 5}, {5, 5, 5}};
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 0}, {0, 1, 0}, {0, 1, 0}};
  // Triangle 0: all uvs equal (zero uv area); triangle 1: zero area (collinear); triangle 2: two
  // coincident positions; vertex 3 has a zero normal.
  m.uvs = {{0.5f, 0.5f}, {0.5f, 0.5f}, {0.5f, 0.5f}, {1, 0}, {0, 1}, {1, 1}};
  m.indices = {0, 1, 2, 0, 1, 3, 4, 5, 0};
  generate_tangents(m);
  for (const glm::vec4& t : m.tangents) {
    for (int c = 0; c < 4; ++c) ASSERT_TRUE(std::isfinite(t[c]));
    EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-6f);
    EXPECT_TRUE(t.w == 1.0f || t.w == -1.0f);
  }
  for (size_t v : {0, 1, 2, 4, 5})
    EXPECT_NEAR(glm::dot(glm::vec3(m.tangents[v]), glm::normalize(m.normals[v])), 0.0f, 1e-6f);
  Mesh bad;
  bad.positions = {{0, 0, 0}};
  bad.normals = {{0, 0, 1}};
  EXPECT_THROW(generate_tangents(bad), std::invalid_argument);
}

// Float attribute `name` of a glTF primitive, `components` per element (tightly packed or strided).
std::vector<float> read_attribute(const tinygltf::Model& model, int accessor_index, int components) {
  const tinygltf::Accessor& a = model.accessors[size_t(accessor_index)];
  const tinygltf::BufferView& view = model.bufferViews[size_t(a.bufferView)];
  const std::vector<unsigned char>& data = model.buffers[size_t(view.buffer)].data;
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const size_t stride = view.byteStride ? view.byteStride : sizeof(float) * size_t(components);
  std::vector<float> out(a.count * size_t(components));
  for (size_t i = 0; i < a.count; ++i)
    std::memcpy(&out[i * size_t(components)], &data[view.byteOffset + a.byteOffset + i * stride],
                sizeof(float) * size_t(components));
  return out;
}

std::vector<uint32_t> read_indices(const tinygltf::Model& model, int accessor_index) {
  const tinygltf::Accessor& a = model.accessors[size_t(accessor_index)];
  const tinygltf::BufferView& view = model.bufferViews[size_t(a.bufferView)];
  const unsigned char* p = &model.buffers[size_t(view.buffer)].data[view.byteOffset + a.byteOffset];
  std::vector<uint32_t> out(a.count);
  for (size_t i = 0; i < a.count; ++i) {
    if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
      uint16_t v;
      std::memcpy(&v, p + 2 * i, 2);
      out[i] = v;
    } else {
      std::memcpy(&out[i], p + 4 * i, 4);
    }
  }
  return out;
}

// Fraction of the model's vertices whose generated tangent is within `degrees` of the file's
// TANGENT (and has its w), over every triangle primitive that has one.
double agreeing_fraction(const std::filesystem::path& file, double degrees, double* w_fraction) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  if (!loader.LoadASCIIFromFile(&model, &err, &warn, file.string())) {
    ADD_FAILURE() << file << ": " << err;
    return 0.0;
  }
  size_t agree = 0, same_w = 0, total = 0;
  for (const tinygltf::Mesh& gm : model.meshes)
    for (const tinygltf::Primitive& prim : gm.primitives) {
      if (!prim.attributes.count("TANGENT") || prim.indices < 0) continue;
      Mesh m;
      const std::vector<float> p = read_attribute(model, prim.attributes.at("POSITION"), 3),
                               n = read_attribute(model, prim.attributes.at("NORMAL"), 3),
                               uv = read_attribute(model, prim.attributes.at("TEXCOORD_0"), 2),
                               t = read_attribute(model, prim.attributes.at("TANGENT"), 4);
      for (size_t i = 0; i < p.size() / 3; ++i) {
        m.positions.push_back({p[3 * i], p[3 * i + 1], p[3 * i + 2]});
        m.normals.push_back({n[3 * i], n[3 * i + 1], n[3 * i + 2]});
        m.uvs.push_back({uv[2 * i], uv[2 * i + 1]});
      }
      m.indices = read_indices(model, prim.indices);
      generate_tangents(m);
      for (size_t i = 0; i < m.positions.size(); ++i) {
        const glm::vec3 file_t = glm::normalize(glm::vec3(t[4 * i], t[4 * i + 1], t[4 * i + 2]));
        const double c = glm::dot(glm::vec3(m.tangents[i]), file_t);
        agree += c >= std::cos(degrees * M_PI / 180.0) && m.tangents[i].w == t[4 * i + 3];
        same_w += m.tangents[i].w == t[4 * i + 3];
        ++total;
      }
    }
  EXPECT_GT(total, 0u) << file;
  *w_fraction = total ? double(same_w) / total : 0.0;
  return total ? double(agree) / total : 0.0;
}

TEST(MeshTangents, AgreeWithTheTangentsOfSharedModels) {
  const std::filesystem::path models = test::models_dir();
  if (!std::filesystem::exists(models / "Avocado")) GTEST_SKIP() << test::models_missing_message();
  for (const char* name : {"Avocado", "LightsPunctualLamp"}) {
    double w = 0.0;
    const double f = agreeing_fraction(models / name / "glTF" / (std::string(name) + ".gltf"), 5.0, &w);
    std::printf("%s: %.1f%% of vertices within 5 degrees of TANGENT, w agrees at %.1f%%\n", name,
                100.0 * f, 100.0 * w);
    EXPECT_GE(f, 0.95) << name;
    EXPECT_GE(w, 0.98) << name;
  }
}

// The importer computes tangents exactly where a normal map needs them and the file has none.
TEST(MeshTangents, ImportGeneratesTangentsOnlyForNormalMappedMeshesWithout) {
  const std::filesystem::path models = test::models_dir();
  if (!std::filesystem::exists(models / "NormalTangentTest")) GTEST_SKIP() << test::models_missing_message();
  const auto mapped = load_gltf(models / "NormalTangentTest" / "glTF" / "NormalTangentTest.gltf");
  ASSERT_TRUE(mapped) << mapped.error();
  for (const Mesh& m : mapped->scene.meshes) {
    ASSERT_EQ(m.tangents.size(), m.positions.size());
    for (size_t i = 0; i < m.positions.size(); ++i) {
      const glm::vec3 t(m.tangents[i]);
      ASSERT_NEAR(glm::length(t), 1.0f, 1e-5f);
      ASSERT_NEAR(glm::dot(t, glm::normalize(m.normals[i])), 0.0f, 1e-5f);
    }
  }
  const auto plain = load_gltf(models / "BoxTextured" / "glTF" / "BoxTextured.gltf");  // no normal map
  ASSERT_TRUE(plain) << plain.error();
  for (const Mesh& m : plain->scene.meshes) EXPECT_TRUE(m.tangents.empty());
}

}  // namespace
}  // namespace specula
